#pragma once
// Step 1 of a scenario, and the whole of `mocapnav plan`: the planner's settings (the scene's,
// with what the command line or the batch asks over them) and the plan.

#include <optional>
#include <string>

#include "planner/planner.h"
#include "planner/planner_settings.h"
#include "scenario/scenario.h"
#include "scene/scene.h"

namespace mocapnav::scenario {

// The settings a scene implies before any option is applied: its frame rate for the motion,
// and so for the path's samples.
ScenarioSettings ScenarioSettingsFrom(const scene::Scene& scene);

// The planner's settings: the defaults, the scene's 'planner' section over them, and the
// scenario's planner, seed, budgets and frame rate over those.
planner::PlannerSettings PlannerSettingsFor(const scene::Scene& scene,
                                            const ScenarioSettings& settings);

struct PlanStep {
    planner::PlanResult plan;
    std::optional<planner::Planner> planner;  // the PRM that planned (none for OMPL's planners)
};

// Plans the scene with the planner `settings` name: an OMPL baseline, or the PRM with the
// roadmap file loaded when it exists, else learned, and saved there unless the budget cut it
// short (a roadmap cut short is not the scene's). Without a roadmap file, start and goal in
// plain sight need no roadmap.
void PlanScene(const scene::Scene& scene, const planner::BoxModelParams& box,
               planner::PlannerSettings settings, const std::string& roadmap, PlanStep& out);

}  // namespace mocapnav::scenario
