// mocapnav run SCENE.yaml -o OUTDIR: plan -> segment -> classify -> synthesize (-> render).

#include <unistd.h>

#include <cstdio>

#include <fmt/format.h>

#include "app/commands.h"
#include "app/render_options.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "report/figure.h"
#include "retarget/humanoid_skeleton.h"
#include "scenario/crowd_render.h"
#include "scenario/crowd_scenario.h"
#include "scenario/pipeline.h"
#include "scenario/plan_step.h"
#include "scenario/scenario.h"

namespace mocapnav::app {
namespace {

struct RunOptions {
    std::string scene, output = "run_out", planner = "chainmail-prm",
                       transition = "inertialization", config, roadmap, skeleton, figures = "draw";
    long seed = -1;
    double max_planning_s = -1, max_planning_mb = -1;
    bool no_render = false, no_ik = false, no_video = false;
    int strobe = 8;
    RenderCli render;
    double margin_s = -1;
    DataOptions data;
};

void PrintSummary(const scene::Scene& scene, const ScenarioResult& r, const std::string& output) {
    const auto& q = r.synthesis_metrics["quality"];
    std::printf("%s: %s (paper: %s)\n", scene.name.c_str(),
                fmt::format("{}", fmt::join(r.labels(), "-")).c_str(),
                fmt::format("{}", fmt::join(scene.expected_behaviours, "-")).c_str());
    std::printf(
        "  %zu frames; root deviation %.3f m max; foot skating %.4f m/s (%.0f%% less than without "
        "IK);\n"
        "  %d frames penetrating > 1 cm (deepest %.3f m); transition speed jump %.2f rad/s\n",
        r.motion.frames.size(), q["root_deviation_max_m"].get<double>(),
        q["foot_skating_mps"].get<double>(),
        100 * r.synthesis_metrics["comparisons"]["foot_skating_reduction"].get<double>(),
        q["penetrating_frames"].get<int>(), q["penetration_max_m"].get<double>(),
        q["transition_speed_jump_rad_per_s"].get<double>());
    if (r.render) {
        std::printf("  rendered %d frames (%.0f ms a frame, %.1f Mrays/s)\n", r.render->frames,
                    1e3 * r.render->render_s / std::max(1, r.render->frames),
                    1e-6 * r.render->rays.rays_per_second());
    }
    std::printf("  timings: %s\n  outputs in %s\n", r.times.ToString().c_str(), output.c_str());
}

// The frames rendered so far, on one line of a terminal.
void RenderProgressLine(int done, int total) {
    std::fprintf(stderr, "\rrender: frame %d of %d", done, total);
    if (done == total) std::fprintf(stderr, "\n");
}

// A scene of many characters: planned together, each synthesized; crowd.json says how it went.
void RunCrowd(const scene::Scene& scene, const ScenarioSettings& s, const RunOptions& o) {
    const auto shared = BuildSharedResources(o.data, LoadDatabaseConfig(o.config));
    const CrowdResult r = RunCrowdScenario(*shared, scene, s, o.output);
    if (s.render) {
        const render::SequenceReport rendered =
            RenderCrowd(*shared, scene, r, s.render_options, o.output, s.render_progress);
        core::WriteFileAtomic(std::filesystem::path(o.output) / "render.json",
                              rendered.ToJson().dump(2) + "\n");
        std::printf("rendered %d frames (%.0f ms a frame)\n", rendered.frames,
                    1e3 * rendered.render_s / std::max(1, rendered.frames));
    }
    std::printf(
        "%s: %d of %zu characters solved (%d planning orders); closest bodies %.3f m apart "
        "(%zu pairs under %.2f m)\n  roadmap %.2f s, planning %.2f s, synthesis %.2f s, "
        "separation check %.2f s; outputs in %s\n",
        scene.name.c_str(), r.plan.solved(), r.plan.agents.size(), r.plan.orders_tried,
        r.separation.min_m, r.separation.under_margin.size(), r.margin_m, r.roadmap_s,
        r.plan.seconds, r.synthesis_s, r.separation_s, o.output.c_str());
    if (!r.separation.under_margin.empty()) ExitCode() = 1;
}

void RunRun(const RunOptions& o) {
    const scene::Scene scene = scene::LoadScene(o.scene);
    ScenarioSettings s = ScenarioSettingsFrom(scene);
    s.planner = planner::PlannerKindOption("--planner", o.planner);
    if (!synthesis::ParseTransitionMode(o.transition, s.synthesis.transition)) {
        throw core::InputError(fmt::format(
            "--transition {}: expected cut, crossfade or inertialization", o.transition));
    }
    if (!report::ParseFigureMode(o.figures, s.figures))
        throw core::InputError(
            fmt::format("--figures {}: expected draw, script or none", o.figures));
    s.seed = o.seed;
    s.max_planning_s = o.max_planning_s;
    s.max_planning_mb = o.max_planning_mb;
    s.roadmap = o.roadmap;
    s.skeleton = o.skeleton;
    // A skeleton that cannot be retargeted onto fails now, not after planning.
    if (!o.skeleton.empty()) retarget::LoadHumanoidSkeleton(o.skeleton);
    s.synthesis.foot_ik = !o.no_ik;
    if (o.margin_s >= 0) s.segmentation.margin_s = o.margin_s;
    s.render = !o.no_render;
    s.render_options = o.render.Resolve(!o.no_video, o.strobe);
    if (isatty(fileno(stderr))) s.render_progress = RenderProgressLine;
    if (!scene.characters.empty()) return RunCrowd(scene, s, o);
    const auto shared = BuildSharedResources(o.data, LoadDatabaseConfig(o.config));
    const ScenarioResult r = RunScenario(*shared, scene, s, o.output);
    using core::ScenarioStatus;
    if (r.status != ScenarioStatus::kOk && r.status != ScenarioStatus::kPenetrating) {
        throw core::InputError(
            {o.scene}, fmt::format("{} ({}): {}",
                                   r.status == ScenarioStatus::kNoMotion ? "no motion" : "no path",
                                   core::ScenarioStatusName(r.status), r.error));
    }
    PrintSummary(scene, r, o.output);
    // Written and shown, but wrong: the exit status says so.
    if (r.status == ScenarioStatus::kPenetrating) {
        std::fprintf(stderr, "error: %s: penetrating: %s\n", o.scene.c_str(), r.error.c_str());
        ExitCode() = 1;
    }
}

}  // namespace

void AddRunCommand(CLI::App& app) {
    static RunOptions o;
    auto* cmd =
        app.add_subcommand("run", "plan, segment, classify and synthesize one scene (then render)");
    cmd->add_option("scene", o.scene, "scene file")->required()->check(CLI::ExistingFile);
    cmd->add_option("-o,--output", o.output, "output folder");
    cmd->add_option("--seed", o.seed, "random seed (default: the scene's)");
    AddPlanningBudgetOptions(*cmd, o.max_planning_s, o.max_planning_mb);
    cmd->add_option("--planner", o.planner,
                    planner::PlannerKindNames() + " (default: chainmail-prm, the paper's)");
    cmd->add_option("--roadmap", o.roadmap,
                    "roadmap file: loaded when it exists, else learned and saved there");
    cmd->add_option("--transition", o.transition,
                    "cut, crossfade (the paper's interpolation) or inertialization");
    cmd->add_option("--segment-margin", o.margin_s,
                    "frames added around each height change, in seconds (default 0.5)");
    cmd->add_option("--config", o.config, "motion database config YAML");
    cmd->add_option("--skeleton", o.skeleton,
                    "write motion.bvh on this BVH file's humanoid skeleton (retargeted)")
        ->check(CLI::ExistingFile);
    cmd->add_option("--figures", o.figures,
                    "draw (default), script (their data and gnuplot scripts only) or none");
    cmd->add_flag("--no-ik", o.no_ik, "skip the foot-contact IK pass");
    cmd->add_flag("--no-render", o.no_render, "stop after synthesis");
    cmd->add_flag("--no-video", o.no_video, "render frames and the strobe but no video");
    cmd->add_option("--strobe", o.strobe, "poses in strobe.png (0: none)");
    AddRenderOptions(*cmd, o.render);
    AddDataOptions(*cmd, o.data);
    cmd->callback([] { RunRun(o); });
}

}  // namespace mocapnav::app
