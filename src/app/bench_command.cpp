// mocapnav bench planners BATCH_OR_SCENES... --runs K -o DIR: every planner K times on every
// scene, as OMPL benchmark logs with box plots and a report.

#include <cstdio>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "app/commands.h"
#include "batch/batch_file.h"
#include "core/error.h"
#include "core/stage.h"
#include "planbench/planner_benchmark.h"
#include "scenario/pipeline.h"

namespace mocapnav::app {
namespace {

namespace fs = std::filesystem;

struct BenchCli {
    std::vector<std::string> files;
    std::string output = "bench_planners", config;
    std::vector<std::string> planners;
    int runs = 10;
    long seed = 1;
    double max_time_s = 10;
    DataOptions data;
};

// The scene files named: a batch file stands for its scenes.
std::vector<fs::path> SceneFiles(const std::vector<std::string>& files) {
    std::vector<fs::path> out;
    for (const std::string& f : files) {
        YAML::Node root;
        try {
            root = YAML::LoadFile(f);
        } catch (const YAML::Exception& e) {
            throw core::InputError({f}, fmt::format("not YAML: {}", e.what()));
        }
        if (root.IsMap() && root["scenarios"]) {
            for (const auto& s : batch::LoadBatch(f).scenarios) out.push_back(s.scene_file);
        } else {
            out.emplace_back(f);
        }
    }
    return out;
}

void RunBenchPlanners(const BenchCli& c) {
    if (c.runs < 1) throw core::InputError(fmt::format("--runs {}: expected 1 or more", c.runs));
    if (c.seed < 0) throw core::InputError(fmt::format("--seed {}: expected 0 or more", c.seed));
    planbench::BenchOptions o;
    o.runs = c.runs;
    o.first_seed = static_cast<std::uint64_t>(c.seed);
    o.max_time_s = c.max_time_s;
    if (!c.planners.empty()) {
        o.planners.clear();
        for (const std::string& name : c.planners) {
            o.planners.push_back(planner::PlannerKindOption("--planners", name));
        }
    }
    std::vector<std::pair<fs::path, scene::Scene>> scenes;
    for (const fs::path& f : SceneFiles(c.files)) scenes.emplace_back(f, scene::LoadScene(f));
    const auto shared = BuildSharedResources(c.data, LoadDatabaseConfig(c.config));
    const core::Stopwatch watch;
    std::vector<planbench::SceneBenchmark> results;
    for (const auto& [file, scene] : scenes) {
        results.push_back(planbench::BenchmarkScene(*shared, scene, file, o));
        const auto& b = results.back();
        std::printf("%-18s %zu runs in %.1f s\n", b.scene.c_str(), b.runs.size(), b.total_s);
    }
    planbench::WriteBenchmark(results, o, shared->data_description, c.output);
    std::printf("bench planners: %zu scenes x %zu planners x %d runs in %.1f s: %s/index.html\n",
                scenes.size(), o.planners.size(), o.runs, watch.Elapsed(), c.output.c_str());
}

}  // namespace

void AddBenchCommands(CLI::App& app) {
    auto* bench = app.add_subcommand("bench", "benchmarks");
    bench->require_subcommand(1);
    static BenchCli c;
    auto* cmd = bench->add_subcommand(
        "planners",
        "every planner K seeded times on every scene: OMPL benchmark logs, box plots, a report");
    cmd->add_option("files", c.files, "scene files or batch files")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--runs", c.runs, "seeded runs per planner and scene (default 10)");
    cmd->add_option("--seed", c.seed, "seed of the first run; run r uses seed + r (default 1)");
    cmd->add_option("--planners", c.planners,
                    fmt::format("planners to compare, comma-separated, of {} (default: the first "
                                "five; bitstar is not reproducible run to run)",
                                planner::PlannerKindNames()))
        ->delimiter(',');
    cmd->add_option("--max-time", c.max_time_s,
                    "seconds an OMPL planner may search before a run counts as failed (default "
                    "10)");
    cmd->add_option("-o,--output", c.output, "output folder (default bench_planners)");
    cmd->add_option("--config", c.config, "motion database config YAML");
    AddDataOptions(*cmd, c.data);
    cmd->callback([] { RunBenchPlanners(c); });
}

}  // namespace mocapnav::app
