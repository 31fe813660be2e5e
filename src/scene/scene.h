#pragma once
// A scene file parsed into a plain description (pbrt-style): floor, start, goal, obstacles,
// seed and per-stage settings. Every entity knows its file:line. No planner or renderer
// objects are built here; each of them builds its own from this description.

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/error.h"
#include "core/scenario_status.h"

namespace mocapnav::scene {

// A position and heading on the floor (heading 0 = +X, counter-clockwise, radians).
struct FloorPose {
    double x = 0, y = 0, heading_rad = 0;
};

// Triangles in scene coordinates (metres, Z up).
struct TriangleMesh {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<int, 3>> triangles;
    Eigen::Vector3d Min() const;
    Eigen::Vector3d Max() const;
};

// An obstacle: a box (exact collision tests) or a mesh from a file. Both carry triangles,
// for rendering and exports.
struct Obstacle {
    enum class Kind { kBox, kMesh };
    Kind kind = Kind::kBox;
    // Box: centre, full size and yaw about Z. For meshes, the bounding box of the triangles.
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    Eigen::Vector3d size = Eigen::Vector3d::Ones();
    double yaw_rad = 0;
    std::filesystem::path file;  // meshes only
    TriangleMesh mesh;
    // Albedo (linear RGB, 0-1) for rendering; the renderer's default by kind when absent.
    std::optional<Eigen::Vector3d> color;
    core::SourceLocation where;
    std::string ToString() const;
};

// Planner settings a scene may override (see planner/planner.h for their meaning).
struct PlannerSection {
    std::optional<int> milestones, neighbours;
    std::optional<double> walk_speed_mps, resolution_m;
    std::optional<bool> plain_sight;  // false: always learn the roadmap (as the paper does)
};
// The most milestones a roadmap starts with and neighbours a milestone is joined to: far
// beyond any scene's need, and small enough that no count overflows or exhausts memory.
inline constexpr int kMaxMilestones = 1000000, kMaxNeighbours = 1000;
// How far from the origin anything in a scene may be, and the longest side of its floor:
// 10 km, beyond any real scene (a city district), so that a path's length over the planner's
// finest resolution still counts in an int and a roadmap of the floor fits in memory.
inline constexpr double kMaxCoordinateM = 1e4, kMaxFloorSideM = 1e4;

// The ranges of render settings, wherever they are given (scene file, batch file, command
// line), so that the three agree.
inline constexpr int kMinImageSide = 8, kMaxImageSide = 8192;
inline constexpr int kMaxSamplesPerPixel = 256;
inline bool ValidSamplesPerPixel(int spp) { return spp >= 1 && spp <= kMaxSamplesPerPixel; }

// Render settings a scene may override (see render/).
struct RenderSection {
    std::optional<std::string> camera;
    std::optional<std::array<int, 2>> size;
    std::optional<int> spp;
    std::optional<double> fps;
};

// One character of a scene with many (`characters:`): where it starts and ends, how long it
// stands before it may leave, how fast it prefers to walk, its skeleton and colour.
struct CharacterSpec {
    std::string name;
    FloorPose start, goal;
    double start_time_s = 0;
    std::optional<double> speed_mps;  // the planner's walking speed when absent
    std::filesystem::path skeleton;   // a BVH its motion is retargeted onto ("": the character's)
    std::optional<Eigen::Vector3d> color;  // linear albedo, 0-1
    core::SourceLocation where;
};
// Two characters whose centres are closer than this stand in each other: two bodies' width at
// the shoulders (2 x 0.25 m).
inline constexpr double kCharacterSpacingM = 0.5;
// How far an obstacle must stay from a character's start or goal: the box model's half width.
inline constexpr double kCharacterFootprintM = 0.15;

struct Scene {
    std::string name;
    std::string description;
    std::filesystem::path file;
    Eigen::Vector2d floor_min{-5, -3}, floor_max{5, 3};
    FloorPose start, goal;  // with `characters`, the first one's
    // Empty: one character, from `start` to `goal`.
    std::vector<CharacterSpec> characters;
    // `arrivals: leave`: a character that reaches its goal leaves the floor (SteerSuite's
    // agents are disabled there), instead of standing at it (`stay`, the default).
    bool arrivals_leave = false;
    std::vector<Obstacle> obstacles;
    std::uint64_t seed = 1;
    PlannerSection planner;
    RenderSection render;
    // The behaviour sequence the paper reports for this scene, for comparison (optional).
    std::vector<std::string> expected_behaviours;
    // A refusal the scene expects (core::IsExpectableRefusal), or none.
    std::optional<core::ScenarioStatus> expected_status;
    std::string ToString() const;
};

// Reads a scene file. Unknown keys, wrong types and impossible values are InputErrors naming
// the file, line and dotted key path ("obstacles[1].box.size"); mesh files are read relative
// to the scene file's folder.
Scene LoadScene(const std::filesystem::path& path);

// The 12 triangles of a box.
TriangleMesh BoxMesh(const Eigen::Vector3d& center, const Eigen::Vector3d& size, double yaw_rad);

}  // namespace mocapnav::scene
