#pragma once
// Distances from points of the character to the scene's obstacles, for the penetration metric
// and for keeping the arms clear of them.

#include <Eigen/Core>

#include "scene/scene.h"
#include "synthesis/rig.h"

namespace mocapnav::synthesis {

// A point of the character's file frame (BVH axes, +Y up, file units) in the scene's frame
// (+Z up, metres).
Eigen::Vector3d ScenePoint(const CharacterRig& rig, const Eigen::Vector3d& file);

// Signed distance (m) from a scene point to an obstacle, negative inside a box (a mesh's is
// unsigned: its distance to the nearest triangle). A mesh further than `reach` from its bounding
// box answers 1e300 without looking at its triangles.
double ObstacleDistance(const scene::Obstacle& o, const Eigen::Vector3d& p, double reach);

}  // namespace mocapnav::synthesis
