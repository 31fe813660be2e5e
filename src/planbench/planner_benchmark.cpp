#include "planbench/planner_benchmark.h"

#include <unistd.h>

#include <chrono>
#include <map>

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <ompl/base/PlannerStatus.h>

#include "core/error.h"
#include "core/stage.h"
#include "motiondb/behaviour_classifier.h"
#include "planner/path_clearance.h"
#include "planner/planner.h"
#include "scenario/pipeline.h"
#include "scenario/plan_step.h"
#include "segment/path_segmenter.h"

namespace mocapnav::planbench {
namespace {

std::string UtcNow() {
    return fmt::format(
        "{:%Y-%m-%d %H:%M:%S}",
        fmt::gmtime(std::chrono::system_clock::to_time_t(std::chrono::system_clock::now())));
}

// The behaviour sequence the pipeline would find on this path; {"unclassifiable"} when the
// segmenter cannot cut it (an OMPL path whose heights jump within one sample).
std::vector<std::string> Behaviours(const scenario::SharedResources& shared,
                                    const std::vector<planner::PathSample>& path, double fps) {
    const planner::BoxHeights neutral = shared.character.box_model.Neutral();
    try {
        const auto pieces = segment::SegmentPath(path, neutral, fps, segment::SegmentationParams{});
        const motiondb::BehaviourClassifier classifier(shared.db);
        std::vector<std::string> labels;
        for (const auto& s :
             segment::ClassifySegments(path, pieces, classifier, neutral, shared.db.config().vector,
                                       shared.db.config().cutting.window_s))
            labels.push_back(s.label);
        return labels;
    } catch (const core::InternalError&) {
        return {"unclassifiable"};
    }
}

PlannerRun RunOnce(const scenario::SharedResources& shared, const scene::Scene& scene,
                   const planner::BoxModelChecker& checker, planner::PlannerKind kind,
                   std::uint64_t seed, const BenchOptions& o) {
    planner::PlannerSettings ps =
        scenario::PlannerSettingsFor(scene, scenario::ScenarioSettingsFrom(scene));
    ps.kind = kind;
    ps.seed = seed;
    ps.ompl_max_time_s = o.max_time_s;
    ps.plain_sight = false;  // the roadmap is what is measured, in plain sight or not
    const planner::BoxModelParams& box = shared.character.box_model;
    planner::PlanResult r;
    long checks = 0;
    if (planner::IsOmplBaseline(kind)) {
        r = planner::PlanOmplBaseline(scene, box, ps);
        checks = r.learning.collision_tests;
    } else {
        planner::Planner p(scene, box, ps);
        r = p.Plan({scene.start.x, scene.start.y, scene.start.heading_rad},
                   {scene.goal.x, scene.goal.y, scene.goal.heading_rad});
        checks = p.context().world().tests();  // learning, query and smoothing
    }
    PlannerRun run;
    run.planner = std::string(planner::PlannerKindName(kind));
    run.seed = seed;
    run.solved = r.solved();
    run.status = r.solved() ? "solved" : std::string(planner::PlanStatusName(r.status));
    run.learning_s = r.learning.seconds;
    run.query_s = r.query.seconds;
    run.simplification_s = r.smoothing.seconds;
    run.time_s = run.learning_s + run.query_s;
    run.chainmail_repairs = r.learning.repaired_samples;
    run.collision_checks = checks;
    run.graph_states = r.learning.milestones;
    run.graph_motions = r.learning.edges;
    if (!run.solved) return run;
    run.raw_length_m = r.raw_length_m;
    // What the character walks: the final path's arc length on the floor, for every planner
    // (OMPL's own length of an 8-DOF path counts height and heading changes too).
    run.length_m = r.samples.empty() ? r.raw_length_m : r.samples.back().s_m;
    run.clearance_m = planner::PathClearance(checker, r.samples);
    run.labels = Behaviours(shared, r.samples, ps.fps);
    run.matches_expected =
        !scene.expected_behaviours.empty() && run.labels == scene.expected_behaviours;
    return run;
}

std::string Hostname() {
    char name[256] = {};
    return gethostname(name, sizeof(name) - 1) == 0 ? name : "UNKNOWN";
}

}  // namespace

SceneBenchmark BenchmarkScene(const scenario::SharedResources& shared, const scene::Scene& scene,
                              const std::filesystem::path& scene_file, const BenchOptions& o) {
    SceneBenchmark b;
    b.scene = scene.name;
    b.scene_file = scene_file;
    b.expected = scene.expected_behaviours;
    b.started_utc = UtcNow();
    const core::Stopwatch watch;
    const planner::CollisionWorld world(scene);
    const planner::BoxModelChecker checker(world, shared.character.box_model);
    for (planner::PlannerKind kind : o.planners) {
        for (int i = 0; i < o.runs; ++i) {
            core::ThrowIfInterrupted();
            b.runs.push_back(
                RunOnce(shared, scene, checker, kind, o.first_seed + static_cast<unsigned>(i), o));
        }
    }
    b.total_s = watch.Elapsed();
    return b;
}

namespace {

// A run's properties by name, sorted, as OMPL writes them.
std::map<std::string, std::string> RunProperties(const PlannerRun& r) {
    const auto status =
        r.solved ? ompl::base::PlannerStatus::EXACT_SOLUTION : ompl::base::PlannerStatus::TIMEOUT;
    return std::map<std::string, std::string>{
        {"approximate solution BOOLEAN", "0"},
        {"behaviour sequence STRING",
         r.labels.empty() ? std::string("none") : fmt::format("{}", fmt::join(r.labels, "-"))},
        {"behaviour sequence matches BOOLEAN", r.matches_expected ? "1" : "0"},
        {"chainmail repairs INTEGER", std::to_string(r.chainmail_repairs)},
        {"clearance REAL", fmt::format("{}", r.clearance_m)},
        {"collision checks INTEGER", std::to_string(r.collision_checks)},
        {"correct solution BOOLEAN", r.solved ? "1" : "0"},
        {"graph motions INTEGER", std::to_string(r.graph_motions)},
        {"graph states INTEGER", std::to_string(r.graph_states)},
        {"learning time REAL", fmt::format("{}", r.learning_s)},
        {"query time REAL", fmt::format("{}", r.query_s)},
        {"seed INTEGER", std::to_string(r.seed)},
        {"simplification time REAL", fmt::format("{}", r.simplification_s)},
        {"simplified solution length REAL", fmt::format("{}", r.length_m)},
        {"solution length REAL", fmt::format("{}", r.raw_length_m)},
        {"solved BOOLEAN", r.solved ? "1" : "0"},
        {"status ENUM", std::to_string(static_cast<int>(status))},
        {"time REAL", fmt::format("{}", r.time_s)},
    };
}

}  // namespace

std::string OmplLog(const SceneBenchmark& b, const BenchOptions& o, const std::string& cpu) {
    std::string out = fmt::format("OMPL version {}\n", MOCAPNAV_OMPL_VERSION);
    out += fmt::format("Experiment {}\n0 experiment properties\n", b.scene);
    out += fmt::format("Running on {}\nStarting at {}.000000\n", Hostname(), b.started_utc);
    out += fmt::format(
        "<<<|\nmocapnav bench planners: scene {} (file {}), reduced model of 5 boxes; the PRMs "
        "with cubic Bezier local paths, OMPL's planners over all 8 DOF with straight motions\n"
        "|>>>\n<<<|\n{}\n|>>>\n",
        b.scene, b.scene_file.string(), cpu);
    out += fmt::format("{} is the random seed\n", o.first_seed);
    out += fmt::format("{} seconds per run\n4096 MB per run\n{} runs per planner\n", o.max_time_s,
                       o.runs);
    out += fmt::format("{} seconds spent to collect the data\n", b.total_s);
    out += "1 enum type\nstatus";
    for (int i = 0; i < ompl::base::PlannerStatus::TYPE_COUNT; ++i)
        out += fmt::format(
            "|{}", ompl::base::PlannerStatus(static_cast<ompl::base::PlannerStatus::StatusType>(i))
                       .asString());
    out += fmt::format("\n{} planners\n", o.planners.size());
    for (planner::PlannerKind kind : o.planners) {
        const std::string name(planner::PlannerKindName(kind));
        out += fmt::format("geometric_{}\n0 common properties\n", name);
        std::vector<const PlannerRun*> runs;
        for (const PlannerRun& r : b.runs)
            if (r.planner == name) runs.push_back(&r);
        const auto names = RunProperties(PlannerRun{});
        out += fmt::format("{} properties for each run\n", names.size());
        for (const auto& [prop, value] : names) out += prop + "\n";
        out += fmt::format("{} runs\n", runs.size());
        for (const PlannerRun* r : runs) {
            for (const auto& [prop, value] : RunProperties(*r)) out += value + "; ";
            out += "\n";
        }
        out += ".\n";
    }
    return out;
}

}  // namespace mocapnav::planbench
