// The long-lived worker pool with a shell script for a worker: jobs are handed out one at a
// time, a worker is reused from job to job, and a worker that dies (a signal, its own exit,
// a timeout) costs only the job it held: a fresh one takes the next.

#include "batch/worker_pool.h"

#include <fstream>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "support/test_data.h"

namespace mocapnav::batch {
namespace {

namespace fs = std::filesystem;

// A worker that understands: "ok X" (a progress line, then done 0), "status N" (done N),
// "pid" (says its pid), "die" (kill -9 itself), "exit N", "sleep S", "stderr X", "peak KB"
// (says its peak resident set).
constexpr const char* kWorker = R"(
while read -r verb arg; do
  case $verb in
    ok) echo "progress $arg"; echo "done 0" ;;
    status) echo "done $arg" ;;
    pid) echo "pid $$"; echo "done 0" ;;
    die) kill -9 $$ ;;
    exit) exit "$arg" ;;
    sleep) sleep "$arg"; echo "done 0" ;;
    stderr) echo "$arg" >&2; echo "done 0" ;;
    peak) echo "peak_rss_kb $arg"; echo "done 0" ;;
  esac
done
)";

struct Outcome {
    WorkerExit exit;
    std::vector<std::string> lines;
    bool started = false;
};

struct PoolRun {
    std::vector<Outcome> jobs;
    PoolStats stats;
    fs::path dir;  // the jobs' logs: job<N>.log
};

PoolRun RunJobs(const std::string& folder, const std::vector<std::string>& commands, int parallel,
                double timeout_s = 0, int jobs_per_worker = 0) {
    const fs::path dir = testing::ScratchDir(folder);
    std::vector<WorkerJob> jobs;
    for (size_t i = 0; i < commands.size(); ++i)
        jobs.push_back({commands[i], dir / ("job" + std::to_string(i) + ".log"),
                        dir / ("job" + std::to_string(i) + ".pid"), timeout_s});
    PoolRun run;
    run.dir = dir;
    run.jobs.resize(jobs.size());
    WorkerCallbacks cb;
    cb.started = [&](int j) { run.jobs[static_cast<size_t>(j)].started = true; };
    cb.line = [&](int j, const std::string& l) {
        run.jobs[static_cast<size_t>(j)].lines.push_back(l);
    };
    cb.finished = [&](int j, const WorkerExit& e) {
        run.jobs[static_cast<size_t>(j)].exit = e;
        EXPECT_FALSE(fs::exists(jobs[static_cast<size_t>(j)].pid_file)) << "removed at the end";
    };
    run.stats = RunWorkers({"/bin/sh", "-c", kWorker}, jobs, {parallel, jobs_per_worker}, cb);
    return run;
}

TEST(WorkerPool, WorkersTakeJobAfterJobAndADeathCostsOnlyItsJob) {
    // One slot, so that which worker takes which job is fixed.
    const PoolRun r = RunJobs(
        "pool_deaths", {"ok a", "pid", "die", "ok b", "pid", "exit 3", "status 7", "pid"}, 1);
    for (const Outcome& o : r.jobs) EXPECT_TRUE(o.started);
    EXPECT_EQ(r.jobs[0].exit.exit_code, 0);
    EXPECT_EQ(r.jobs[0].lines, std::vector<std::string>{"progress a"});
    // kill -9: the job ends with the signal; the job after it still runs, on a new worker.
    EXPECT_EQ(r.jobs[2].exit.signal, 9);
    EXPECT_EQ(r.jobs[2].exit.Describe(0), "killed by signal 9 (SIGKILL)");
    EXPECT_EQ(r.jobs[3].exit.exit_code, 0);
    EXPECT_EQ(r.jobs[3].lines, std::vector<std::string>{"progress b"});
    // A worker that exits: the job ends with its exit status.
    EXPECT_EQ(r.jobs[5].exit.exit_code, 3);
    EXPECT_EQ(r.jobs[5].exit.signal, 0);
    // A job's own status comes through "done N".
    EXPECT_EQ(r.jobs[6].exit.exit_code, 7);
    // Two deaths: three workers in all, each telling its own pid.
    EXPECT_EQ(r.stats.workers_started, 3);
    std::set<std::string> pids;
    for (size_t j : {1, 4, 7}) {
        ASSERT_EQ(r.jobs[j].lines.size(), 1u);
        pids.insert(r.jobs[j].lines[0]);
    }
    EXPECT_EQ(pids.size(), 3u);
}

TEST(WorkerPool, TwoSlotsFinishEveryJobThoughWorkersDie) {
    const PoolRun r = RunJobs("pool_two", {"die", "ok a", "die", "ok b", "ok c", "die", "ok d"}, 2);
    for (size_t j : {1, 3, 4, 6}) EXPECT_EQ(r.jobs[j].exit.exit_code, 0) << j;
    for (size_t j : {0, 2, 5}) EXPECT_EQ(r.jobs[j].exit.signal, 9) << j;
    // Two to start with and at most one more for each death.
    EXPECT_GE(r.stats.workers_started, 2);
    EXPECT_LE(r.stats.workers_started, 5);
}

TEST(WorkerPool, OneWorkerRunsEveryJobWhenNoneDies) {
    const PoolRun r = RunJobs("pool_reuse", {"pid", "pid", "pid", "pid", "pid"}, 1);
    EXPECT_EQ(r.stats.workers_started, 1);
    std::set<std::string> pids;
    for (const Outcome& o : r.jobs) {
        EXPECT_EQ(o.exit.exit_code, 0);
        ASSERT_EQ(o.lines.size(), 1u);
        pids.insert(o.lines[0]);
    }
    EXPECT_EQ(pids.size(), 1u) << "the same process took every job";
}

TEST(WorkerPool, AWorkerIsRetiredAfterItsShareOfJobsAndAFreshOneTakesOver) {
    const PoolRun r = RunJobs("pool_retire", {"pid", "pid", "pid", "pid", "pid", "die", "pid"}, 1,
                              0, /*jobs_per_worker=*/2);
    std::vector<std::string> pid_of;
    for (size_t j : {0, 1, 2, 3, 4, 6}) {
        EXPECT_EQ(r.jobs[j].exit.exit_code, 0) << "a retirement costs no job: " << j;
        ASSERT_EQ(r.jobs[j].lines.size(), 1u);
        pid_of.push_back(r.jobs[j].lines[0]);
    }
    EXPECT_EQ(r.jobs[5].exit.signal, 9);
    // Jobs 0-1, 2-3 and 4-5 each on a worker of their own; 6 on the one that replaced the dead.
    EXPECT_EQ(pid_of[0], pid_of[1]);
    EXPECT_NE(pid_of[1], pid_of[2]);
    EXPECT_EQ(pid_of[2], pid_of[3]);
    EXPECT_NE(pid_of[3], pid_of[4]);
    EXPECT_NE(pid_of[4], pid_of[5]);
    EXPECT_EQ(r.stats.workers_retired, 2);
    EXPECT_EQ(r.stats.workers_started, 4);
}

// The pool keeps the largest peak a worker says of itself, and passes the line on to no one.
TEST(WorkerPool, ThePeakIsTheLargestAWorkerSaysOfItself) {
    const PoolRun run = RunJobs("pool_peak", {"peak 5000", "peak 70000", "ok a", "peak 300"}, 2);
    EXPECT_EQ(run.stats.worker_peak_rss_kb, 70000);
    for (const Outcome& o : run.jobs) {
        EXPECT_EQ(o.exit.exit_code, 0);
        for (const std::string& l : o.lines) EXPECT_EQ(l.find("peak"), std::string::npos) << l;
    }
}

TEST(WorkerPool, AJobPastItsTimeIsKilledAndTheNextRunsOnAFreshWorker) {
    const PoolRun r = RunJobs("pool_timeout", {"ok a", "sleep 30", "ok b"}, 1, /*timeout_s=*/1);
    EXPECT_EQ(r.jobs[0].exit.exit_code, 0);
    EXPECT_TRUE(r.jobs[1].exit.timed_out);
    EXPECT_LT(r.jobs[1].exit.wall_s, 20) << "SIGTERM ends the sleep's group, not the sleep";
    EXPECT_EQ(r.jobs[1].exit.Describe(1), "timed out after 1 s (killed)");
    EXPECT_EQ(r.jobs[2].exit.exit_code, 0);
    EXPECT_EQ(r.jobs[2].lines, std::vector<std::string>{"progress b"});
    EXPECT_EQ(r.stats.workers_started, 2);
}

TEST(WorkerPool, ANewWorkerStartsWithItsFirstJobsLogAsStderr) {
    const PoolRun r = RunJobs("pool_stderr", {"stderr first-words", "die", "stderr after"}, 1);
    EXPECT_EQ(r.jobs[0].exit.exit_code, 0);
    EXPECT_EQ(FileTail(r.dir / "job0.log"), "first-words");
    // The worker after the death starts on the next job's log.
    EXPECT_EQ(FileTail(r.dir / "job2.log"), "after");
}

}  // namespace
}  // namespace mocapnav::batch
