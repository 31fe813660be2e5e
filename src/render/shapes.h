#pragma once
// What the renderer draws, as plain data in scene coordinates (metres, Z up) with linear RGB
// albedos: triangle meshes, capsules (round cones) and spheres. The app turns scenes, paths
// and poses into these; the renderer knows nothing of planners or skeletons.

#include <array>
#include <vector>

#include <Eigen/Core>

namespace mocapnav::render {

using Rgb = Eigen::Vector3f;  // linear RGB albedo in [0, 1]
// From the palette's form (core/palette.h).
inline Rgb ToRgb(const std::array<float, 3>& c) { return {c[0], c[1], c[2]}; }

struct Capsule {
    Eigen::Vector3f a, b;    // end centres
    float radius_a = 0.05f;  // radius at a (a round cone when the two differ)
    float radius_b = 0.05f;
    Rgb color{0.8f, 0.8f, 0.8f};
};

struct Sphere {
    Eigen::Vector3f center;
    float radius = 0.1f;
    Rgb color{0.8f, 0.8f, 0.8f};
};

// A moving triangle mesh (the skinned body in one pose): shaded smoothly with its vertex
// normals, one albedo a triangle.
struct DynamicMesh {
    std::vector<Eigen::Vector3f> vertices, normals;
    std::vector<Eigen::Vector3i> triangles;
    std::vector<Rgb> triangle_colors;
};

// Everything that moves in one frame: the character (one or several poses, for a strobe) and
// debugging overlays such as the reduced model's boxes drawn as wireframes.
struct DynamicShapes {
    std::vector<Capsule> capsules;
    std::vector<Sphere> spheres;
    std::vector<DynamicMesh> meshes;
    void Append(const DynamicShapes& other);
};

// How a mesh's albedo varies over it (material.h). The default is flat. Obstacles are drawn
// as painted solids: a fine grain fixed in space, and lighter worn bands along their creases.
struct Material {
    float grain = 0;        // relative albedo variation of the grain (0: none)
    float grain_m = 0.05f;  // the grain's coarsest feature
    float edge_wear = 0;    // relative lightening on a crease (0: none)
    float edge_m = 0.012f;  // width of the worn band each side of a crease
};

struct Mesh {
    std::vector<Eigen::Vector3f> vertices;
    std::vector<Eigen::Vector3i> triangles;
    Rgb color{0.7f, 0.7f, 0.7f};
    // Per-triangle albedo; when empty, `color` for all.
    std::vector<Rgb> triangle_colors;
    Material material;
    bool cutaway = false;  // an obstacle: cut away where it hides the character
};

// The part of the world that does not move: built once, at high BVH quality.
struct StaticWorld {
    // The walkable floor, drawn as a checkerboard inside a larger plain ground.
    Eigen::Vector2f floor_min{-5, -3}, floor_max{5, 3};
    float checker_m = 0.5f;
    Rgb checker_light{0.62f, 0.62f, 0.60f}, checker_dark{0.42f, 0.42f, 0.41f};
    Rgb ground{0.30f, 0.30f, 0.31f};
    float ground_margin_m = 30;
    std::vector<Mesh> meshes;  // obstacles and floor overlays
};

// A flat strip along a floor polyline (the planned path, roadmap edges), lifted `lift_m` above
// the floor so it never fights with it; one colour per polyline segment (or one for all).
Mesh FloorStrip(const std::vector<Eigen::Vector2f>& points, float width_m, float lift_m,
                const std::vector<Rgb>& segment_colors, const Rgb& color);

// The 12 edges of a box (centre, full size, yaw about Z) as thin capsules.
void AppendWireBox(const Eigen::Vector3f& center, const Eigen::Vector3f& size, float yaw_rad,
                   float radius_m, const Rgb& color, DynamicShapes& out);

}  // namespace mocapnav::render
