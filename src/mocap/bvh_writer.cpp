// BVH writer: tabs, LF, and the shortest decimal that reads back to the same double.

#include <charconv>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "mocap/bvh.h"

namespace mocapnav::mocap {
namespace {

void AppendNumber(std::string& out, double v) {
    if (v == 0.0) v = 0.0;  // no "-0"
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof(buf), v);
    out.append(buf, r.ptr);
}

void WriteJoint(std::string& out, const RawJoint& j, int depth) {
    const std::string indent(static_cast<size_t>(depth), '\t');
    if (j.is_end_site) {
        out += indent + "End Site\n";
    } else {
        out += indent + (depth == 0 ? "ROOT " : "JOINT ") + j.name + "\n";
    }
    out += indent + "{\n";
    out += indent + "\tOFFSET ";
    for (int i = 0; i < 3; ++i) {
        AppendNumber(out, j.offset[i]);
        out += i < 2 ? " " : "\n";
    }
    if (!j.is_end_site) {
        out += indent + "\tCHANNELS " + std::to_string(j.channels.size());
        for (Channel c : j.channels) {
            out += ' ';
            out += ChannelName(c);
        }
        out += '\n';
        for (const RawJoint& child : j.children) WriteJoint(out, child, depth + 1);
    }
    out += indent + "}\n";
}

}  // namespace

std::string WriteBvh(const BvhDocument& doc) {
    std::string out = "HIERARCHY\n";
    WriteJoint(out, doc.root, 0);
    out += fmt::format("MOTION\nFrames: {}\nFrame Time: ", doc.num_frames);
    AppendNumber(out, doc.frame_time_s);
    out += '\n';
    const size_t channels = static_cast<size_t>(doc.num_channels);
    out.reserve(out.size() + doc.motion.size() * 9);
    for (int f = 0; f < doc.num_frames; ++f) {
        for (size_t c = 0; c < channels; ++c) {
            if (c) out += ' ';
            AppendNumber(out, doc.motion[static_cast<size_t>(f) * channels + c]);
        }
        out += '\n';
    }
    return out;
}

void WriteBvhFile(const std::filesystem::path& path, const BvhDocument& doc) {
    core::WriteFileAtomic(path, WriteBvh(doc));
}

}  // namespace mocapnav::mocap
