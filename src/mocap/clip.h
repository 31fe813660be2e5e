#pragma once
// A motion clip at runtime: a shared immutable skeleton, the per-frame channel values, and
// the facts needed to place it in the scene convention (unit, frame time).

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mocap/bvh.h"
#include "mocap/skeleton.h"

namespace mocapnav::mocap {

// Frames x channels, one row per frame, in the file's units (degrees, file length unit).
using MotionTable = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Clip {
    std::string name;  // e.g. "02_01"
    std::shared_ptr<const Skeleton> skeleton;
    // Channel values, frames x skeleton->num_channels(), row-major (the parser's buffer,
    // moved in: large clips live in huge-page memory).
    core::LargeDoubleBuffer values;
    double frame_time_s = 1.0 / 120.0;
    double unit_to_m = 1.0;  // metres per file length unit
    int up_axis = 1;         // the file's up axis: 1 (+Y, BVH's) or 2 (+Z, Xsens-style exports)

    int num_channels() const { return skeleton ? skeleton->num_channels() : 0; }
    int num_frames() const {
        return num_channels() ? static_cast<int>(values.size()) / num_channels() : 0;
    }
    // The channel table as a matrix view (frames x channels).
    Eigen::Map<const MotionTable> channels() const {
        return {values.data(), num_frames(), num_channels()};
    }
    Eigen::Map<MotionTable> channels() { return {values.data(), num_frames(), num_channels()}; }
    const double* row(int frame) const {
        return values.data() + static_cast<size_t>(frame) * static_cast<size_t>(num_channels());
    }
    double* row(int frame) {
        return values.data() + static_cast<size_t>(frame) * static_cast<size_t>(num_channels());
    }
    double duration_s() const { return num_frames() > 1 ? (num_frames() - 1) * frame_time_s : 0.0; }
    double fps() const { return 1.0 / frame_time_s; }
    // File units and axes (+Y or +Z up) -> scene metres and Z up.
    Eigen::Affine3d SceneFromFile() const;
    // Frames [first, first + count).
    Clip Slice(int first, int count) const;
    // All frames except the listed ones (T-pose, dropouts).
    Clip WithoutFrames(const std::vector<int>& frames) const;
    // The clip as a BVH document (its skeleton's tree and these frames).
    BvhDocument ToDocument() const;
    std::string ToString() const;
};

// Builds a clip from a parsed file, taking over its motion buffer.
Clip ClipFromDocument(BvhDocument&& doc, std::string name, double unit_to_m);
// Builds a clip from a parsed file, copying the motion.
Clip ClipFromDocument(const BvhDocument& doc, std::string name, double unit_to_m);

}  // namespace mocapnav::mocap
