#pragma once
// The batch runner: the database and character built once and handed to the scenarios by
// file, then each scenario in its own worker process (`mocapnav batch-worker`), at most
// `jobs` at once with threads x jobs no more than the machine's hardware threads. A scenario
// that fails, however it fails (an error, a crash, a signal from outside, a timeout), is
// recorded with what happened, the last stage it reached, the tail of its stderr and the one
// command that reproduces it, and spoils no other. One whose inputs, settings and binary are
// unchanged since its last good run is skipped.

#include <filesystem>
#include <string>
#include <vector>

#include "batch/batch_file.h"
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
    bool interactive = false;        // draw progress on the terminal
    std::filesystem::path executable;  // the mocapnav binary the workers run ("": this one)
};

struct ScenarioOutcome {
    std::string name, status, error, repro;
    bool skipped = false;           // up to date: not rerun
    bool expected_refusal = false;  // refused as its scene expects (a generated refusal)
    double wall_s = 0;
    std::filesystem::path dir;
};

struct BatchResult {
    std::vector<ScenarioOutcome> outcomes;
    double wall_s = 0, shared_build_s = 0;
    int jobs = 1, threads_per_job = 1;
    int Failed() const;
};

BatchResult RunBatch(const BatchSpec& batch, const BatchOptions& options);

// The fingerprint that decides whether a scenario is up to date: its scene file and the
// mesh files it names, its settings, the database config, the data's manifests and the
// mocapnav binary itself.
std::string ScenarioFingerprint(const ScenarioSpec& spec, const BatchOptions& options);
// True when a previous run left a good metrics.json with this fingerprint and its outputs.
bool UpToDate(const std::filesystem::path& dir, const std::string& fingerprint);

// What the batch tells one worker beyond the batch's own options.
struct WorkerOptions {
    std::string scenario;          // its name in the batch
    std::filesystem::path shared;  // where the database and character were saved
    std::string fingerprint;
    int threads = 1, jobs = 1;
};

// The worker's side: runs one scenario of the batch into output/<name>/ and writes its
// metrics.json (and OMPL log), telling the batch its progress on stdout as lines
// "stage <name>" and "frame <done> <total>". Returns the process exit status: 0 when
// metrics.json was written (whatever the scenario's status), 130 when interrupted.
int RunScenarioWorker(const BatchSpec& batch, const BatchOptions& options,
                      const WorkerOptions& worker);

}  // namespace mocapnav::batch
