// The worker's side of a batch: scenario after scenario in one long-lived process, holding
// the database and the motion library between them.

#include <fcntl.h>
#include <malloc.h>
#include <unistd.h>

#include <cstdio>

#include <fmt/format.h>
#include <tbb/global_control.h>

#include "batch/batch_runner.h"
#include "batch/scenario_job.h"
#include "batch/worker_pool.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/failpoint.h"
#include "report/figure.h"
#include "scenario/ompl_log.h"
#include "scenario/pipeline.h"
#include "scenario/plan_step.h"
#include "scenario/scenario.h"

namespace mocapnav::batch {
namespace {

namespace fs = std::filesystem;

// One progress line to the batch (stdout is the batch's pipe, nothing else is written there).
void Tell(const std::string& line) {
    std::fputs((line + "\n").c_str(), stdout);
    std::fflush(stdout);
}

// This worker's share of the cores: `threads` at the start, raised when the batch writes a
// larger count into worker.threads (checked at every stage and frame, a stat call each).
class ThreadShare {
  public:
    ThreadShare(fs::path file, int threads) : file_(std::move(file)) { Set(threads); }
    void Poll() {
        std::error_code ec;
        const auto stamp = fs::last_write_time(file_, ec);
        if (ec || stamp == seen_) return;
        seen_ = stamp;
        try {
            const int n = std::stoi(core::ReadFile(file_));
            if (n > threads_) Set(n);
        } catch (const std::exception&) {
            // Half a file or none: the next poll reads it again.
        }
    }
    // Every thread count this worker ran with, in order.
    const std::vector<int>& history() const { return history_; }

  private:
    void Set(int threads) {
        threads_ = std::max(1, threads);
        history_.push_back(threads_);
        // The tightest control in force wins, so the old one goes before the new one comes.
        control_.reset();
        control_ = std::make_unique<tbb::global_control>(
            tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads_));
    }
    fs::path file_;
    fs::file_time_type seen_{};
    int threads_ = 1;
    std::vector<int> history_;
    std::unique_ptr<tbb::global_control> control_;
};

// The scenario's settings: the batch's options over the scene's own.
scenario::ScenarioSettings SettingsFor(const ScenarioSpec& spec, const scene::Scene& scene,
                                       const BatchOptions& o, ThreadShare& share) {
    scenario::ScenarioSettings settings = scenario::ScenarioSettingsFrom(scene);
    if (spec.seed) settings.seed = *spec.seed;
    settings.render = o.render;
    if (!report::ParseFigureMode(o.figures, settings.figures))
        throw core::InternalError("the batch hands its workers a resolved figure mode");
    settings.render_options = spec.render;
    if (!o.embree_isa.empty()) settings.render_options.embree_isa = o.embree_isa;
    if (!o.render_mode.empty()) settings.render_options.render_mode = o.render_mode;
    settings.skeleton = o.skeleton.empty() ? spec.skeleton : o.skeleton;
    settings.on_stage = [&share](core::Stage st) {
        share.Poll();
        Tell(fmt::format("stage {}", core::StageName(st)));
    };
    settings.render_progress = [&share](int done, int total) {
        share.Poll();
        Tell(fmt::format("frame {} {}", done, total));
    };
    return settings;
}

// The scenario's stderr goes to its own log (truncated), as a worker of its own would.
void MoveStderrTo(const fs::path& log) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) return;  // keep the old one: the scenario still runs
    dup2(fd, 2);
    close(fd);
}

// One scenario into output/<name>/; its metrics.json records whatever happened. 0 when it
// was written, 130 when interrupted.
int RunOne(const BatchSpec& batch, const BatchOptions& o, const WorkerOptions& w,
           const WorkerJobSpec& job, std::unique_ptr<scenario::SharedResources>& shared) {
    const core::Stopwatch watch;
    const ScenarioSpec& spec = job.spec;
    core::SetFailpointScenario(spec.name);
    scenario::ScenarioContext ctx = ContextFor(batch, spec, job.index, o, job.fingerprint, w.jobs);
    const fs::path dir = o.output / spec.name;
    fs::create_directories(dir);
    MoveStderrTo(dir / kWorkerLog);
    // The batch runs `jobs` workers of `threads` each, and may widen this one later.
    ThreadShare share(dir / kWorkerThreads, job.threads);
    nlohmann::json metrics;
    try {
        // Loaded by the first scenario and held for the next (a failed load is tried again).
        if (!shared) shared = scenario::LoadSharedResources(w.shared, o.data);
        ctx.data = shared->data_description;
        ctx.shared_build = &shared->build_times;
        const scene::Scene scene = scene::LoadScene(spec.scene_file);
        scenario::ScenarioSettings settings = SettingsFor(spec, scene, o, share);
        ctx.seed = spec.seed.value_or(static_cast<long>(scene.seed));
        const scenario::ScenarioResult r = scenario::RunScenario(*shared, scene, settings, dir);
        ctx.wall_s = watch.Elapsed();
        metrics = scenario::ScenarioMetrics(r, scene, ctx);
    } catch (const core::Interrupted&) {
        return 130;  // nothing recorded: the batch says "interrupted"
    } catch (const std::exception& e) {
        // InputError (bad scene), InternalError (a bug caught by a check), anything else:
        // this scenario's failure, recorded; the others go on.
        ctx.wall_s = watch.Elapsed();
        metrics = scenario::FailedScenarioMetrics(e.what(), ctx);
        metrics["failure"] = {{"kind", "error"}};
    }
    metrics["machine"]["threads"] = share.history();
    if (metrics.contains("planning"))
        core::WriteFileAtomic(dir / "ompl_benchmark.log", scenario::OmplBenchmarkLog(metrics));
    core::WriteFileAtomic(dir / "metrics.json", metrics.dump(2) + "\n");
    return 0;
}

}  // namespace

int RunScenarioWorker(const fs::path& batch_file, const BatchOptions& o, const WorkerOptions& w) {
    // The batch's name and file, for each record and repro command; the scenarios come one
    // at a time in the job lines.
    const BatchSpec batch{w.batch_name, "", batch_file, {}};
    std::unique_ptr<scenario::SharedResources> shared;
    return ServeJobs(
        [&](const std::string& line) {
            const int status = RunOne(batch, o, w, ParseWorkerJobLine(line), shared);
            // What the scenario freed goes back to the system, so a worker that has run a
            // large scenario does not carry its peak into every later one.
            malloc_trim(0);
            return status;
        },
        130);
}

}  // namespace mocapnav::batch
