// mocapnav plan SCENE.yaml -o OUTDIR: the planner of paper Sec. 6.1 on one scene.

#include <cstdio>

#include <fmt/format.h>

#include "app/commands.h"
#include "core/error.h"
#include "core/log.h"
#include "planner/planner.h"
#include "scenario/character.h"
#include "scenario/pipeline.h"
#include "scenario/plan_outputs.h"
#include "scenario/plan_step.h"
#include "scene/scene.h"

namespace mocapnav::app {
namespace {

struct PlanOptions {
    std::string scene, output = "plan_out", roadmap, planner = "chainmail-prm";
    long seed = -1;
    int milestones = 0;
    double stature = 0, max_planning_s = -1, max_planning_mb = -1;
    bool json = false;
    DataOptions data;
};

// What the roadmap was: "learned 250 milestones, 1201 edges in 80.1 ms", loaded, grown, or
// not needed.
std::string RoadmapPhrase(const planner::PlanResult& r) {
    if (r.plain_sight) return "start and goal in plain sight, no roadmap learned";
    return fmt::format(
        "{} {} milestones{}, {} edges in {:.1f} ms", r.roadmap_loaded ? "loaded" : "learned",
        r.learning.milestones,
        r.grown_from_milestones > 0
            ? fmt::format(" (grown from {}: no connection on those)", r.grown_from_milestones)
            : "",
        r.learning.edges, 1e3 * r.learning.seconds);
}

void RunPlan(const PlanOptions& o) {
    const scene::Scene scene = scene::LoadScene(o.scene);
    ScenarioSettings s = ScenarioSettingsFrom(scene);
    s.planner = planner::PlannerKindOption("--planner", o.planner);
    s.seed = o.seed;
    s.max_planning_s = o.max_planning_s;
    s.max_planning_mb = o.max_planning_mb;
    planner::PlannerSettings settings = PlannerSettingsFor(scene, s);
    if (o.milestones > 0) settings.milestones = o.milestones;
    const Character character =
        o.stature > 0 ? CharacterFromStature(o.stature) : ResolveCharacter(o.data);
    PlanStep step;
    PlanScene(scene, character.box_model, settings, o.roadmap, step);
    const planner::PlanResult& result = step.plan;
    WritePlanOutputs(o.output, result, scene, settings, character,
                     step.planner ? step.planner->roadmap_or_null() : nullptr);
    const auto j = PlanJson(result, scene, settings, character);
    if (o.json) {
        std::printf("%s\n", j.dump(2).c_str());
    } else {
        std::printf("%s: %s%s%s\n", scene.name.c_str(),
                    std::string(planner::PlanStatusName(result.status)).c_str(),
                    result.reason.empty() ? "" : ": ", result.reason.c_str());
        std::printf("  %s: %s; query %.2f ms; smoothing %.2f ms\n",
                    std::string(planner::PlannerKindName(result.kind)).c_str(),
                    RoadmapPhrase(result).c_str(), 1e3 * result.query.seconds,
                    1e3 * result.smoothing.seconds);
        std::printf(
            "  path %.2f m searched -> %.2f m shortcut -> %.2f m smoothed, %zu frames; outputs in "
            "%s\n",
            result.raw_length_m, result.shortcut_length_m, result.smoothed_length_m,
            result.samples.size(), o.output.c_str());
    }
    // Outputs are written either way; a scene without a path is still a failed command.
    if (!result.solved()) {
        throw core::InputError(
            {o.scene},
            fmt::format("no path ({}): {}", planner::PlanStatusName(result.status), result.reason));
    }
}

}  // namespace

void AddPlanCommand(CLI::App& app) {
    static PlanOptions o;
    auto* cmd = app.add_subcommand(
        "plan", "plan a path for the five-box model (PRM + Chainmail, Bezier local paths)");
    cmd->add_option("scene", o.scene, "scene file")->required()->check(CLI::ExistingFile);
    cmd->add_option("-o,--output", o.output, "output folder");
    cmd->add_option("--seed", o.seed, "random seed (default: the scene's)");
    cmd->add_option("--roadmap", o.roadmap,
                    "roadmap file: loaded when it exists, else learned and saved there");
    cmd->add_option("--planner", o.planner,
                    planner::PlannerKindNames() +
                        " (default: chainmail-prm, the paper's; prm2d: no Chainmail; the rest "
                        "OMPL's over 8 DOF)");
    cmd->add_option("--milestones", o.milestones, "roadmap size (default: the scene's, else 250)");
    AddPlanningBudgetOptions(*cmd, o.max_planning_s, o.max_planning_mb);
    cmd->add_option("--stature", o.stature,
                    "size the box model for this stature instead of the character clip");
    cmd->add_flag("--json", o.json, "print plan.json");
    AddDataOptions(*cmd, o.data);
    cmd->callback([] { RunPlan(o); });
}

}  // namespace mocapnav::app
