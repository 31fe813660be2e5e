#pragma once
// Child processes run side by side, at most N at once, each watched until it ends: by its own
// exit, by a signal (a crash, the OOM killer, kill -9 from outside), or killed for running
// past its time limit. Each child runs in its own process group, so a timeout or Ctrl-C also
// stops what the child started (gnuplot, ...). Knows nothing of scenarios.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace mocapnav::batch {

struct WorkerJob {
    std::vector<std::string> argv;   // argv[0]: the executable's path
    std::filesystem::path log;       // the child's stderr (truncated first)
    std::filesystem::path pid_file;  // holds the child's pid while it runs ("" for none)
    double timeout_s = 0;            // 0: no limit
};

struct WorkerExit {
    int exit_code = -1;        // when it exited by itself
    int signal = 0;            // when a signal ended it
    bool timed_out = false;    // killed for running past timeout_s
    bool interrupted = false;  // stopped because the pool was interrupted (Ctrl-C)
    double wall_s = 0;
    // "exit status 3", "killed by signal 9 (SIGKILL)", "timed out after 60 s (killed)".
    std::string Describe(double timeout_s) const;
};

struct WorkerCallbacks {
    std::function<void(int job)> started;
    std::function<void(int job, const std::string& line)> line;  // each line of its stdout
    std::function<void(int job, const WorkerExit& exit)> finished;
};

// Runs the jobs in order, at most `parallel` at once, and returns when all have ended. When
// core::InterruptRequested() turns true it starts no more, stops the running ones (SIGTERM,
// then SIGKILL after a grace period) and returns once they are gone; the unstarted jobs get
// no callback. Throws core::InternalError when a child cannot be started.
void RunWorkers(const std::vector<WorkerJob>& jobs, int parallel, const WorkerCallbacks& callbacks);

// The last `max_bytes` of a file, from the start of a line ("" when it is missing).
std::string FileTail(const std::filesystem::path& file, size_t max_bytes = 2000);

}  // namespace mocapnav::batch
