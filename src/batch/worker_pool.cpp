#include "batch/worker_pool.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/stage.h"

extern char** environ;

namespace mocapnav::batch {
namespace {

namespace fs = std::filesystem;

// After SIGTERM a worker has this long to clean up before SIGKILL.
constexpr double kGraceS = 5;

struct Worker {
    pid_t pid = -1;
    int in = -1;          // write end of the worker's stdin (-1 once closed)
    int out = -1;         // read end of its stdout
    std::string pending;  // an unfinished line
    int job = -1;         // the job it runs, -1 when idle
    int served = 0;       // jobs handed to it
    double job_start = 0, term_sent = 0;
    WorkerExit exit;  // of its job
};

const char* SignalName(int sig) {
    switch (sig) {
        case SIGSEGV:
            return "SIGSEGV";
        case SIGABRT:
            return "SIGABRT";
        case SIGKILL:
            return "SIGKILL";
        case SIGTERM:
            return "SIGTERM";
        case SIGINT:
            return "SIGINT";
        case SIGBUS:
            return "SIGBUS";
        case SIGFPE:
            return "SIGFPE";
        case SIGILL:
            return "SIGILL";
        default:
            return "signal";
    }
}

std::pair<int, int> Pipe() {
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0)
        throw core::InternalError(fmt::format("pipe: {}", std::strerror(errno)));
    return {fds[0], fds[1]};
}

// A worker in its own process group, its stdin and stdout piped to the pool, its stderr on
// `log` (truncated).
Worker Spawn(const std::vector<std::string>& worker_argv, const fs::path& log) {
    const auto [in_read, in_write] = Pipe();
    const auto [out_read, out_write] = Pipe();
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, in_read, 0);
    posix_spawn_file_actions_adddup2(&actions, out_write, 1);
    posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attr, 0);  // its own group: a kill reaches its children too
    std::vector<char*> argv;
    for (const std::string& a : worker_argv) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    Worker w;
    const int rc = posix_spawn(&w.pid, argv[0], &actions, &attr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    close(in_read);
    close(out_write);
    if (rc != 0) {
        close(in_write);
        close(out_read);
        throw core::InternalError(
            fmt::format("cannot start {}: {}", worker_argv.front(), std::strerror(rc)));
    }
    fcntl(out_read, F_SETFL, O_NONBLOCK);
    w.in = in_write;
    w.out = out_read;
    return w;
}

void CloseInput(Worker& w) {
    if (w.in >= 0) close(w.in);
    w.in = -1;
}

// Hands a job to an idle worker. False when its stdin is gone (it has died: Reap tells how).
bool Assign(Worker& w, int index, const WorkerJob& job) {
    w.job = index;
    w.job_start = core::NowSeconds();
    w.exit = {};
    if (!job.pid_file.empty()) core::WriteFileAtomic(job.pid_file, fmt::format("{}\n", w.pid));
    const std::string line = job.command + "\n";
    size_t sent = 0;
    while (sent < line.size()) {
        const ssize_t n = write(w.in, line.data() + sent, line.size() - sent);
        if (n > 0) {
            sent += static_cast<size_t>(n);
        } else if (errno != EINTR) {
            CloseInput(w);
            return false;
        }
    }
    return true;
}

// Reads what the worker wrote, calling `on_line` once per whole line. False at end of file.
template <typename F>
bool Drain(Worker& w, F&& on_line) {
    char buffer[4096];
    for (;;) {
        const ssize_t n = read(w.out, buffer, sizeof(buffer));
        if (n > 0) {
            w.pending.append(buffer, static_cast<size_t>(n));
            for (size_t eol; (eol = w.pending.find('\n')) != std::string::npos;) {
                const std::string line = w.pending.substr(0, eol);
                w.pending.erase(0, eol + 1);
                on_line(line);
            }
            continue;
        }
        if (n == 0) return false;
        if (errno == EINTR) continue;
        return true;  // EAGAIN: nothing more for now
    }
}

void Signal(const Worker& w, int sig) { kill(-w.pid, sig); }

// True when the worker has ended; fills its job's exit.
bool Reap(Worker& w) {
    int status = 0;
    if (waitpid(w.pid, &status, WNOHANG) != w.pid) return false;
    if (WIFEXITED(status)) w.exit.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) w.exit.signal = WTERMSIG(status);
    return true;
}

// Asks a worker to stop (SIGTERM), and forces it (SIGKILL) once the grace period is over.
void Stop(Worker& w, double now) {
    if (w.term_sent == 0) {
        Signal(w, SIGTERM);
        w.term_sent = now;
    } else if (now - w.term_sent > kGraceS) {
        Signal(w, SIGKILL);
    }
}

// The pool's state between polls: the workers, and the next job to hand out.
class Pool {
  public:
    Pool(const std::vector<std::string>& argv, const std::vector<WorkerJob>& jobs,
         const PoolOptions& options, const WorkerCallbacks& cb)
        : argv_(argv), jobs_(jobs), options_(options), cb_(cb) {
        options_.parallel = std::max(1, options_.parallel);
    }

    PoolStats Run() {
        // A write to a worker that has just died must fail with EPIPE, not kill the batch.
        struct sigaction ignore {
        }, old{};
        ignore.sa_handler = SIG_IGN;
        sigaction(SIGPIPE, &ignore, &old);
        while (next_ < jobs_.size() || !workers_.empty()) {
            const bool interrupted = core::InterruptRequested();
            if (interrupted) next_ = jobs_.size();
            if (!interrupted) HandOut();
            if (next_ == jobs_.size())
                for (Worker& w : workers_)
                    if (w.job < 0) CloseInput(w);  // nothing left: idle workers may go
            Poll();
            const double now = core::NowSeconds();
            for (size_t i = 0; i < workers_.size();) {
                if (Service(workers_[i], interrupted, now)) {
                    ++i;
                } else {
                    workers_.erase(workers_.begin() + static_cast<long>(i));
                }
            }
        }
        sigaction(SIGPIPE, &old, nullptr);
        return stats_;
    }

  private:
    // Gives the next jobs to idle workers, then to new ones while there is room.
    void HandOut() {
        for (Worker& w : workers_) {
            if (next_ == jobs_.size()) return;
            if (w.job >= 0 || w.in < 0) continue;
            // One that has served its share goes (at the end of its input) and a fresh one
            // takes its place once it has.
            if (options_.jobs_per_worker > 0 && w.served >= options_.jobs_per_worker) {
                CloseInput(w);
                ++stats_.workers_retired;
            } else {
                Start(w);
            }
        }
        while (next_ < jobs_.size() && static_cast<int>(workers_.size()) < options_.parallel) {
            workers_.push_back(Spawn(argv_, jobs_[next_].log));
            ++stats_.workers_started;
            Start(workers_.back());
        }
    }
    void Start(Worker& w) {
        const int index = static_cast<int>(next_++);
        ++w.served;
        Assign(w, index, jobs_[static_cast<size_t>(index)]);  // a dead one is reaped below
        if (cb_.started) cb_.started(index);
    }
    void Poll() {
        std::vector<pollfd> fds;
        for (const Worker& w : workers_) fds.push_back({w.out, POLLIN, 0});
        poll(fds.data(), fds.size(), 100);
    }
    // Reads one worker's lines and ends its job when it says so; stops it when interrupted
    // or past its job's time. False when the worker has ended (and is gone).
    bool Service(Worker& w, bool interrupted, double now) {
        Drain(w, [&](const std::string& line) { OnLine(w, line); });
        if (w.job >= 0) {
            const WorkerJob& job = jobs_[static_cast<size_t>(w.job)];
            if (interrupted) {
                w.exit.interrupted = true;
                Stop(w, now);
            } else if (job.timeout_s > 0 && now - w.job_start > job.timeout_s) {
                w.exit.timed_out = true;
                Stop(w, now);
            }
        } else if (interrupted) {
            CloseInput(w);
        }
        if (!Reap(w)) return true;
        // Whatever it left running in its group goes too (it may hold the pipe open); then the
        // rest of what it wrote is in the pipe already.
        Signal(w, SIGKILL);
        Drain(w, [&](const std::string& line) { OnLine(w, line); });
        if (!w.pending.empty()) OnLine(w, w.pending);
        close(w.out);
        CloseInput(w);
        if (w.job >= 0) Finish(w);
        return false;
    }
    void OnLine(Worker& w, const std::string& line) {
        if (w.job < 0) return;
        int status = 0;
        if (long kb = 0; line.rfind(kPeakLine, 0) == 0 &&
                         std::sscanf(line.c_str() + std::strlen(kPeakLine), "%ld", &kb) == 1) {
            stats_.worker_peak_rss_kb = std::max(stats_.worker_peak_rss_kb, kb);
            return;
        }
        if (line.rfind(kDoneLine, 0) == 0 &&
            std::sscanf(line.c_str() + std::strlen(kDoneLine), "%d", &status) == 1) {
            w.exit.exit_code = status;
            Finish(w);
        } else if (cb_.line) {
            cb_.line(w.job, line);
        }
    }
    void Finish(Worker& w) {
        const int index = w.job;
        const WorkerJob& job = jobs_[static_cast<size_t>(index)];
        if (!job.pid_file.empty()) fs::remove(job.pid_file);
        w.exit.wall_s = core::NowSeconds() - w.job_start;
        w.job = -1;
        if (cb_.finished) cb_.finished(index, w.exit);
    }

    const std::vector<std::string>& argv_;
    const std::vector<WorkerJob>& jobs_;
    PoolOptions options_;
    const WorkerCallbacks& cb_;
    std::vector<Worker> workers_;
    size_t next_ = 0;
    PoolStats stats_;
};

}  // namespace

long OwnPeakRssKb() {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind("VmHWM:", 0) == 0) return std::atol(line.c_str() + 6);
    return 0;
}

std::string WorkerExit::Describe(double timeout_s) const {
    if (timed_out) return fmt::format("timed out after {:g} s (killed)", timeout_s);
    if (interrupted) return "interrupted";
    if (signal) return fmt::format("killed by signal {} ({})", signal, SignalName(signal));
    return fmt::format("exit status {}", exit_code);
}

PoolStats RunWorkers(const std::vector<std::string>& worker_argv,
                     const std::vector<WorkerJob>& jobs, const PoolOptions& options,
                     const WorkerCallbacks& cb) {
    return Pool(worker_argv, jobs, options, cb).Run();
}

int ServeJobs(const std::function<int(const std::string& command)>& run, int stop_status) {
    std::string command;
    while (std::getline(std::cin, command)) {
        if (command.empty()) continue;
        const int status = run(command);
        std::fputs(
            fmt::format("{}{}\n{}{}\n", kPeakLine, OwnPeakRssKb(), kDoneLine, status).c_str(),
            stdout);
        std::fflush(stdout);
        if (status == stop_status) return status;
    }
    return 0;
}

std::string FileTail(const fs::path& file, size_t max_bytes) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return "";
    in.seekg(0, std::ios::end);
    const auto size = static_cast<size_t>(in.tellg());
    const size_t from = size > max_bytes ? size - max_bytes : 0;
    in.seekg(static_cast<std::streamoff>(from));
    std::string text(size - from, '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    if (from > 0) {
        const size_t eol = text.find('\n');
        if (eol != std::string::npos) text.erase(0, eol + 1);
    }
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    return text;
}

}  // namespace mocapnav::batch
