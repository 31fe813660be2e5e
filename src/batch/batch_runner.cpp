#include "batch/batch_runner.h"

#include <malloc.h>
#include <stdlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "batch/output_lock.h"
#include "batch/progress.h"
#include "batch/scenario_job.h"
#include "batch/worker_pool.h"
#include "core/atomic_file.h"
#include "core/build_info.h"
#include "core/error.h"
#include "report/figure.h"
#include "report/reproduction_report.h"
#include "scenario/pipeline.h"
#include "scenario/scenario.h"

namespace mocapnav::batch {
namespace {

namespace fs = std::filesystem;

// The shard's scenarios, narrowed to --only; an unknown --only name is an InputError.
std::vector<const ScenarioSpec*> ChooseScenarios(const BatchSpec& batch, const BatchOptions& o) {
    std::vector<const ScenarioSpec*> chosen = Shard(batch.scenarios, o.shard_index, o.shard_count);
    if (o.only.empty()) return chosen;
    for (const std::string& name : o.only) {
        const bool known = std::any_of(batch.scenarios.begin(), batch.scenarios.end(),
                                       [&](const auto& s) { return s.name == name; });
        if (known) continue;
        std::string names;
        for (const auto& s : batch.scenarios) names += (names.empty() ? "" : ", ") + s.name;
        throw core::InputError({batch.file.string()},
                               fmt::format("--only {}: no such scenario (it has {})", name, names));
    }
    std::erase_if(chosen, [&](const ScenarioSpec* s) {
        return std::find(o.only.begin(), o.only.end(), s->name) == o.only.end();
    });
    return chosen;
}

// A private folder for the files handed to the workers, removed with the batch.
class HandoverDir {
  public:
    HandoverDir() {
        std::string pattern = (fs::temp_directory_path() / "mocapnav-batch-XXXXXX").string();
        if (!mkdtemp(pattern.data()))
            throw core::InternalError(fmt::format("mkdtemp {}: {}", pattern, std::strerror(errno)));
        path_ = pattern;
    }
    ~HandoverDir() {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }
    HandoverDir(const HandoverDir&) = delete;
    HandoverDir& operator=(const HandoverDir&) = delete;
    const fs::path& path() const { return path_; }

  private:
    fs::path path_;
};

core::Stage StageNamed(const std::string& name) {
    for (int s = 0; s < core::kStageCount; ++s)
        if (core::StageName(static_cast<core::Stage>(s)) == name)
            return static_cast<core::Stage>(s);
    return core::Stage::kCount;
}

// One scenario's job as the batch sees it while it runs.
struct Job {
    const ScenarioSpec* spec;  // in the batch
    std::string fingerprint, last_stage = "start";
    // Its place in the batch file.
    int Index(const BatchSpec& batch) const {
        return static_cast<int>(spec - batch.scenarios.data());
    }
};

// The outcome of a finished worker. When it wrote no metrics (a crash, a signal, a timeout),
// the batch writes them: what ended it, the last stage it reached and the tail of its stderr.
void RecordExit(const BatchSpec& batch, const BatchOptions& o, const Job& job, int jobs,
                const WorkerExit& exit, ScenarioOutcome& out) {
    out.wall_s = exit.wall_s;
    if (exit.interrupted) {
        out.status = core::ScenarioStatus::kInterrupted;
        return;
    }
    const fs::path metrics_file = out.dir / "metrics.json";
    if (exit.exit_code == 0 && !exit.timed_out && fs::exists(metrics_file)) {
        const auto m = nlohmann::json::parse(core::ReadFile(metrics_file));
        out.status = core::ParseScenarioStatus(m.value("status", ""))
                         .value_or(core::ScenarioStatus::kFailed);
        out.error = m.value("error", "");
        out.expected_refusal =
            out.status != core::ScenarioStatus::kOk &&
            core::ParseScenarioStatus(m.value("expected_status", "")) == out.status;
        return;
    }
    const std::string tail = FileTail(out.dir / kWorkerLog);
    out.status = core::ScenarioStatus::kFailed;
    out.error = fmt::format("worker {} in stage {}", exit.Describe(o.timeout_s), job.last_stage);
    scenario::ScenarioContext ctx =
        ContextFor(batch, *job.spec, job.Index(batch), o, job.fingerprint, jobs);
    ctx.wall_s = exit.wall_s;
    nlohmann::json m = scenario::FailedScenarioMetrics(out.error, ctx);
    m["failure"] = {{"kind", exit.timed_out ? "timeout"
                             : exit.signal  ? "signal"
                                            : "exit"},
                    {"signal", exit.signal},
                    {"exit_code", exit.exit_code},
                    {"stage", job.last_stage},
                    {"stderr_tail", tail}};
    core::WriteFileAtomic(metrics_file, m.dump(2) + "\n");
    if (!tail.empty()) out.error += "; its stderr ends:\n" + tail;
}

// With nothing left to start, the running workers share the cores a finished one freed.
void WidenRunning(const fs::path& output, const std::vector<Job>& jobs,
                  const std::vector<int>& running, int hardware_threads) {
    if (running.empty()) return;
    const int share = std::max(1, hardware_threads / static_cast<int>(running.size()));
    for (int j : running) {
        core::WriteFileAtomic(output / jobs[static_cast<size_t>(j)].spec->name / kWorkerThreads,
                              fmt::format("{}\n", share));
    }
}

}  // namespace

std::string ResolveFigures(const std::string& figures, size_t scenarios) {
    if (figures == "auto") return scenarios <= report::kInlineSections ? "draw" : "script";
    if (report::FigureMode mode; !report::ParseFigureMode(figures, mode))
        throw core::InputError(
            fmt::format("--figures {}: expected auto, draw, script or none", figures));
    return figures;
}

int BatchResult::Failed() const {
    return static_cast<int>(
        std::count_if(outcomes.begin(), outcomes.end(), [](const auto& o) { return o.Failed(); }));
}

namespace {

// The scenarios to run: each one's outcome row, and the jobs for those not up to date (the
// index of each job's row in `job_outcome`).
struct PendingJobs {
    std::vector<Job> jobs;
    std::vector<int> job_outcome;
};

// 1. What is up to date stays; the rest becomes jobs. Reserved: these live as long as the
// batch, and a vector grown by doubling leaves its outgrown blocks as holes in the heap.
PendingJobs FindPendingJobs(const std::vector<const ScenarioSpec*>& chosen, const BatchOptions& o,
                            BatchResult& result) {
    PendingJobs p;
    p.jobs.reserve(chosen.size());
    p.job_outcome.reserve(chosen.size());
    result.outcomes.reserve(chosen.size());
    const std::string batch_inputs = BatchInputsFingerprint(o);
    for (const ScenarioSpec* spec : chosen) {
        ScenarioOutcome& out = result.outcomes.emplace_back();
        out.name = spec->name;
        out.dir = o.output / spec->name;
        const std::string fingerprint = ScenarioFingerprint(*spec, o, batch_inputs);
        if (!o.force && UpToDate(out.dir, fingerprint)) {
            out.status = core::ScenarioStatus::kOk;
            out.skipped = true;
            continue;
        }
        p.jobs.push_back({spec, fingerprint});
        p.job_outcome.push_back(static_cast<int>(result.outcomes.size()) - 1);
    }
    return p;
}

// 3. The work of each job. The stamp goes first and comes back last: an interrupted scenario
// is never taken for done. Old frames go too, so a shorter motion leaves no stale ones.
std::vector<WorkerJob> PrepareWork(const BatchSpec& batch, const BatchOptions& o,
                                   const std::vector<Job>& jobs, int threads_per_job) {
    std::vector<WorkerJob> work;
    work.reserve(jobs.size());
    for (const Job& job : jobs) {
        const fs::path dir = o.output / job.spec->name;
        fs::create_directories(dir);
        fs::remove(dir / "metrics.json");
        fs::remove(dir / kWorkerThreads);
        fs::remove_all(dir / "frames");
        work.push_back(
            {WorkerJobLine({*job.spec, job.Index(batch), job.fingerprint, threads_per_job}),
             dir / kWorkerLog, dir / kWorkerPid, o.timeout_s});
    }
    return work;
}

// What the workers tell the batch: each job's start, its progress lines and its end.
WorkerCallbacks ProgressCallbacks(const BatchSpec& batch, const BatchOptions& o, PendingJobs& p,
                                  BatchResult& result, BatchProgress& progress,
                                  std::vector<int>& running, size_t& started, int hw) {
    WorkerCallbacks cb;
    cb.started = [&](int j) {
        ++started;
        running.push_back(j);
        progress.Started(p.job_outcome[static_cast<size_t>(j)]);
    };
    cb.line = [&](int j, const std::string& line) {
        const int row = p.job_outcome[static_cast<size_t>(j)];
        int done = 0, total = 0;
        if (line.rfind("stage ", 0) == 0) {
            p.jobs[static_cast<size_t>(j)].last_stage = line.substr(6);
            if (const core::Stage st = StageNamed(line.substr(6)); st != core::Stage::kCount)
                progress.Stage(row, st);
        } else if (std::sscanf(line.c_str(), "frame %d %d", &done, &total) == 2) {
            progress.Frame(row, done, total);
        }
    };
    cb.finished = [&, hw](int j, const WorkerExit& exit) {
        const int row = p.job_outcome[static_cast<size_t>(j)];
        ScenarioOutcome& out = result.outcomes[static_cast<size_t>(row)];
        RecordExit(batch, o, p.jobs[static_cast<size_t>(j)], result.jobs, exit, out);
        if (out.Failed()) out.repro = ReproCommand(batch, *p.jobs[static_cast<size_t>(j)].spec, o);
        const std::string status(core::ScenarioStatusName(out.status));
        progress.Finished(
            row, out.status == core::ScenarioStatus::kOk ? status : status + ": " + out.error,
            out.wall_s);
        fs::remove(out.dir / kWorkerThreads);
        std::erase(running, j);
        if (started == p.jobs.size()) WidenRunning(o.output, p.jobs, running, hw);
    };
    return cb;
}

}  // namespace

BatchResult RunBatch(const BatchSpec& batch, const BatchOptions& options) {
    const core::Stopwatch wall;
    BatchOptions o = options;
    if (o.executable.empty()) o.executable = fs::read_symlink("/proc/self/exe");
    const std::vector<const ScenarioSpec*> chosen = ChooseScenarios(batch, o);
    BatchResult result;
    o.figures = result.figures = ResolveFigures(o.figures, chosen.size());
    fs::create_directories(o.output);  // even for an empty shard, so a merge finds it
    const OutputLock lock(o.output);
    const int n = static_cast<int>(chosen.size()), hw = core::HardwareThreads();
    PendingJobs pending = FindPendingJobs(chosen, o, result);
    if (pending.jobs.empty()) {
        result.wall_s = wall.Elapsed();
        return result;  // nothing changed: not even the database is built
    }
    // As many workers as there is work for, sharing the hardware threads.
    result.jobs = std::clamp(o.jobs > 0 ? o.jobs : hw, 1, static_cast<int>(pending.jobs.size()));
    result.threads_per_job = std::max(1, hw / result.jobs);
    std::vector<std::string> names;
    names.reserve(chosen.size());
    for (const ScenarioSpec* s : chosen) names.push_back(s->name);
    BatchProgress progress(names, o.interactive);
    for (int i = 0; i < n; ++i)
        if (result.outcomes[static_cast<size_t>(i)].skipped) progress.Finished(i, "up to date", 0);
    // 2. The database and character, once, handed to the workers by file.
    const core::Stopwatch shared_watch;
    const HandoverDir handover;
    const fs::path& shared_dir = handover.path();
    scenario::SaveSharedResources(
        *scenario::BuildSharedResources(o.data, scenario::LoadDatabaseConfig(o.config)),
        shared_dir);
    malloc_trim(0);  // the batch holds none of it while its workers do
    result.shared_build_s = shared_watch.Elapsed();
    // 3. `jobs` long-lived workers take the scenarios one after another.
    const std::vector<WorkerJob> work = PrepareWork(batch, o, pending.jobs, result.threads_per_job);
    std::vector<int> running;  // jobs started and not finished
    size_t started = 0;
    const WorkerCallbacks cb =
        ProgressCallbacks(batch, o, pending, result, progress, running, started, hw);
    const PoolStats pool = RunWorkers(WorkerArgv(batch, o, {shared_dir, result.jobs, batch.name}),
                                      work, {result.jobs, o.scenarios_per_worker}, cb);
    result.workers_started = pool.workers_started;
    result.workers_retired = pool.workers_retired;
    result.worker_peak_rss_kb = pool.worker_peak_rss_kb;
    if (core::InterruptRequested()) throw core::Interrupted();
    result.wall_s = wall.Elapsed();
    return result;
}

}  // namespace mocapnav::batch
