#pragma once
// Settings of the planners, with the defaults used for the paper's scenes.

#include <cstdint>
#include <string>
#include <string_view>

#include "planner/bezier.h"

namespace mocapnav::planner {

enum class PlannerKind {
    kChainmailPrm,  // the paper's planner: PRM whose colliding samples Chainmail repairs
    kPrm2d,         // the same PRM without Chainmail: it must walk around everything
    kRrtConnect,    // OMPL's RRT-Connect over all 8 DOF, heights sampled like the rest
    kLazyPrm,       // OMPL's LazyPRM over all 8 DOF: edges checked only on a candidate path
    kBitStar,       // OMPL's BIT* over all 8 DOF, stopped at its first solution (not
                    // reproducible: its GNAT draws from OMPL's process-wide random stream)
    kRrtStar,       // OMPL's RRT* over all 8 DOF, stopped at its first solution
    kRrt,           // OMPL's RRT (one tree, goal bias 5%) over all 8 DOF
};
// The planners that are OMPL's own over all 8 DOF (straight-line motions, no Chainmail).
bool IsOmplBaseline(PlannerKind kind);
std::string_view PlannerKindName(PlannerKind kind);
bool ParsePlannerKind(std::string_view name, PlannerKind& kind);
// Every planner, in the order the help lists them.
inline constexpr PlannerKind kPlannerKinds[] = {
    PlannerKind::kChainmailPrm, PlannerKind::kPrm2d,   PlannerKind::kRrtConnect, PlannerKind::kRrt,
    PlannerKind::kRrtStar,      PlannerKind::kBitStar, PlannerKind::kLazyPrm};
// "chainmail-prm, prm2d, rrtconnect, rrt, rrtstar, bitstar or lazyprm".
std::string PlannerKindNames();
// The planner `name` names; else core::InputError "OPTION NAME: expected <the names>".
PlannerKind PlannerKindOption(std::string_view option, std::string_view name);

struct PlannerSettings {
    PlannerKind kind = PlannerKind::kChainmailPrm;
    int milestones = 250;  // the roadmap grows to this count, not for a time (deterministic)
    // A query that finds start and goal in different components learns the roadmap again with
    // twice the milestones, up to this many times `milestones`, before it gives up (a maze's
    // narrow passage: 250 missed it, 2000 found it). 1: never.
    int grow_factor = 16;
    int neighbours = 10;        // PRM connects each milestone to its k nearest
    int query_neighbours = 30;  // milestones tried when connecting a start or goal
    // Arc length between checks along a local path. Every box footprint is at least 0.24 m
    // deep along the travel direction, so no obstacle slips between two checks; the final
    // path is re-checked every dense_check_m.
    double resolution_m = 0.08;
    LocalPathLimits limits;
    double walk_speed_mps = 1.2;  // for sampling the path in time
    double fps = 30;              // path samples per second (the animation's frame rate)
    double dense_check_m = 0.01;  // final re-check of the path
    int smoothing_passes = 6;
    long rrt_max_iterations = 20000;  // termination checks of an OMPL baseline (deterministic)
    double ompl_max_time_s = 30;      // and a wall-clock guard behind it
    // The wall-clock budget of one query, learning and growing the roadmap included: past it the
    // query ends with planning_budget. 0: none. A desktop's patience, not a scene's need (the
    // paper scenes take well under a second).
    double max_planning_s = 300;
    // The memory the same query may take, in MB (the process's resident set grown): past it,
    // planning_budget too. 0: none. A desktop's RAM, far above what a roadmap of millions of
    // milestones takes.
    double max_planning_mb = 4096;
    // Before learning a roadmap, try the local path straight from start to goal: start and goal
    // in plain sight of each other need no roadmap of the whole floor. Off where the roadmap
    // itself is wanted (saved for later queries, or measured).
    bool plain_sight = true;
    double rrt_range_m = 0.6;
    std::uint64_t seed = 1;
    std::string ToString() const;
};

}  // namespace mocapnav::planner
