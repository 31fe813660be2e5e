// mocapnav batch [scenes/paper.yaml] -o renders: the scenarios in parallel, then the report.
// mocapnav report DIR...: the report rebuilt from scenario folders (merged shards).

#include <unistd.h>

#include <cstdio>

#include <fmt/format.h>

#include "app/commands.h"
#include "batch/batch_runner.h"
#include "core/error.h"
#include "report/reproduction_report.h"

namespace mocapnav::app {
namespace {

namespace fs = std::filesystem;

struct BatchCli {
    std::string file = "scenes/paper.yaml", output = "renders", shard = "1/1", config;
    int jobs = 0;
    std::vector<std::string> only;
    bool no_render = false, force = false, no_report = false;
    DataOptions data;
};

void WriteReportOf(const std::vector<fs::path>& dirs, const fs::path& out) {
    const auto scenarios = report::FindScenarios(dirs);
    report::WriteReport(scenarios, out);
    std::printf("report: %s (%zu scenarios), report.md, metrics.csv\n",
                (out / "index.html").string().c_str(), scenarios.size());
}

void RunBatchCommand(const BatchCli& c) {
    const batch::BatchSpec spec = batch::LoadBatch(c.file);
    batch::BatchOptions o;
    o.output = c.output;
    o.jobs = c.jobs;
    o.only = c.only;
    batch::ParseShard(c.shard, o.shard_index, o.shard_count);
    o.render = !c.no_render;
    o.force = c.force;
    o.data = c.data;
    o.config = c.config;
    o.interactive = isatty(fileno(stderr));
    const batch::BatchResult r = batch::RunBatch(spec, o);
    std::printf("batch %s: %zu scenarios, %d jobs, %.1f s (database and character %.1f s)\n",
                spec.name.c_str(), r.outcomes.size(), r.jobs, r.wall_s, r.shared_build_s);
    for (const auto& s : r.outcomes) {
        std::printf("  %-18s %-12s %s\n", s.name.c_str(),
                    s.skipped ? "up to date" : s.status.c_str(),
                    s.skipped ? "" : fmt::format("{:.1f} s", s.wall_s).c_str());
        if (s.status != "ok") {
            std::printf("      %s\n      reproduce: %s\n", s.error.c_str(), s.repro.c_str());
        }
    }
    if (!c.no_report) WriteReportOf({o.output}, o.output);
    if (r.Failed() > 0) {
        std::fprintf(stderr, "error: %d of %zu scenarios did not finish (see above)\n", r.Failed(),
                     r.outcomes.size());
        ExitCode() = 1;
    }
}

}  // namespace

int& ExitCode() {
    static int code = 0;
    return code;
}

void AddBatchCommands(CLI::App& app) {
    static BatchCli c;
    auto* cmd = app.add_subcommand("batch", "run a batch of scenarios in parallel and report them");
    cmd->add_option("file", c.file, "batch file (default scenes/paper.yaml)")
        ->check(CLI::ExistingFile);
    cmd->add_option("-o,--output", c.output, "output folder (one subfolder per scenario)");
    cmd->add_option("--jobs", c.jobs, "scenarios at once (default: one per hardware thread)");
    cmd->add_option("--only", c.only, "run only these scenarios (by name)");
    cmd->add_option("--shard", c.shard, "run the I-th of N disjoint parts (I/N, 1-based)");
    cmd->add_option("--config", c.config, "motion database config YAML");
    cmd->add_flag("--no-render", c.no_render, "stop every scenario after synthesis");
    cmd->add_flag("--force", c.force, "rerun scenarios even when they are up to date");
    cmd->add_flag("--no-report", c.no_report, "do not rebuild index.html, report.md, metrics.csv");
    AddDataOptions(*cmd, c.data);
    cmd->callback([] { RunBatchCommand(c); });

    static std::vector<std::string> dirs;
    static std::string out;
    auto* rep = app.add_subcommand("report",
                                   "rebuild the report from scenario folders (e.g. merged shards)");
    rep->add_option("dirs", dirs, "batch output folders or scenario folders")
        ->required()
        ->check(CLI::ExistingDirectory);
    rep->add_option("-o,--output", out, "where to write index.html (default: the first folder)");
    rep->callback([] {
        std::vector<fs::path> paths(dirs.begin(), dirs.end());
        WriteReportOf(paths, out.empty() ? paths.front() : fs::path(out));
    });
}

}  // namespace mocapnav::app
