#pragma once
// The static world of a scene file: the floor, its obstacles (boxes and meshes), and the
// overlays drawn in the world rather than on the image: the planned path as a strip on the
// floor, coloured by behaviour, and optionally the roadmap's edges.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "render/shapes.h"
#include "scene/scene.h"

namespace mocapnav::render {

struct PathOverlay {
    std::vector<Eigen::Vector2f> points;  // the path on the floor
    std::vector<std::string> labels;      // behaviour per point (empty: one colour)
};

using FloorPolyline = std::vector<Eigen::Vector2f>;

StaticWorld BuildStaticWorld(const scene::Scene& scene, const PathOverlay* path,
                             const std::vector<FloorPolyline>* roadmap);

// What a whole-path camera must keep in view: the path (or the floor when there is none) up
// to the character's height, and the parts of obstacles within a metre of it.
Eigen::AlignedBox3f FramingBounds(const scene::Scene& scene, const PathOverlay* path,
                                  float character_height_m);

}  // namespace mocapnav::render
