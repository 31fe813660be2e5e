#pragma once
// The planners benchmarked the way OMPL's own benchmarks are: every planner K times on every
// scene with seeds 1..K, each run's time, success, path length, clearance, behaviour sequence,
// Chainmail repairs and collision checks recorded, then written as OMPL benchmark logs (one
// per scene, all planners in it), a CSV of every run, gnuplot box plots and a report.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "planner/planner_settings.h"
#include "scenario/scenario.h"
#include "scene/scene.h"

namespace mocapnav::planbench {

struct BenchOptions {
    std::vector<planner::PlannerKind> planners = {
        planner::PlannerKind::kChainmailPrm, planner::PlannerKind::kPrm2d,
        planner::PlannerKind::kRrtConnect, planner::PlannerKind::kRrt,
        planner::PlannerKind::kRrtStar};  // bitstar and lazyprm on request
    int runs = 10;
    std::uint64_t first_seed = 1;  // run r uses seed first_seed + r
    double max_time_s = 10;        // per run, as OMPL's maxTime (the baselines only)
};

struct PlannerRun {
    std::string planner;
    std::uint64_t seed = 0;
    bool solved = false;
    std::string status;  // solved, no_connection, ...
    double time_s = 0;   // learning + query (what a first path costs)
    double learning_s = 0, query_s = 0, simplification_s = 0;
    double raw_length_m = 0;  // the planner's own measure of the path it searched
    double length_m = 0;      // the final path's arc length on the floor (smoothed for the PRMs)
    double clearance_m = 0;
    std::vector<std::string> labels;  // the behaviour sequence found on the final path
    bool matches_expected = false;
    long chainmail_repairs = 0, collision_checks = 0, graph_states = 0, graph_motions = 0;
};

struct SceneBenchmark {
    std::string scene;
    std::filesystem::path scene_file;
    std::vector<std::string> expected;
    std::string started_utc;
    double total_s = 0;
    std::vector<PlannerRun> runs;  // planner-major, in BenchOptions order
};

// Runs every planner `runs` times on the scene (one thread, so timings are comparable).
SceneBenchmark BenchmarkScene(const scenario::SharedResources& shared, const scene::Scene& scene,
                              const std::filesystem::path& scene_file, const BenchOptions& o);

// The scene's runs in OMPL's benchmark log format (ompl::tools::Benchmark, OMPL 1.5), which
// ompl_benchmark_statistics.py turns into a Planner Arena database.
std::string OmplLog(const SceneBenchmark& b, const BenchOptions& o, const std::string& cpu);

// Into `dir`: SCENE.log per scene, runs.csv, fig_SCENE_{time,length,success}.png, index.html
// and report.md (per scene and planner: success, median and quartiles of time and length,
// median clearance, the sequence found most often and how often it is the expected one).
void WriteBenchmark(const std::vector<SceneBenchmark>& scenes, const BenchOptions& o,
                    const std::string& data, const std::filesystem::path& dir);

}  // namespace mocapnav::planbench
