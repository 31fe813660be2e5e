#include "mocap/skeleton.h"

#include <cctype>

#include <fmt/format.h>

#include "core/error.h"

namespace mocapnav::mocap {
namespace {

bool EqualNoCase(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i) {
        if (std::tolower(static_cast<unsigned char>(a[i])) !=
            std::tolower(static_cast<unsigned char>(b[i]))) {
            return false;
        }
    }
    return true;
}

}  // namespace

Skeleton Skeleton::FromRaw(const RawJoint& root) {
    Skeleton s;
    struct Item {
        const RawJoint* joint;
        int parent;
    };
    std::vector<Item> stack{{&root, -1}};
    int channel = 0;
    while (!stack.empty()) {
        const Item item = stack.back();
        stack.pop_back();
        const RawJoint& j = *item.joint;
        const int index = static_cast<int>(s.names_.size());
        s.names_.push_back(j.name);
        s.parents_.push_back(item.parent);
        s.offsets_.push_back(j.offset);
        s.end_site_.push_back(j.is_end_site ? 1 : 0);
        s.lines_.push_back(j.line);
        s.channel_lists_.push_back(j.channels);
        JointChannels jc;
        jc.first = channel;
        jc.count = static_cast<int>(j.channels.size());
        for (int k = 0; k < jc.count; ++k) {
            const Channel c = j.channels[static_cast<size_t>(k)];
            if (IsRotation(c)) {
                jc.rotation_axis[static_cast<size_t>(jc.num_rotations)] = ChannelAxis(c);
                jc.rotation_index[static_cast<size_t>(jc.num_rotations)] = channel + k;
                ++jc.num_rotations;
            } else {
                jc.position[static_cast<size_t>(ChannelAxis(c))] = channel + k;
            }
        }
        channel += jc.count;
        s.channels_.push_back(jc);
        // Push children in reverse so that they come out in file order (depth-first), which
        // keeps the frame row's channel order equal to the file's.
        for (auto it = j.children.rbegin(); it != j.children.rend(); ++it)
            stack.push_back({&*it, index});
    }
    s.num_channels_ = channel;
    return s;
}

RawJoint Skeleton::ToRaw() const {
    std::vector<RawJoint> raw(names_.size());
    for (size_t j = 0; j < names_.size(); ++j) {
        raw[j].name = names_[j];
        raw[j].offset = offsets_[j];
        raw[j].channels = channel_lists_[j];
        raw[j].is_end_site = end_site_[j] != 0;
        raw[j].line = lines_[j];
    }
    // Children come after parents: attach from the back so that moved subtrees are complete.
    for (size_t j = names_.size(); j-- > 1;) {
        auto& siblings = raw[static_cast<size_t>(parents_[j])].children;
        siblings.insert(siblings.begin(), std::move(raw[j]));
    }
    return std::move(raw[0]);
}

int Skeleton::Find(std::string_view name) const {
    for (size_t j = 0; j < names_.size(); ++j) {
        if (names_[j] == name) return static_cast<int>(j);
    }
    for (size_t j = 0; j < names_.size(); ++j) {
        if (EqualNoCase(names_[j], name)) return static_cast<int>(j);
    }
    return -1;
}

std::vector<int> Skeleton::Children(int j) const {
    std::vector<int> out;
    for (size_t k = 0; k < parents_.size(); ++k) {
        if (parents_[k] == j) out.push_back(static_cast<int>(k));
    }
    return out;
}

int Skeleton::num_real_joints() const {
    int n = 0;
    for (char e : end_site_) n += e ? 0 : 1;
    return n;
}

std::string Skeleton::ToString() const {
    return fmt::format("Skeleton({} joints, {} End Sites, {} channels, root '{}')",
                       num_real_joints(), num_joints() - num_real_joints(), num_channels_,
                       names_.empty() ? "" : names_[0]);
}

}  // namespace mocapnav::mocap
