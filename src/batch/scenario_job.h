#pragma once
// What the batch and its workers both know of one scenario job: the context its metrics
// record, the command that reproduces it, and the worker's command line. Internal to batch/.

#include <string>
#include <vector>

#include "batch/batch_runner.h"
#include "scenario/scenario_metrics.h"

namespace mocapnav::batch {

// The one command that reruns this scenario alone.
std::string ReproCommand(const BatchSpec& batch, const ScenarioSpec& spec, const BatchOptions& o);

// The context of the scenario's metrics (all but seed, data and wall time); `index` is the
// scenario's place in the batch file.
scenario::ScenarioContext ContextFor(const BatchSpec& batch, const ScenarioSpec& spec, int index,
                                     const BatchOptions& o, const std::string& fingerprint,
                                     int jobs);

// `mocapnav batch-worker ...` for this batch, with every option of the batch that matters.
std::vector<std::string> WorkerArgv(const BatchSpec& batch, const BatchOptions& o,
                                    const WorkerOptions& worker);
// One scenario as the batch hands it to a worker: the whole spec travels in the job line, so
// a worker never reads the batch file, nor holds a copy of every scenario in it.
struct WorkerJobSpec {
    ScenarioSpec spec;
    int index = 0;  // in the batch file
    std::string fingerprint;
    int threads = 1;
};
// "run INDEX FINGERPRINT THREADS {spec as one line of JSON}".
std::string WorkerJobLine(const WorkerJobSpec& job);
// Its inverse; core::InternalError for a line the batch cannot have written.
WorkerJobSpec ParseWorkerJobLine(const std::string& line);

// Where a scenario's worker writes: its stderr, and its pid while it runs.
inline constexpr const char* kWorkerLog = "worker.log";
inline constexpr const char* kWorkerPid = "worker.pid";
// The threads a running worker may now use, raised by the batch when others have finished
// and none is left to start (so the last scenario does not run on one core of many).
inline constexpr const char* kWorkerThreads = "worker.threads";

}  // namespace mocapnav::batch
