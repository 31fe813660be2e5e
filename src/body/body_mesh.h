#pragma once
// The body's closed surface in the bind pose: the smooth union of its pieces sampled on a
// grid, contoured by VTK's flying edges and decimated to a triangle budget by quadric error,
// with each vertex skinned to at most four joints, smoothly across the joints.

#include <array>
#include <vector>

#include <Eigen/Core>

#include "body/body_pieces.h"

namespace mocapnav::body {

struct BodyMeshSettings {
    double voxel_m = 0.008;  // the grid the surface is contoured on
    int triangles = 20000;   // the budget the contour is decimated to
    // How far the smooth union rounds where pieces meet; it swells the surface there by a
    // quarter of that, so it stays small: a sole swollen 5 mm would stand in the floor.
    double blend_m = 0.012;
    double weight_falloff_m = 0.015;  // how fast a joint's weight fades away from its pieces
};

struct SkinWeights {
    std::array<int, 4> joint{};
    std::array<float, 4> weight{};  // summing to 1; unused entries 0
};

struct BodyMesh {
    std::vector<Eigen::Vector3f> vertices;   // bind pose, scene metres
    std::vector<Eigen::Vector3i> triangles;  // counter-clockwise seen from outside
    std::vector<SkinWeights> weights;        // per vertex
    std::vector<int> piece;                  // per triangle: the nearest piece (its colour)
};

BodyMesh BuildBodyMesh(const BodyPlan& plan, const BodyMeshSettings& settings = {});

}  // namespace mocapnav::body
