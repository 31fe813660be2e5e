#pragma once
// A scene of one box obstacle, for the planner's tests.

#include "scene/scene.h"

namespace mocapnav::planner::testing {

inline scene::Scene OneObstacle(const Eigen::Vector3d& center, const Eigen::Vector3d& size) {
    scene::Scene s;
    scene::Obstacle o;
    o.center = center;
    o.size = size;
    o.mesh = scene::BoxMesh(center, size, 0);
    s.obstacles.push_back(o);
    return s;
}

}  // namespace mocapnav::planner::testing
