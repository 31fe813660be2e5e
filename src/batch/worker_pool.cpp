#include "batch/worker_pool.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/stage.h"

extern char** environ;

namespace mocapnav::batch {
namespace {

namespace fs = std::filesystem;

// After SIGTERM a child has this long to clean up before SIGKILL.
constexpr double kGraceS = 5;

struct Running {
    int job = -1;
    pid_t pid = -1;
    int out = -1;         // read end of the child's stdout
    std::string pending;  // an unfinished line
    double start = 0, term_sent = 0;
    WorkerExit exit;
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

Running Spawn(const WorkerJob& job, int index) {
    int pipe_fds[2];
    if (pipe2(pipe_fds, O_CLOEXEC) != 0)
        throw core::InternalError(fmt::format("pipe: {}", std::strerror(errno)));
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], 1);
    posix_spawn_file_actions_addopen(&actions, 2, job.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attr, 0);  // its own group: a kill reaches its children too
    std::vector<char*> argv;
    for (const std::string& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    Running r;
    r.job = index;
    const int rc = posix_spawn(&r.pid, argv[0], &actions, &attr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    close(pipe_fds[1]);
    if (rc != 0) {
        close(pipe_fds[0]);
        throw core::InternalError(
            fmt::format("cannot start {}: {}", job.argv.front(), std::strerror(rc)));
    }
    fcntl(pipe_fds[0], F_SETFL, O_NONBLOCK);
    r.out = pipe_fds[0];
    r.start = core::NowSeconds();
    if (!job.pid_file.empty()) core::WriteFileAtomic(job.pid_file, fmt::format("{}\n", r.pid));
    return r;
}

// Reads what the child wrote, calling back once per whole line. False at end of file.
bool Drain(Running& r, const WorkerCallbacks& cb) {
    char buffer[4096];
    for (;;) {
        const ssize_t n = read(r.out, buffer, sizeof(buffer));
        if (n > 0) {
            r.pending.append(buffer, static_cast<size_t>(n));
            for (size_t eol; (eol = r.pending.find('\n')) != std::string::npos;) {
                if (cb.line) cb.line(r.job, r.pending.substr(0, eol));
                r.pending.erase(0, eol + 1);
            }
            continue;
        }
        if (n == 0) return false;
        if (errno == EINTR) continue;
        return true;  // EAGAIN: nothing more for now
    }
}

void Signal(const Running& r, int sig) { kill(-r.pid, sig); }

// True when the child has ended; fills its exit.
bool Reap(Running& r) {
    int status = 0;
    const pid_t got = waitpid(r.pid, &status, WNOHANG);
    if (got != r.pid) return false;
    if (WIFEXITED(status)) r.exit.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) r.exit.signal = WTERMSIG(status);
    r.exit.wall_s = core::NowSeconds() - r.start;
    return true;
}

// Asks a child to stop (SIGTERM), and forces it (SIGKILL) once the grace period is over.
void Stop(Running& r, double now) {
    if (r.term_sent == 0) {
        Signal(r, SIGTERM);
        r.term_sent = now;
    } else if (now - r.term_sent > kGraceS) {
        Signal(r, SIGKILL);
    }
}

}  // namespace

std::string WorkerExit::Describe(double timeout_s) const {
    if (timed_out) return fmt::format("timed out after {:g} s (killed)", timeout_s);
    if (interrupted) return "interrupted";
    if (signal) return fmt::format("killed by signal {} ({})", signal, SignalName(signal));
    return fmt::format("exit status {}", exit_code);
}

void RunWorkers(const std::vector<WorkerJob>& jobs, int parallel, const WorkerCallbacks& cb) {
    std::vector<Running> running;
    size_t next = 0;
    parallel = std::max(1, parallel);
    while (next < jobs.size() || !running.empty()) {
        const bool interrupted = core::InterruptRequested();
        while (!interrupted && next < jobs.size() && static_cast<int>(running.size()) < parallel) {
            running.push_back(Spawn(jobs[next], static_cast<int>(next)));
            if (cb.started) cb.started(static_cast<int>(next));
            ++next;
        }
        if (interrupted) next = jobs.size();
        std::vector<pollfd> fds;
        for (const Running& r : running) fds.push_back({r.out, POLLIN, 0});
        poll(fds.data(), fds.size(), 100);
        const double now = core::NowSeconds();
        for (size_t i = 0; i < running.size();) {
            Running& r = running[i];
            const WorkerJob& job = jobs[static_cast<size_t>(r.job)];
            Drain(r, cb);
            if (interrupted) {
                r.exit.interrupted = true;
                Stop(r, now);
            } else if (job.timeout_s > 0 && now - r.start > job.timeout_s) {
                r.exit.timed_out = true;
                Stop(r, now);
            }
            if (!Reap(r)) {
                ++i;
                continue;
            }
            // Whatever it left running in its group goes too (it may hold the pipe open);
            // then the rest of what the child wrote is in the pipe already.
            Signal(r, SIGKILL);
            Drain(r, cb);
            if (!r.pending.empty() && cb.line) cb.line(r.job, r.pending);
            close(r.out);
            if (!job.pid_file.empty()) fs::remove(job.pid_file);
            const Running done = std::move(r);
            running.erase(running.begin() + static_cast<long>(i));
            if (cb.finished) cb.finished(done.job, done.exit);
        }
    }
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
