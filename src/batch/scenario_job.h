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

// The context of the scenario's metrics (all but seed, data and wall time).
scenario::ScenarioContext ContextFor(const BatchSpec& batch, const ScenarioSpec& spec,
                                     const BatchOptions& o, const std::string& fingerprint,
                                     int jobs);

// `mocapnav batch-worker ...` for this batch, with every option of the batch that matters.
std::vector<std::string> WorkerArgv(const BatchSpec& batch, const BatchOptions& o,
                                    const WorkerOptions& worker);
// The line that hands a worker one scenario (see RunScenarioWorker).
std::string WorkerJobLine(const std::string& scenario, const std::string& fingerprint, int threads);

// Where a scenario's worker writes: its stderr, and its pid while it runs.
inline constexpr const char* kWorkerLog = "worker.log";
inline constexpr const char* kWorkerPid = "worker.pid";
// The threads a running worker may now use, raised by the batch when others have finished
// and none is left to start (so the last scenario does not run on one core of many).
inline constexpr const char* kWorkerThreads = "worker.threads";

}  // namespace mocapnav::batch
