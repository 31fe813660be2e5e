// mocapnav batch [scenes/paper.yaml] -o renders: the scenarios in parallel, then the report.
// mocapnav report DIR...: the report rebuilt from scenario folders (merged shards).

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <map>

#include <fmt/format.h>

#include "app/commands.h"
#include "batch/batch_runner.h"
#include "batch/worker_pool.h"
#include "core/build_info.h"
#include "core/error.h"
#include "core/stage.h"
#include "render/embree_isa.h"
#include "render/renderer.h"
#include "report/figure.h"
#include "report/reproduction_report.h"

namespace mocapnav::app {
namespace {

namespace fs = std::filesystem;

struct BatchCli {
    std::string file = "scenes/paper.yaml", output = "renders", shard = "1/1", config, embree_isa,
                skeleton, render_mode, figures = "auto";
    int jobs = 0;
    double timeout_s = 7200;
    int scenarios_per_worker = batch::BatchOptions{}.scenarios_per_worker;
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
    if (render::RenderMode mode;
        !render_mode.empty() && !render::ParseRenderMode(render_mode, mode))
        throw core::InputError(
            fmt::format("--render-mode {}: expected cached or full", render_mode));
    o.render_mode = render_mode;
    o.figures = figures;
    if (timeout_s < 0)
        throw core::InputError(fmt::format("--timeout {}: expected 0 (none) or more", timeout_s));
    o.timeout_s = timeout_s;
    if (scenarios_per_worker < 0)
        throw core::InputError(fmt::format(
            "--scenarios-per-worker {}: expected 0 (no limit) or more", scenarios_per_worker));
    o.scenarios_per_worker = scenarios_per_worker;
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
    cmd.add_option("--render-mode", c.render_mode,
                   "cached or full, for every scenario (default: the batch file's, else cached)");
    cmd.add_option("--skeleton", c.skeleton,
                   "write every scenario's motion.bvh on this BVH file's humanoid skeleton "
                   "(over the batch file's 'skeleton' keys)")
        ->check(CLI::ExistingFile);
    cmd.add_option("--figures", c.figures,
                   "draw, script (data and gnuplot scripts only: 'mocapnav report --figures' "
                   "draws them) or none; auto (default): draw for a batch of up to 24 "
                   "scenarios, script for more");
    AddDataOptions(cmd, c.data);
}

void WriteReportOf(const std::vector<fs::path>& dirs, const fs::path& out) {
    const auto scenarios = report::FindScenarios(dirs);
    report::WriteReport(scenarios, out);
    std::printf("report: %s (%zu scenarios), report.md, metrics.csv\n",
                (out / "index.html").string().c_str(), scenarios.size());
}

// The batch's outcome: a line per scenario up to kListed of them; beyond, a tally by status
// and a line for each failure only, so a large batch ends with what needs reading.
void PrintOutcomes(const batch::BatchResult& r) {
    constexpr size_t kListed = 20;
    std::map<std::string, int> tally;
    for (const auto& s : r.outcomes) {
        const bool failed = s.Failed();
        const std::string state =
            s.skipped ? "up to date" : std::string(core::ScenarioStatusName(s.status));
        ++tally[s.expected_refusal ? state + " (as expected)" : state];
        if (r.outcomes.size() > kListed && !failed) continue;
        std::printf("  %-18s %-12s %s%s\n", s.name.c_str(), state.c_str(),
                    s.skipped ? "" : fmt::format("{:.1f} s", s.wall_s).c_str(),
                    s.expected_refusal ? " (refused as expected)" : "");
        if (failed)
            std::printf("      %s\n      reproduce: %s\n", s.error.c_str(), s.repro.c_str());
    }
    if (r.outcomes.size() <= kListed) return;
    std::string line;
    for (const auto& [status, n] : tally)
        line += fmt::format("{}{} {}", line.empty() ? "" : ", ", n, status);
    std::printf("  %zu scenarios: %s\n", r.outcomes.size(), line.c_str());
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
    if (r.workers_started > 0) {
        const size_t ran = static_cast<size_t>(std::count_if(
            r.outcomes.begin(), r.outcomes.end(), [](const auto& s) { return !s.skipped; }));
        std::printf(
            "  %zu run at %.1f scenarios/s; %d workers started (%d replacing one that died, %d "
            "one retired); peak resident set %.0f MB the largest worker, %.0f MB the batch\n",
            ran, static_cast<double>(ran) / std::max(1e-9, r.wall_s), r.workers_started,
            r.workers_started - r.jobs - r.workers_retired, r.workers_retired,
            static_cast<double>(r.worker_peak_rss_kb) / 1024,
            static_cast<double>(batch::OwnPeakRssKb()) / 1024);
    }
    PrintOutcomes(r);
    // Figures of scenarios that were up to date but lost (or never had) their PNGs.
    if (r.figures == "draw" && !c.no_report)
        report::DrawMissingFigures(report::FindScenarios({o.output}), core::HardwareThreads());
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
        std::fprintf(stderr, "error: %d of %zu scenarios failed (see above)\n", r.Failed(),
                     r.outcomes.size());
        ExitCode() = 1;
    }
}

// mocapnav report DIR... [--batch FILE]: the merge step of a sharded run.
void RunReportCommand(const std::vector<std::string>& dirs, const std::string& out,
                      const std::string& batch_file, bool figures) {
    std::vector<fs::path> paths;
    for (const std::string& d : dirs) {
        if (fs::is_directory(d)) {
            paths.emplace_back(d);
        } else if (batch_file.empty()) {
            throw core::InputError({d}, "no such folder");
        } else {
            std::fprintf(stderr, "warning: %s does not exist (a shard that never started?)\n",
                         d.c_str());
        }
    }
    const fs::path out_dir = out.empty() ? fs::path(dirs.front()) : fs::path(out);
    auto scenarios = report::FindScenarios(paths);
    if (figures) {
        const core::Stopwatch watch;
        const size_t drawn = report::DrawMissingFigures(scenarios, core::HardwareThreads());
        std::printf("figures: %zu drawn in %.1f s\n", drawn, watch.Elapsed());
    }
    if (!batch_file.empty()) {
        std::vector<std::string> names;
        for (const auto& spec : batch::LoadBatch(batch_file).scenarios) names.push_back(spec.name);
        report::AddMissingScenarios(scenarios, names, out_dir);
    }
    report::WriteReport(scenarios, out_dir);
    std::printf("report: %s (%zu scenarios), report.md, metrics.csv\n",
                (out_dir / "index.html").string().c_str(), scenarios.size());
    if (batch_file.empty()) return;
    int unfinished = 0;
    for (const auto& s : scenarios) {
        const std::string status = s.metrics.value("status", "");
        const auto parsed = core::ParseScenarioStatus(status);
        if (parsed == core::ScenarioStatus::kOk ||
            (parsed && parsed == core::ParseScenarioStatus(s.metrics.value("expected_status", ""))))
            continue;
        ++unfinished;
        std::fprintf(stderr, "  %s: %s\n", s.metrics.value("name", "").c_str(), status.c_str());
    }
    if (unfinished > 0) {
        std::fprintf(stderr, "error: %d of %zu scenarios of %s failed or did not finish\n",
                     unfinished, scenarios.size(), batch_file.c_str());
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
    cmd->add_option("--scenarios-per-worker", c.scenarios_per_worker,
                    fmt::format("scenarios a worker runs before a fresh one replaces it (0: no "
                                "limit; default {})",
                                c.scenarios_per_worker));
    cmd->add_flag("--force", c.force, "rerun scenarios even when they are up to date");
    cmd->add_flag("--no-report", c.no_report, "do not rebuild index.html, report.md, metrics.csv");
    cmd->add_option("--baseline", c.baseline,
                    "then compare the outputs with this baseline (OUTPUT/compare/, exit 1 on a "
                    "regression) and add the verdict to the report")
        ->check(CLI::ExistingDirectory);
    cmd->add_option("--tolerance", c.tolerance, "tolerance YAML for --baseline")
        ->check(CLI::ExistingFile);
    cmd->callback([] { RunBatchCommand(c); });

    // A batch's worker: takes scenario after scenario on its stdin. Started by 'batch', not by
    // hand.
    static BatchCli w;
    auto* worker = app.add_subcommand("batch-worker", "");
    worker->group("");  // hidden from --help
    AddSharedOptions(*worker, w);
    worker->add_option("--shared", w.worker.shared)->required();
    worker->add_option("--jobs", w.worker.jobs);
    worker->add_option("--batch-name", w.worker.batch_name)->required();
    worker->callback([] { ExitCode() = batch::RunScenarioWorker(w.file, w.Options(), w.worker); });

    static std::vector<std::string> dirs;
    static std::string out, batch_file;
    static bool figures = false;
    auto* rep = app.add_subcommand("report",
                                   "rebuild the report from scenario folders (e.g. merged shards)");
    rep->add_option("dirs", dirs, "batch output folders or scenario folders")->required();
    rep->add_option("-o,--output", out, "where to write index.html (default: the first folder)");
    rep->add_option("--batch", batch_file,
                    "the batch the folders ran: its scenarios that no folder holds are reported "
                    "as missing, folders that do not exist are skipped, and the exit status is 1 "
                    "unless every scenario finished")
        ->check(CLI::ExistingFile);
    rep->add_flag("--figures", figures,
                  "first draw every figure that was written as a script and not yet drawn "
                  "(a batch's --figures script), one gnuplot process per hardware thread");
    rep->callback([] { RunReportCommand(dirs, out, batch_file, figures); });
}

}  // namespace mocapnav::app
