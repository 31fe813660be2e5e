#include "synthesis/frames/path_frame.h"

#include <algorithm>
#include <cmath>

namespace mocapnav::synthesis {

FilePath::FilePath(const CharacterRig& rig, const std::vector<planner::PathSample>& samples)
    : unit_to_m_(rig.unit_to_m) {
    for (const planner::PathSample& s : samples) {
        PathPoint p;
        p.position = ToFile(Eigen::Vector3d(s.position.x(), s.position.y(), 0));
        // Scene heading h (from +X, counter-clockwise about +Z) is the file direction
        // (cos h, 0, -sin h), whose facing yaw atan2(x, z) is h + pi/2.
        p.yaw = s.heading_rad + M_PI / 2;
        p.s_m = s.s_m;
        if (!points_.empty())
            p.yaw = points_.back().yaw + std::remainder(p.yaw - points_.back().yaw, 2 * M_PI);
        points_.push_back(p);
    }
}

Eigen::Vector3d FilePath::ToFile(const Eigen::Vector3d& scene) const {
    return Eigen::Vector3d(scene.x(), scene.z(), -scene.y()) / unit_to_m_;
}

Eigen::Vector3d FilePath::ToScene(const Eigen::Vector3d& file) const {
    return Eigen::Vector3d(file.x(), -file.z(), file.y()) * unit_to_m_;
}

PathPoint FilePath::At(double s) const {
    if (points_.empty()) return {};
    if (s <= points_.front().s_m) return points_.front();
    if (s >= points_.back().s_m) return points_.back();
    const auto it = std::upper_bound(points_.begin(), points_.end(), s,
                                     [](double v, const PathPoint& p) { return v < p.s_m; });
    const PathPoint& b = *it;
    const PathPoint& a = *(it - 1);
    const double t = (s - a.s_m) / std::max(1e-12, b.s_m - a.s_m);
    return {(1 - t) * a.position + t * b.position, (1 - t) * a.yaw + t * b.yaw, s};
}

double FilePath::TurnRate(int frame, double fps, int half) const {
    const int n = static_cast<int>(points_.size());
    const int a = std::max(0, frame - half), b = std::min(n - 1, frame + half);
    return b > a ? (points_[static_cast<size_t>(b)].yaw - points_[static_cast<size_t>(a)].yaw) *
                       fps / (b - a)
                 : 0.0;
}

}  // namespace mocapnav::synthesis
