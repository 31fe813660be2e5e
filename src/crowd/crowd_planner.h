#pragma once
// Many characters on one roadmap (the multiple-query PRM the paper learns once per scene),
// planned by priority in space-time: in turn, each character queries the shared roadmap with
// the characters that stand still (those not yet gone, those already arrived) as obstacles,
// then chooses when to leave and how fast to walk so that it keeps its distance from every
// character planned before it, all along their timed paths; where its path meets one, it
// tries a detour around the place of the meeting too. The first order goes by the start's
// distance from the floor's middle, nearest first (a crowd's front row leaves first). A character
// that finds no plan is moved to the front of the order, and the whole crowd planned again.

#include <string>
#include <string_view>
#include <vector>

#include "planner/planner.h"
#include "scene/scene.h"

namespace mocapnav::crowd {

struct CrowdSettings {
    // Between two characters' centres: two bodies' reach (2 x 0.5 m: a foot a stride ahead of
    // the pelvis, an arm swinging out) and the 0.1 m margin the bodies keep.
    double spacing_m = 1.1;
    double time_step_s = 0.1;
    double wait_step_s = 0.5;  // departures tried this far apart
    // Speeds tried, as shares of a character's preferred one, no slower than the slowest walk
    // the locomotion clips blend (CMU's slow walks: 0.9-1.0 m/s).
    std::vector<double> speed_factors = {1.0, 0.85, 0.7};
    double min_speed_mps = 0.9;
    int reorders = 6;            // orders tried after the first
    int query_neighbours = 120;  // milestones tried to connect a start or goal
};

enum class AgentStatus { kSolved, kStartBlocked, kGoalBlocked, kNoRoute, kDeadlock };
// "solved", "start_blocked", "goal_blocked", "no_route", "deadlock".
std::string_view AgentStatusName(AgentStatus status);

struct AgentPlan {
    std::string name;
    AgentStatus status = AgentStatus::kNoRoute;
    std::string reason;
    planner::PlanResult plan;  // its samples at the speed chosen
    double depart_s = 0, speed_mps = 0, arrive_s = 0;
    double straight_m = 0;  // start to goal
    int priority = -1;      // its place in the planning order kept
    bool solved() const { return status == AgentStatus::kSolved; }
};

struct CrowdPlan {
    std::vector<AgentPlan> agents;  // in the scene's order
    int orders_tried = 1;
    double seconds = 0;
    // The smallest distance between two solved characters' centres over every time step.
    double min_centre_distance_m = 0;
    int solved() const;
};

// The scene's characters (one, named "character", for a scene with start and goal).
std::vector<scene::CharacterSpec> CharactersOf(const scene::Scene& scene);

// Plans every character of `scene` on `planner`'s roadmap (learned already; `planner` was
// made for `scene`). Deterministic: nothing here is random or threaded.
CrowdPlan PlanCrowd(const planner::Planner& planner, const scene::Scene& scene,
                    const CrowdSettings& settings = {});

}  // namespace mocapnav::crowd
