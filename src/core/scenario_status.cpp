#include "core/scenario_status.h"

#include <array>
#include <utility>

namespace mocapnav::core {

namespace {

constexpr std::array<std::pair<ScenarioStatus, std::string_view>, 10> kNames = {{
    {ScenarioStatus::kOk, "ok"},
    {ScenarioStatus::kStartBlocked, "start_blocked"},
    {ScenarioStatus::kGoalBlocked, "goal_blocked"},
    {ScenarioStatus::kNoConnection, "no_connection"},
    {ScenarioStatus::kInvalidPath, "invalid_path"},
    {ScenarioStatus::kPlanningBudget, "planning_budget"},
    {ScenarioStatus::kNoMotion, "no_motion"},
    {ScenarioStatus::kPenetrating, "penetrating"},
    {ScenarioStatus::kFailed, "failed"},
    {ScenarioStatus::kInterrupted, "interrupted"},
}};

}  // namespace

std::string_view ScenarioStatusName(ScenarioStatus status) {
    for (const auto& [s, name] : kNames)
        if (s == status) return name;
    return "failed";
}

std::optional<ScenarioStatus> ParseScenarioStatus(std::string_view name) {
    for (const auto& [s, n] : kNames)
        if (n == name) return s;
    return std::nullopt;
}

ScenarioStatus ReadScenarioStatus(std::string_view name) {
    return ParseScenarioStatus(name).value_or(ScenarioStatus::kFailed);
}

bool IsExpectableRefusal(ScenarioStatus status) {
    return status == ScenarioStatus::kStartBlocked || status == ScenarioStatus::kGoalBlocked ||
           status == ScenarioStatus::kNoConnection;
}

}  // namespace mocapnav::core
