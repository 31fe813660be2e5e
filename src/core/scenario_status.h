#pragma once
// How a scenario ends: with its motion, or why it has none. One enum for the whole pipeline;
// the names are what metrics.json, plan.json, scene files' `expected: {status: ...}`, the
// batch's progress and the report read and write.

#include <optional>
#include <string_view>

namespace mocapnav::core {

enum class ScenarioStatus {
    kOk,
    // The planner's refusals and failures (planner::PlanStatus's, bar kSolved).
    kStartBlocked,
    kGoalBlocked,
    kNoConnection,
    kInvalidPath,
    kPlanningBudget,
    kNoMotion,     // a path, but no motion synthesized along it
    kPenetrating,  // a motion, with the body inside an obstacle
    kFailed,       // the scenario's worker failed (the batch's error says why)
    kInterrupted,  // stopped by Ctrl-C or SIGTERM
};

// "ok", "start_blocked", "goal_blocked", "no_connection", "invalid_path", "planning_budget",
// "no_motion", "penetrating", "failed", "interrupted".
std::string_view ScenarioStatusName(ScenarioStatus status);
// The status of a name, or nullopt for a name that is none.
std::optional<ScenarioStatus> ParseScenarioStatus(std::string_view name);
// The refusals a generated scene may expect: the start or goal blocked, or no connection.
bool IsExpectableRefusal(ScenarioStatus status);
// The status a file names (metrics.json's "status"): kFailed for a missing or unknown name.
ScenarioStatus ReadScenarioStatus(std::string_view name);

}  // namespace mocapnav::core
