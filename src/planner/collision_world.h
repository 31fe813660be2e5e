#pragma once
// The obstacles of a scene as the planner sees them: for a footprint (an oriented rectangle
// on the floor), the height intervals occupied above it. Boxes are tested exactly (2-D
// separating axes, then their z range); meshes by clipping their triangles to the footprint's
// prism, which gives the vertical extent of the mesh over the footprint (conservative for
// meshes with holes above one another). Thread-safe: queries only read.

#include <atomic>
#include <vector>

#include <Eigen/Core>

#include "scene/floor_grid.h"
#include "scene/scene.h"

namespace mocapnav::planner {

// An oriented rectangle on the floor.
struct Footprint {
    Eigen::Vector2d center = Eigen::Vector2d::Zero();
    Eigen::Vector2d forward = Eigen::Vector2d::UnitX();  // unit
    double half_depth = 0.1;                             // along `forward`
    double half_width = 0.1;
    std::array<Eigen::Vector2d, 4> Corners() const;
};

// A closed height interval [low, high] in metres.
struct Interval {
    double low = 0, high = 0;
};

class CollisionWorld {
  public:
    explicit CollisionWorld(const scene::Scene& scene);

    // Appends the height intervals of obstacles over the footprint to `out`.
    void Intervals(const Footprint& f, std::vector<Interval>& out) const;
    // The obstacles near a disc (centre, radius): the candidates for every footprint inside it.
    struct Candidates {
        std::vector<int> boxes, meshes;
    };
    void Near(const Eigen::Vector2d& center, double radius, Candidates& out) const;
    // As Intervals(), testing only the candidates.
    void Intervals(const Footprint& f, const Candidates& candidates,
                   std::vector<Interval>& out) const;
    // Whether the footprint lies inside the walkable floor rectangle.
    bool InsideFloor(const Footprint& f) const;

    const Eigen::Vector2d& floor_min() const { return floor_min_; }
    const Eigen::Vector2d& floor_max() const { return floor_max_; }
    // Obstacle tests made so far (all threads): disc pre-filters and footprint tests.
    long tests() const { return tests_.load(std::memory_order_relaxed); }

  private:
    struct BoxObstacle {
        Eigen::Vector2d center, axis_x, axis_y;  // unit axes in the floor plane
        double half_x, half_y;
        Interval z;
        double radius;  // of the bounding circle, for a quick reject
    };
    struct MeshObstacle {
        std::vector<Eigen::Vector3d> a, b, c;  // triangle corners
        Eigen::Vector2d min, max;              // floor-plane bounds
        scene::FloorGrid triangles;            // each triangle's floor bounds
    };
    static MeshObstacle MeshObstacleOf(const scene::TriangleMesh& mesh);
    std::vector<BoxObstacle> boxes_;
    scene::FloorGrid box_grid_;  // their bounding circles' squares
    std::vector<MeshObstacle> meshes_;
    Eigen::Vector2d floor_min_, floor_max_;
    void TestBox(const BoxObstacle& b, const Footprint& f, double radius,
                 std::vector<Interval>& out) const;
    void TestMesh(const MeshObstacle& m, const Footprint& f, double radius,
                  std::vector<Interval>& out) const;
    mutable std::atomic<long> tests_{0};
};

// Boxes that touch within this distance do not collide, and freed boxes clear obstacles by
// it: without it a box lifted exactly onto an obstacle's top may still overlap it by a
// rounding error, and the repair would never converge.
inline constexpr double kContactM = 1e-6;

// Whether [h - below, h + above] meets any interval (by more than kContactM).
bool Overlaps(const std::vector<Interval>& intervals, double h, double below, double above);
// The lowest h' >= h (highest h' <= h) at which [h' - below, h' + above] meets no interval.
double FreeHeightAbove(const std::vector<Interval>& intervals, double h, double below,
                       double above);
double FreeHeightBelow(const std::vector<Interval>& intervals, double h, double below,
                       double above);

}  // namespace mocapnav::planner
