// mocapnav batch [scenes/paper.yaml] -o renders: the scenarios in parallel, then the report.
// mocapnav report DIR...: the report rebuilt from scenario folders (merged shards).

#include <unistd.h>

#include <cstdio>

#include <fmt/format.h>

#include "app/commands.h"
#include "batch/batch_runner.h"
#include "core/error.h"
#include "render/embree_isa.h"
#include "report/reproduction_report.h"

namespace mocapnav::app {
namespace {

namespace fs = std::filesystem;

struct BatchCli {
    std::string file = "scenes/paper.yaml", output = "renders", shard = "1/1", config, embree_isa,
                skeleton;
    int jobs = 0;
    double timeout_s = 7200;
    std::vector<std::string> only;
    bool no_render = false, force = false, no_report = false;
    std::string baseline, tolerance;
    scenario::DataOptions data;
    batch::WorkerOptions worker;  // batch-worker only

    batch::BatchOptions Options() const;
};

batch::BatchOptions BatchCli::Options() const {
    batch::BatchOptions o;
    o.output = output;
    o.jobs = jobs;
    o.only = only;
    batch::ParseShard(shard, o.shard_index, o.shard_count);
    o.render = !no_render;
    o.force = force;
    o.data = data;
    o.config = config;
    o.skeleton = skeleton;
    if (!embree_isa.empty()) {
        render::ResolveIsa(embree_isa);  // an ISA the CPU lacks fails here, not in a worker
        o.embree_isa = embree_isa;
    }
    if (timeout_s < 0)
        throw core::InputError(fmt::format("--timeout {}: expected 0 (none) or more", timeout_s));
    o.timeout_s = timeout_s;
    o.interactive = isatty(fileno(stderr));
    return o;
}

// The options the batch and its workers share.
void AddSharedOptions(CLI::App& cmd, BatchCli& c) {
    cmd.add_option("file", c.file, "batch file (default scenes/paper.yaml)")
        ->check(CLI::ExistingFile);
    cmd.add_option("-o,--output", c.output, "output folder (one subfolder per scenario)");
    cmd.add_option("--config", c.config, "motion database config YAML");
    cmd.add_option("--embree-isa", c.embree_isa,
                   "Embree kernels for every scenario: sse4.2, avx, avx2, avx512 or auto "
                   "(default: MOCAPNAV_EMBREE_ISA, else auto)");
    cmd.add_flag("--no-render", c.no_render, "stop every scenario after synthesis");
    cmd.add_option("--skeleton", c.skeleton,
                   "write every scenario's motion.bvh on this BVH file's humanoid skeleton "
                   "(over the batch file's 'skeleton' keys)")
        ->check(CLI::ExistingFile);
    AddDataOptions(cmd, c.data);
}

void WriteReportOf(const std::vector<fs::path>& dirs, const fs::path& out) {
    const auto scenarios = report::FindScenarios(dirs);
    report::WriteReport(scenarios, out);
    std::printf("report: %s (%zu scenarios), report.md, metrics.csv\n",
                (out / "index.html").string().c_str(), scenarios.size());
}

void RunBatchCommand(const BatchCli& c) {
    const batch::BatchSpec spec = batch::LoadBatch(c.file);
    const batch::BatchOptions o = c.Options();
    const batch::BatchResult r = batch::RunBatch(spec, o);
    std::printf(
        "batch %s: %zu scenarios, %d workers x %d threads, %.1f s (database and character "
        "%.1f s)\n",
        spec.name.c_str(), r.outcomes.size(), r.jobs, r.threads_per_job, r.wall_s,
        r.shared_build_s);
    for (const auto& s : r.outcomes) {
        std::printf("  %-18s %-12s %s%s\n", s.name.c_str(),
                    s.skipped ? "up to date" : s.status.c_str(),
                    s.skipped ? "" : fmt::format("{:.1f} s", s.wall_s).c_str(),
                    s.expected_refusal ? " (refused as expected)" : "");
        if (s.status != "ok" && !s.expected_refusal) {
            std::printf("      %s\n      reproduce: %s\n", s.error.c_str(), s.repro.c_str());
        }
    }
    // Compared before the report is written, so the report carries the verdict.
    const std::string regression =
        c.baseline.empty() ? "" : CompareWithBaseline(c.baseline, o.output.string(), c.tolerance);
    if (!c.no_report) WriteReportOf({o.output}, o.output);
    if (regression == "fail") {
        std::fprintf(stderr, "error: the outputs regressed against the baseline %s\n",
                     c.baseline.c_str());
        ExitCode() = 1;
    }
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
    AddSharedOptions(*cmd, c);
    cmd->add_option("--jobs", c.jobs,
                    "scenarios at once, each in its own worker process (default: one per "
                    "hardware thread); the hardware threads are shared out among them");
    cmd->add_option("--only", c.only, "run only these scenarios (by name)");
    cmd->add_option("--shard", c.shard, "run the I-th of N disjoint parts (I/N, 1-based)");
    cmd->add_option("--timeout", c.timeout_s,
                    "seconds a scenario may run before its worker is killed (0: no limit)");
    cmd->add_flag("--force", c.force, "rerun scenarios even when they are up to date");
    cmd->add_flag("--no-report", c.no_report, "do not rebuild index.html, report.md, metrics.csv");
    cmd->add_option("--baseline", c.baseline,
                    "then compare the outputs with this baseline (OUTPUT/compare/, exit 1 on a "
                    "regression) and add the verdict to the report")
        ->check(CLI::ExistingDirectory);
    cmd->add_option("--tolerance", c.tolerance, "tolerance YAML for --baseline")
        ->check(CLI::ExistingFile);
    cmd->callback([] { RunBatchCommand(c); });

    // One scenario of a batch, in its own process: started by 'batch', not by hand.
    static BatchCli w;
    auto* worker = app.add_subcommand("batch-worker", "");
    worker->group("");  // hidden from --help
    AddSharedOptions(*worker, w);
    worker->add_option("--scenario", w.worker.scenario)->required();
    worker->add_option("--shared", w.worker.shared)->required();
    worker->add_option("--fingerprint", w.worker.fingerprint)->required();
    worker->add_option("--threads", w.worker.threads);
    worker->add_option("--jobs", w.worker.jobs);
    worker->callback([] {
        ExitCode() = batch::RunScenarioWorker(batch::LoadBatch(w.file), w.Options(), w.worker);
    });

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
