#pragma once
// The batch runner: the database and character built once and handed to the workers by
// file, then `jobs` long-lived worker processes (`mocapnav batch-worker`), each taking
// scenario after scenario with threads x jobs no more than the machine's hardware threads,
// and each holding the database and motion library between them. A scenario that fails,
// however it fails (an error, a crash, a signal from outside, a timeout), is recorded with
// what happened, the last stage it reached, the tail of its stderr and the one command that
// reproduces it, and spoils no other: a worker that dies costs only the scenario it was
// running, and a fresh one takes the next. One whose inputs, settings and binary are
// unchanged since its last good run is skipped.

#include <filesystem>
#include <string>
#include <vector>

#include "batch/batch_file.h"
#include "core/scenario_status.h"
#include "scenario/data_source.h"

namespace mocapnav::batch {

struct BatchOptions {
    std::filesystem::path output = "renders";
    int jobs = 0;  // scenarios at once; 0: one per hardware thread, at most the count
    std::vector<std::string> only;  // run only these scenario names
    int shard_index = 1, shard_count = 1;
    bool render = true;
    bool force = false;  // rerun even what is up to date
    scenario::DataOptions data;
    std::string config;              // database config YAML ("" for the paper's)
    std::string render_mode;         // over the batch file's: cached or full ("" : the file's)
    std::string embree_isa;          // passed to every worker ("" : MOCAPNAV_EMBREE_ISA or auto)
    std::filesystem::path skeleton;  // retarget every scenario onto it ("": each its own, or none)
    double timeout_s = 7200;         // per scenario; 0: none
    // Scenarios a worker runs before a fresh one replaces it (PoolOptions::jobs_per_worker).
    int scenarios_per_worker = 0;
    bool interactive = false;          // draw progress on the terminal
    std::filesystem::path executable;  // the mocapnav binary the workers run ("": this one)
    // draw, script or none (report::FigureMode), or auto: draw when the report shows every
    // scenario inline (report::kInlineSections or fewer), else script, so that a batch of
    // many scenarios is not held up drawing figures nobody opens (`mocapnav report
    // --figures` draws them).
    std::string figures = "auto";
};

struct ScenarioOutcome {
    std::string name, error;
    core::ScenarioStatus status = core::ScenarioStatus::kOk;
    std::string repro;  // the command that reruns it, for a failed one
    bool Failed() const { return status != core::ScenarioStatus::kOk && !expected_refusal; }
    bool skipped = false;           // up to date: not rerun
    bool expected_refusal = false;  // refused as its scene expects (a generated refusal)
    double wall_s = 0;
    std::filesystem::path dir;
};

struct BatchResult {
    std::vector<ScenarioOutcome> outcomes;
    double wall_s = 0, shared_build_s = 0;
    int jobs = 1, threads_per_job = 1;
    int workers_started = 0;      // `jobs`, and one more for each worker that died or was retired
    int workers_retired = 0;      // after BatchOptions::scenarios_per_worker scenarios
    long worker_peak_rss_kb = 0;  // the largest peak resident set of a worker
    std::string figures;          // the figure mode the scenarios ran with (auto resolved)
    int Failed() const;
};

BatchResult RunBatch(const BatchSpec& batch, const BatchOptions& options);
// The figure mode of a batch of `scenarios` (auto resolved); InputError for an unknown one.
std::string ResolveFigures(const std::string& figures, size_t scenarios);

// The fingerprint that decides whether a scenario is up to date: its scene file and the
// mesh files it names, its settings, and what every scenario of the batch shares
// (BatchInputsFingerprint: the database config, the data's manifests and the mocapnav binary
// itself, read once a batch).
std::string BatchInputsFingerprint(const BatchOptions& options);
std::string ScenarioFingerprint(const ScenarioSpec& spec, const BatchOptions& options,
                                const std::string& batch_inputs);
// True when a previous run left a good metrics.json with this fingerprint and its outputs.
bool UpToDate(const std::filesystem::path& dir, const std::string& fingerprint);

// What the batch tells its workers beyond the batch's own options.
struct WorkerOptions {
    std::filesystem::path shared;  // where the database and character were saved
    int jobs = 1;                  // workers at once
    std::string batch_name;        // the batch's name (BatchSpec::name), for each record
};

// The worker's side: reads job lines (WorkerJobLine: the scenario's spec and fingerprint) from
// stdin and runs each scenario into output/<name>/, writing its metrics.json (and
// OMPL log) and telling the batch its progress on stdout as lines "stage <name>" and
// "frame <done> <total>", then "done 0" (metrics.json written, whatever the scenario's
// status) or "done 130" (interrupted: the worker then exits). The database and the motion
// library are loaded for the first scenario and held for the rest. Returns the process exit
// status: 0 at the end of its input, 130 when interrupted.
// `batch_file` is named in each scenario's repro command; the worker does not read it.
int RunScenarioWorker(const std::filesystem::path& batch_file, const BatchOptions& options,
                      const WorkerOptions& worker);

}  // namespace mocapnav::batch
