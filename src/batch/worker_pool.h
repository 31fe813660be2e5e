#pragma once
// Long-lived worker processes, at most N at once, each taking job after job. A worker reads
// one job's command line at a time on its stdin, tells its progress on stdout a line at a
// time, and ends the job with the line "done <status>" (kDoneLine). A worker that ends while
// it holds a job (its own exit, a signal from a crash, the OOM killer or kill -9 from outside,
// or killed for running past the job's time limit) costs only that job: the job ends with
// what ended the worker, and a fresh worker takes the next one. Each worker runs in its own
// process group, so a timeout or Ctrl-C also stops what it started. Knows nothing of
// scenarios.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace mocapnav::batch {

// The line a worker writes when it has finished a job: "done <status>".
inline constexpr const char* kDoneLine = "done ";
// Before it, a worker says its own peak resident set (VmHWM): wait4's would be its parent's
// when that was larger at the fork.
inline constexpr const char* kPeakLine = "peak_rss_kb ";

// This process's own peak resident set in KB (VmHWM; 0 where /proc has none). Not getrusage's
// ru_maxrss, which keeps the parent's peak at the fork across exec.
long OwnPeakRssKb();

struct WorkerJob {
    std::string command;             // one line, sent to a worker's stdin
    std::filesystem::path log;       // the job's stderr: a new worker starts on it (truncated),
                                     // and the worker moves its stderr onto each job's log
    std::filesystem::path pid_file;  // holds the worker's pid while the job runs ("" for none)
    double timeout_s = 0;            // 0: no limit
};

struct WorkerExit {
    int exit_code = -1;        // the job's status, or the worker's exit status when it ended
    int signal = 0;            // when a signal ended the worker
    bool timed_out = false;    // the worker was killed for running past timeout_s
    bool interrupted = false;  // stopped because the pool was interrupted (Ctrl-C)
    double wall_s = 0;         // of the job
    // "exit status 3", "killed by signal 9 (SIGKILL)", "timed out after 60 s (killed)".
    std::string Describe(double timeout_s) const;
};

struct WorkerCallbacks {
    std::function<void(int job)> started;
    std::function<void(int job, const std::string& line)> line;  // each line of its progress
    std::function<void(int job, const WorkerExit& exit)> finished;
};

struct PoolOptions {
    int parallel = 1;  // workers at once
    // Jobs a worker takes before it is let go (its input closed) and a fresh one takes its
    // slot; 0: no limit. Bounds what a long-lived process accumulates (a fragmented heap).
    int jobs_per_worker = 0;
};

struct PoolStats {
    // 1 per worker slot, plus one for every worker that died or was retired
    int workers_started = 0;
    int workers_retired = 0;      // let go after PoolOptions::jobs_per_worker jobs
    long worker_peak_rss_kb = 0;  // the largest a worker said of itself (kPeakLine)
};

// Runs the jobs in order on at most `options.parallel` workers started with `worker_argv`
// (argv[0]: the executable's path), and returns when all have ended. When
// core::InterruptRequested() turns true it starts no more jobs, stops the running workers (SIGTERM,
// then SIGKILL after a grace period) and returns once they are gone; the unstarted jobs get no
// callback. Throws core::InternalError when a worker cannot be started.
PoolStats RunWorkers(const std::vector<std::string>& worker_argv,
                     const std::vector<WorkerJob>& jobs, const PoolOptions& options,
                     const WorkerCallbacks& callbacks);

// The worker's side: reads job lines from stdin until it closes, runs each with `run` (which
// returns the job's status) and writes kDoneLine with it. Stops early, returning `run`'s
// status, when a job's status is `stop_status` (an interrupted job). Returns 0 at the end of
// its input.
int ServeJobs(const std::function<int(const std::string& command)>& run, int stop_status);

// The last `max_bytes` of a file, from the start of a line ("" when it is missing).
std::string FileTail(const std::filesystem::path& file, size_t max_bytes = 2000);

}  // namespace mocapnav::batch
