#pragma once
// Distances from points of the character to the scene's obstacles, for the penetration metric
// and for keeping the feet and the arms clear of them, through an index of the obstacles (and
// of a mesh's triangles) so that a scene of thousands costs what a scene of a few does.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "scene/floor_grid.h"
#include "scene/scene.h"
#include "synthesis/frames/synth_frame.h"

namespace mocapnav::synthesis {

// A point of the character's file frame (BVH axes, +Y up, file units) in the scene's frame
// (+Z up, metres).
Eigen::Vector3d ScenePoint(const CharacterRig& rig, const Eigen::Vector3d& file);
// A move of the scene's frame as a move of the file frame (ScenePoint's inverse, for vectors).
Eigen::Vector3d FileMove(const CharacterRig& rig, const Eigen::Vector3d& scene_move);

// Signed distance (m) from a scene point to an obstacle, negative inside a box (a mesh's is
// unsigned: its distance to the nearest triangle). A mesh further than `reach` from its bounding
// box answers 1e300 without looking at its triangles.
double ObstacleDistance(const scene::Obstacle& o, const Eigen::Vector3d& p, double reach);

// A mesh's triangles in a bounding volume hierarchy (median splits, 4 to a leaf), for the
// distance from a point to the nearest of them by branch and bound: a few dozen triangles
// looked at of a modelled room's 200,000.
class TriangleTree {
  public:
    explicit TriangleTree(const scene::TriangleMesh& mesh);
    // The distance from p to the nearest triangle, where it is at most `reach`; else more than
    // `reach` (1e300).
    double Distance(const Eigen::Vector3d& p, double reach) const;

  private:
    struct Node {
        Eigen::Vector3d lo, hi;
        int first = 0, count = 0;  // a leaf's triangles in order_ (count > 0)
        int left = 0, right = 0;   // an inner node's children
    };
    int Build(int from, int to, const std::vector<Eigen::Vector3d>& centre);
    const scene::TriangleMesh& mesh_;
    std::vector<Node> nodes_;
    std::vector<int> order_;
};

// The scene's obstacles indexed once for the body's queries: each obstacle's bounding box in a
// scene::FloorGrid, so a query near the body looks at the few obstacles near it, not at every
// one of a scene's thousands.
class ObstacleIndex {
  public:
    explicit ObstacleIndex(const scene::Scene& scene);
    // The obstacles whose bounding box comes within `reach` of the box [lo, hi] (scene frame),
    // in the scene's order.
    std::vector<const scene::Obstacle*> Near(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                             double reach) const;
    // ObstacleDistance for one of the scene's obstacles, a mesh's from the triangles within
    // `reach` of p across the floor only (the same where the distance is within reach).
    double Distance(const scene::Obstacle& o, const Eigen::Vector3d& p, double reach) const;

  private:
    struct Bounds {
        Eigen::Vector3d lo, hi;
    };
    const scene::Scene& scene_;
    std::vector<Bounds> bounds_;
    scene::FloorGrid grid_;
    std::vector<std::unique_ptr<TriangleTree>> triangles_;  // per mesh, its triangles
};

// The direction across the floor away from obstacle `o` at `at` (scene frame, unit), from the
// distance's gradient by central differences (meshes have no closed form); zero where the
// nearest surface is mostly above or below (under a slab, over a wall): not a side.
Eigen::Vector3d SideAway(const ObstacleIndex& index, const scene::Obstacle& o,
                         const Eigen::Vector3d& at);

// A ball of the body (scene frame, metres).
struct Ball {
    Eigen::Vector3d center;
    double radius_m;
};

// How far, across the floor (scene frame, z = 0), the balls must move together to keep
// `margin_m` from the side of every obstacle: zero where they already do, or where the nearest
// surface is above or below them (a roof, a top stepped on).
Eigen::Vector3d SidewaysEscape(const ObstacleIndex& index,
                               const std::vector<const scene::Obstacle*>& obstacles,
                               std::vector<Ball> balls, double margin_m);

}  // namespace mocapnav::synthesis
