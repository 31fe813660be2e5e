// Planner speed on the four paper scenes, one core, in one run: the Chainmail PRM's learning
// phase, a query on the saved roadmap, and the same for prm2d and rrtconnect; hardware-neutral
// counts are reported as counters. The paper: 7.02 s (walk-around), 3.56 s (composite).
//   build/release/bench/planner_bench

#include <benchmark/benchmark.h>

#include <filesystem>

#include "core/build_info.h"
#include "planner/planner.h"
#include "scene/scene.h"

namespace fs = std::filesystem;
using namespace mocapnav;

namespace {

const char* kScenes[] = {"walk-around", "walk-jump-walk", "walk-bend-walk", "composite"};

const scene::Scene& Scene(int i) {
    static std::vector<scene::Scene> scenes = [] {
        std::vector<scene::Scene> v;
        for (const char* name : kScenes) {
            v.push_back(
                scene::LoadScene(core::SourceDir() / "scenes" / (std::string(name) + ".yaml")));
        }
        return v;
    }();
    return scenes[static_cast<size_t>(i)];
}

// The default character's box model (CMU 02_01: measured walking point heights, 1.57 m).
const planner::BoxModelParams& Params() {
    static const planner::BoxModelParams p =
        planner::BoxModelParams::FromPointHeights({0.12, 0.48, 0.97, 1.21, 1.38}, 1.57);
    return p;
}

planner::PlannerSettings Settings(const scene::Scene& s, planner::PlannerKind kind) {
    planner::PlannerSettings settings;
    settings.kind = kind;
    settings.seed = s.seed;
    return settings;
}

void Counters(benchmark::State& state, const planner::LearningStats& l) {
    state.counters["nodes"] = static_cast<double>(l.milestones);
    state.counters["edges"] = static_cast<double>(l.edges);
    state.counters["local_paths"] = static_cast<double>(l.curve_checks);
    state.counters["collision_tests"] = static_cast<double>(l.collision_tests);
    state.counters["repairs"] = static_cast<double>(l.repaired_samples);
}

void BM_Learn(benchmark::State& state, planner::PlannerKind kind) {
    const scene::Scene& s = Scene(static_cast<int>(state.range(0)));
    planner::LearningStats last;
    for (auto _ : state) {
        planner::Planner p(s, Params(), Settings(s, kind));
        last = p.Learn().stats;
    }
    Counters(state, last);
    state.SetLabel(s.name);
}

void BM_QueryOnSavedRoadmap(benchmark::State& state, planner::PlannerKind kind) {
    const scene::Scene& s = Scene(static_cast<int>(state.range(0)));
    const fs::path file = fs::temp_directory_path() / ("mocapnav_bench_" + s.name + ".roadmap");
    {
        planner::Planner p(s, Params(), Settings(s, kind));
        p.Learn().Save(file);
    }
    planner::Planner p(s, Params(), Settings(s, kind));
    p.LoadRoadmap(file);
    bool solved = false;
    for (auto _ : state) {
        const planner::PlanResult r = p.Plan({s.start.x, s.start.y, s.start.heading_rad},
                                             {s.goal.x, s.goal.y, s.goal.heading_rad});
        solved = r.solved();
        benchmark::DoNotOptimize(r.samples.data());
    }
    state.counters["solved"] = solved ? 1 : 0;
    state.SetLabel(s.name);
}

void BM_RrtConnect(benchmark::State& state) {
    const scene::Scene& s = Scene(static_cast<int>(state.range(0)));
    bool solved = false;
    long states = 0;
    for (auto _ : state) {
        const planner::PlanResult r =
            planner::PlanOmplBaseline(s, Params(), Settings(s, planner::PlannerKind::kRrtConnect));
        solved = r.solved();
        states = r.rrt_states;
    }
    state.counters["solved"] = solved ? 1 : 0;
    state.counters["states"] = static_cast<double>(states);
    state.SetLabel(s.name);
}

BENCHMARK_CAPTURE(BM_Learn, chainmail_prm, planner::PlannerKind::kChainmailPrm)
    ->DenseRange(0, 3)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_QueryOnSavedRoadmap, chainmail_prm, planner::PlannerKind::kChainmailPrm)
    ->DenseRange(0, 3)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Learn, prm2d, planner::PlannerKind::kPrm2d)
    ->DenseRange(0, 3)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_QueryOnSavedRoadmap, prm2d, planner::PlannerKind::kPrm2d)
    ->DenseRange(0, 3)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RrtConnect)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
