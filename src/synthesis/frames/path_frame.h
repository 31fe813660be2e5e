#pragma once
// The planned path as the synthesis sees it: positions and headings in the character's file
// frame, looked up by arc length.

#include <vector>

#include "planner/path_postprocess.h"
#include "synthesis/frames/synth_frame.h"

namespace mocapnav::synthesis {

struct PathPoint {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();  // file frame, on the floor (y = 0)
    double yaw = 0;  // facing yaw in the file frame (FacingYaw convention)
    double s_m = 0;  // arc length
};

class FilePath {
  public:
    FilePath(const CharacterRig& rig, const std::vector<planner::PathSample>& samples);
    // The point at arc length s (linear between samples, clamped to the ends).
    PathPoint At(double s_m) const;
    const PathPoint& operator[](size_t frame) const { return points_[frame]; }
    size_t size() const { return points_.size(); }
    double length() const { return points_.empty() ? 0 : points_.back().s_m; }
    // Heading change per second around a frame, left positive (smoothed over +-`half` frames).
    double TurnRate(int frame, double fps, int half = 6) const;
    // A scene point (x, y, z metres) in the file frame.
    Eigen::Vector3d ToFile(const Eigen::Vector3d& scene) const;
    Eigen::Vector3d ToScene(const Eigen::Vector3d& file) const;

  private:
    std::vector<PathPoint> points_;
    double unit_to_m_;
};

}  // namespace mocapnav::synthesis
