#pragma once
// The query phase (paper Sec. 6.1): connect start and goal to the roadmap, then search it.
// Headings are lines on the roadmap; a walker may not reverse at a milestone, so the search
// runs over (milestone, direction along its line) pairs, and start and goal connect with
// their headings fixed.

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/scenario_status.h"
#include "planner/roadmap.h"
#include "scene/scene.h"

namespace mocapnav::planner {

class PlanningContext;

// A point of a planned path and the direction of travel there (unit).
struct Waypoint {
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    Eigen::Vector2d direction = Eigen::Vector2d::UnitX();
};

enum class PlanStatus {
    kSolved,
    kStartBlocked,
    kGoalBlocked,
    kNoConnection,
    kInvalidPath,
    kPlanningBudget,  // the time or memory budget ran out first
};
// "solved", "start_blocked", "goal_blocked", "no_connection", "invalid_path",
// "planning_budget".
std::string_view PlanStatusName(PlanStatus status);
// The scenario status a plan that failed with `status` ends with (kSolved: kOk).
core::ScenarioStatus ScenarioStatusOf(PlanStatus status);

struct QueryStats {
    double seconds = 0;
    long start_connections = 0,
         goal_connections = 0;   // local paths that linked them to the roadmap
    long connection_checks = 0;  // local paths tried
    long expanded = 0;           // search nodes settled
};

struct QueryResult {
    PlanStatus status = PlanStatus::kNoConnection;
    std::string reason;
    std::vector<Waypoint> waypoints;  // start, milestones, goal
    double length_m = 0;
    QueryStats stats;
};

// Start and goal in plain sight of each other: the local path straight between them, checked
// as a roadmap edge is, without a roadmap. Solved with the two waypoints, or not (the reason
// says whether an end is blocked).
QueryResult ConnectDirectly(const PlanningContext& context, const scene::FloorPose& start,
                            const scene::FloorPose& goal);

// Connects and searches; the roadmap is only read (a loaded roadmap is never rebuilt).
QueryResult QueryRoadmap(const PlanningContext& context, const Roadmap& roadmap,
                         const std::vector<std::vector<int>>& adjacency,
                         const scene::FloorPose& start, const scene::FloorPose& goal);

}  // namespace mocapnav::planner
