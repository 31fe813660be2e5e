#pragma once
// Items' bounds on the floor in a uniform grid of square cells, for the queries that look at
// what is near a point of the floor (the planner's footprints, the body's capsules) in scenes
// of thousands of obstacles. Only the cells something covers are kept, so a 10 km floor with
// a few boxes costs a few cells. An item over more cells than kMostCells is kept aside and
// always returned (a floor-wide slab), as is any item when a query covers more cells than the
// grid holds.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

namespace mocapnav::scene {

class FloorGrid {
  public:
    static constexpr std::int64_t kMostCells = 4096;
    explicit FloorGrid(double cell_m = 1.0) : cell_m_(cell_m) {}

    // Ids are 0, 1, 2, ... in the order inserted.
    void Insert(int id, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi);
    // The ids of the items whose cells meet [lo, hi]: ascending, each once, a superset of those
    // whose bounds meet it (the caller tests them exactly).
    void Query(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, std::vector<int>& out) const;

  private:
    std::int64_t Cell(double v) const;
    double cell_m_;
    std::unordered_map<std::int64_t, std::vector<int>> cells_;
    std::vector<int> large_;
    int count_ = 0;
};

}  // namespace mocapnav::scene
