#pragma once
// The compact runtime skeleton (ozz-style): joints in a flat array, parents before children,
// so forward kinematics is one loop. Built from the raw BVH tree; immutable once built.

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "mocap/bvh.h"

namespace mocapnav::mocap {

// Where a joint's channels sit in a frame row and what they mean.
struct JointChannels {
    int first = 0;  // index of the joint's first channel in the frame row
    int count = 0;
    // Row index of the X, Y and Z position channels, or -1. Position channels replace the
    // OFFSET (the convention of every dialect in the shared data, root included).
    std::array<int, 3> position{-1, -1, -1};
    int num_rotations = 0;
    std::array<int, 3> rotation_axis{};   // axis (0=X, 1=Y, 2=Z) of each rotation, in file order
    std::array<int, 3> rotation_index{};  // row index of each rotation channel
    bool has_position() const { return position[0] >= 0 || position[1] >= 0 || position[2] >= 0; }
};

class Skeleton {
  public:
    // Flattens a raw tree (depth-first, parents first). End Sites become joints without
    // channels, named "<parent>_End".
    static Skeleton FromRaw(const RawJoint& root);
    // The raw tree again, for writing BVH.
    RawJoint ToRaw() const;

    int num_joints() const { return static_cast<int>(names_.size()); }
    int num_channels() const { return num_channels_; }
    const std::string& name(int j) const { return names_[static_cast<size_t>(j)]; }
    // Parent index, -1 for the root. parent(j) < j for every other joint.
    int parent(int j) const { return parents_[static_cast<size_t>(j)]; }
    const std::vector<int>& parents() const { return parents_; }
    // Rest offset from the parent, in file units and axes.
    const Eigen::Vector3d& offset(int j) const { return offsets_[static_cast<size_t>(j)]; }
    bool is_end_site(int j) const { return end_site_[static_cast<size_t>(j)] != 0; }
    const JointChannels& channels(int j) const { return channels_[static_cast<size_t>(j)]; }
    // Joint index by exact name, then case-insensitively; -1 when absent.
    int Find(std::string_view name) const;
    // Whether `ancestor` is j or on its path to the root.
    bool IsAncestorOrSelf(int ancestor, int j) const {
        for (int a = j; a >= 0; a = parent(a))
            if (a == ancestor) return true;
        return false;
    }
    // Indices of the direct children of a joint.
    std::vector<int> Children(int j) const;
    // Number of joints that are not End Sites.
    int num_real_joints() const;
    std::string ToString() const;

  private:
    std::vector<std::string> names_;
    std::vector<int> parents_;
    std::vector<Eigen::Vector3d> offsets_;
    std::vector<char> end_site_;
    std::vector<JointChannels> channels_;
    std::vector<std::vector<Channel>> channel_lists_;
    std::vector<int> lines_;
    int num_channels_ = 0;
};

}  // namespace mocapnav::mocap
