#pragma once
// Collision of the five-box model against a scene, and the Chainmail repair of a colliding
// configuration (paper Sec. 6.1): boxes are pushed up (over a low obstacle: jump) or down
// (under a high one: bend) until the model is free or a joint limit is reached; below the
// deepest bend the model lies down into the crawl posture.

#include <array>
#include <string>
#include <vector>

#include "planner/box_model.h"
#include "planner/collision_world.h"
#include "scene/scene.h"

namespace mocapnav::planner {

// The obstacle intervals above each box's footprint at one floor pose.
struct PoseIntervals {
    std::array<std::vector<Interval>, kNumBoxes> boxes;
    bool inside_floor = true;
};

enum class RepairMode { kChainmail, kNone };  // kNone: the plain 2-D PRM (heights stay neutral)

struct RepairResult {
    bool freed = false;
    BoxHeights heights{};
    bool moved = false;  // heights differ from neutral
    std::string why;     // when not freed: "outside the floor", "joint limit", ...
};

class BoxModelChecker {
  public:
    BoxModelChecker(const CollisionWorld& world, const BoxModelParams& params)
        : world_(world), params_(params) {}

    // Footprint of box `box` at a floor pose with heading direction `forward` (unit).
    Footprint BoxFootprint(int box, const Eigen::Vector2d& position,
                           const Eigen::Vector2d& forward) const;
    void Query(const Eigen::Vector2d& position, const Eigen::Vector2d& forward,
               PoseIntervals& out) const;
    // Whether every box is free at these heights.
    bool IsFree(const PoseIntervals& intervals, const BoxHeights& h) const;
    bool IsFree(const Eigen::Vector2d& position, const Eigen::Vector2d& forward,
                const BoxHeights& h) const;
    // Chainmail repair from the neutral heights: the "up" and "down" strategies are both
    // tried and the one that moves the boxes least is kept; where "down" reaches the bend's
    // joint limits, the crawl posture is tried instead.
    RepairResult Repair(const PoseIntervals& intervals,
                        RepairMode mode = RepairMode::kChainmail) const;
    RepairResult Repair(const Eigen::Vector2d& position, const Eigen::Vector2d& forward,
                        RepairMode mode = RepairMode::kChainmail) const;

    const BoxModelParams& params() const { return params_; }
    const CollisionWorld& world() const { return world_; }

  private:
    RepairResult RepairOneWay(const PoseIntervals& intervals, bool up) const;
    const CollisionWorld& world_;
    const BoxModelParams& params_;
};

}  // namespace mocapnav::planner
