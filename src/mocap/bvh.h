#pragma once
// BVH files as written (the editable, "raw" form): a joint tree with offsets and channel
// lists, plus the motion table. Parse and write; nothing here converts units or axes.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/large_buffer.h"

namespace mocapnav::mocap {

// A BVH channel name.
enum class Channel : std::uint8_t {
    kXposition,
    kYposition,
    kZposition,
    kXrotation,
    kYrotation,
    kZrotation
};

// "Xposition", ..., "Zrotation".
std::string_view ChannelName(Channel c);
bool IsRotation(Channel c);
// 0, 1 or 2 for the X, Y or Z axis of the channel.
int ChannelAxis(Channel c);

// One joint of the raw tree, or an End Site (no channels, no children, name "<parent>_End").
struct RawJoint {
    std::string name;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // in file units, file axes
    std::vector<Channel> channels;
    std::vector<RawJoint> children;
    bool is_end_site = false;
    int line = 0;  // 1-based line of the ROOT/JOINT/End Site keyword (0 when built in code)
};

// A whole BVH file.
struct BvhDocument {
    std::string source;  // file name, for messages
    RawJoint root;
    int num_channels = 0;  // total over the tree, in depth-first order
    int num_frames = 0;
    double frame_time_s = 0.0;  // as the header says
    // Row-major motion table, num_frames x num_channels.
    core::LargeDoubleBuffer motion;
    int motion_first_line = 0;  // line of the first frame, for messages by frame
};

// Parses BVH text. Throws core::InputError "source:line:col: what is wrong" for any malformed
// input; never reads out of bounds and never loops on bad input. Frames are parsed in
// parallel; when several are malformed, the first in the file is reported.
BvhDocument ParseBvh(std::string_view text, const std::string& source);
// Reads (through a populated mmap) and parses a file.
BvhDocument ReadBvhFile(const std::filesystem::path& path);

// Writes BVH text (tabs, LF, shortest round-trip numbers).
std::string WriteBvh(const BvhDocument& doc);
// Writes a BVH file atomically.
void WriteBvhFile(const std::filesystem::path& path, const BvhDocument& doc);

// Counts channels over a tree in depth-first order.
int CountChannels(const RawJoint& root);

}  // namespace mocapnav::mocap
