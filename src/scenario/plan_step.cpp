#include "scenario/plan_step.h"

#include <filesystem>

namespace mocapnav::scenario {

ScenarioSettings ScenarioSettingsFrom(const scene::Scene& scene) {
    ScenarioSettings s;
    if (scene.render.fps) s.synthesis.fps = *scene.render.fps;
    return s;
}

planner::PlannerSettings PlannerSettingsFor(const scene::Scene& scene,
                                            const ScenarioSettings& settings) {
    planner::PlannerSettings s;
    s.seed = scene.seed;
    if (scene.planner.milestones) s.milestones = *scene.planner.milestones;
    if (scene.planner.neighbours) s.neighbours = *scene.planner.neighbours;
    if (scene.planner.walk_speed_mps) s.walk_speed_mps = *scene.planner.walk_speed_mps;
    if (scene.planner.resolution_m) s.resolution_m = *scene.planner.resolution_m;
    if (scene.planner.plain_sight) s.plain_sight = *scene.planner.plain_sight;
    s.kind = settings.planner;
    if (settings.seed >= 0) s.seed = static_cast<std::uint64_t>(settings.seed);
    if (settings.max_planning_s >= 0) s.max_planning_s = settings.max_planning_s;
    if (settings.max_planning_mb >= 0) s.max_planning_mb = settings.max_planning_mb;
    s.fps = settings.synthesis.fps;
    return s;
}

void PlanScene(const scene::Scene& scene, const planner::BoxModelParams& box,
               planner::PlannerSettings settings, const std::string& roadmap, PlanStep& out) {
    if (planner::IsOmplBaseline(settings.kind)) {
        out.plan = planner::PlanOmplBaseline(scene, box, settings);
        return;
    }
    settings.plain_sight &= roadmap.empty();  // a roadmap to save must be learned
    planner::Planner& p = out.planner.emplace(scene, box, settings);
    const bool reuse = !roadmap.empty() && std::filesystem::exists(roadmap);
    if (reuse) p.LoadRoadmap(roadmap);
    out.plan = p.Plan({scene.start.x, scene.start.y, scene.start.heading_rad},
                      {scene.goal.x, scene.goal.y, scene.goal.heading_rad});
    if (!roadmap.empty() && !reuse && out.plan.status != planner::PlanStatus::kPlanningBudget)
        p.roadmap().Save(roadmap);
}

}  // namespace mocapnav::scenario
