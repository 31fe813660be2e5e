// A batch whose scenarios die in every way a process can: each death is recorded with what
// ended it, the last stage reached, the tail of its stderr and the command that reproduces
// it; the other scenarios finish, the report is written, and a rerun redoes only the dead.

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/cli_runner.h"
#include "core/atomic_file.h"
#include "core/build_info.h"
#include "support/test_data.h"

namespace mocapnav::testing {
namespace {
namespace fs = std::filesystem;

constexpr const char* kScene = R"(name: NAME
floor: {min: [-2.5, -1.5], max: [2.5, 1.5]}
start: {x: -1.8, y: 0, heading_deg: 0}
goal: {x: 1.8, y: 0, heading_deg: 0}
obstacles: []
seed: 3
planner: {milestones: 60}
expected: {behaviours: [walk]}
)";

// Two tiny scenes, "first" and "second", in a batch rendered at `size`.
fs::path MakeBatch(const std::string& folder, const std::string& size = "64, 36") {
    const fs::path dir = ScratchDir(folder);
    for (const std::string name : {"first", "second"}) {
        std::string text = kScene;
        text.replace(text.find("NAME"), 4, name);
        std::ofstream(dir / (name + ".yaml")) << text;
    }
    std::ofstream(dir / "batch.yaml") << "name: deaths\nrender: {size: [" << size
                                      << "], spp: 1, strobe: 2}\nscenarios:\n"
                                         "  - scene: first.yaml\n  - scene: second.yaml\n";
    return dir;
}

nlohmann::json Metrics(const fs::path& dir) {
    return nlohmann::json::parse(core::ReadFile(dir / "metrics.json"));
}

// Runs the batch with MOCAPNAV_FAILPOINT set to `failpoints`.
CliResult RunWithFailpoints(const fs::path& dir, const std::string& failpoints,
                            std::vector<std::string> extra = {}) {
    setenv("MOCAPNAV_FAILPOINT", failpoints.c_str(), 1);
    std::vector<std::string> args = {"batch", "batch.yaml", "-o", "out", "--jobs", "2"};
    args.insert(args.end(), extra.begin(), extra.end());
    CliResult r = RunCli(args, dir);
    unsetenv("MOCAPNAV_FAILPOINT");
    return r;
}

void ExpectDeath(const fs::path& scenario, const std::string& what, const std::string& stage,
                 const std::string& kind) {
    SCOPED_TRACE(scenario.string());
    const auto m = Metrics(scenario);
    EXPECT_EQ(m["status"], "failed");
    const std::string error = m["error"].get<std::string>();
    EXPECT_NE(error.find(what), std::string::npos) << error;
    EXPECT_EQ(m["failure"]["kind"], kind) << m["failure"];
    if (kind != "error") {
        EXPECT_EQ(m["failure"]["stage"], stage);
        EXPECT_NE(error.find("in stage " + stage), std::string::npos) << error;
    }
    EXPECT_NE(m["repro"].get<std::string>().find("--only " + scenario.filename().string()),
              std::string::npos);
}

TEST(BatchWorkers, EveryFailpointKindIsRecordedAndTheOtherScenarioFinishes) {
    MOCAPNAV_NEED_SHARED_DATA();
    const fs::path dir = MakeBatch("workers_failpoints");
    CliResult r =
        RunWithFailpoints(dir, "first:plan:segv,second:synthesize:abort", {"--no-render"});
    EXPECT_EQ(r.exit_code, 1) << r.output;
    ExpectDeath(dir / "out" / "first", "killed by signal 11 (SIGSEGV)", "roadmap", "signal");
    ExpectDeath(dir / "out" / "second", "killed by signal 6 (SIGABRT)", "synthesis", "signal");
    // The tail of the worker's stderr is in the record.
    EXPECT_NE(Metrics(dir / "out" / "first")["failure"]["stderr_tail"].get<std::string>().find(
                  "failpoint: segv at stage plan"),
              std::string::npos);
    EXPECT_TRUE(fs::exists(dir / "out" / "index.html")) << "the report is written";

    r = RunWithFailpoints(dir, "first:segment:throw", {"--no-render"});
    EXPECT_EQ(r.exit_code, 1) << r.output;
    ExpectDeath(dir / "out" / "first", "failpoint: throw at stage segment", "", "error");
    EXPECT_EQ(Metrics(dir / "out" / "second")["status"], "ok") << "no failpoint: it finishes";

    // Long enough for a worker under ASan on a loaded machine to reach the planner.
    r = RunWithFailpoints(dir, "first:plan:hang", {"--no-render", "--timeout", "15"});
    EXPECT_EQ(r.exit_code, 1) << r.output;
    ExpectDeath(dir / "out" / "first", "timed out after 15 s", "roadmap", "timeout");
    EXPECT_NE(r.output.find("up to date"), std::string::npos) << "second was done: " << r.output;

    // The render stages: frames, then the video encoder.
    r = RunWithFailpoints(dir, "first:render:segv,second:encode:abort");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    ExpectDeath(dir / "out" / "first", "SIGSEGV", "render", "signal");
    ExpectDeath(dir / "out" / "second", "SIGABRT", "render", "signal");
    // A malformed failpoint is an error of its own, named.
    r = RunWithFailpoints(dir, "first:nowhere:segv", {"--no-render", "--force"});
    EXPECT_NE(Metrics(dir / "out" / "first")["error"].get<std::string>().find(
                  "MOCAPNAV_FAILPOINT first:nowhere:segv"),
              std::string::npos);
}

// Waits until `path` exists (up to a minute).
bool WaitFor(const fs::path& path) {
    for (int i = 0; i < 1200 && !fs::exists(path); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    return fs::exists(path);
}

TEST(BatchWorkers, AWorkerKilledFromOutsideIsRecordedAndTheRerunRedoesOnlyIt) {
    MOCAPNAV_NEED_SHARED_DATA();
    const fs::path dir = MakeBatch("workers_kill9", "320, 180");
    const std::string cli = MOCAPNAV_CLI, batch = (dir / "batch.yaml").string(),
                      out = (dir / "out").string();
    std::vector<char*> argv = {const_cast<char*>(cli.c_str()),   const_cast<char*>("batch"),
                               const_cast<char*>(batch.c_str()), const_cast<char*>("-o"),
                               const_cast<char*>(out.c_str()),   nullptr};
    pid_t batch_pid = 0;
    ASSERT_EQ(posix_spawn(&batch_pid, cli.c_str(), nullptr, nullptr, argv.data(), environ), 0);
    // Kill the second scenario's worker once it is rendering.
    ASSERT_TRUE(WaitFor(dir / "out" / "second" / "frames" / "frame_00002.png"));
    const pid_t worker = std::stoi(core::ReadFile(dir / "out" / "second" / "worker.pid"));
    ASSERT_GT(worker, 0);
    ASSERT_EQ(kill(worker, SIGKILL), 0);
    int status = 0;
    waitpid(batch_pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 1);
    EXPECT_EQ(Metrics(dir / "out" / "first")["status"], "ok");
    ExpectDeath(dir / "out" / "second", "killed by signal 9 (SIGKILL)", "render", "signal");
    EXPECT_FALSE(fs::exists(dir / "out" / "second" / "worker.pid"));
    const std::string md = core::ReadFile(dir / "out" / "report.md");
    EXPECT_NE(md.find("| second | failed |"), std::string::npos) << md;
    // The rerun redoes only the killed scenario.
    const CliResult again = RunCli({"batch", "batch.yaml", "-o", "out"}, dir);
    EXPECT_EQ(again.exit_code, 0) << again.output;
    // One scenario left to run: one worker, with every hardware thread.
    EXPECT_EQ(Metrics(dir / "out" / "second")["machine"]["threads"],
              nlohmann::json::array({core::HardwareThreads()}));
    EXPECT_NE(again.output.find("first              up to date"), std::string::npos)
        << again.output;
    EXPECT_EQ(Metrics(dir / "out" / "second")["status"], "ok");
}

TEST(BatchWorkers, WorkersShareTheHardwareThreads) {
    MOCAPNAV_NEED_SHARED_DATA();
    const fs::path dir = MakeBatch("workers_threads");
    const int hw = core::HardwareThreads();
    const CliResult r =
        RunCli({"batch", "batch.yaml", "-o", "out", "--no-render", "--jobs", "1"}, dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("1 workers x " + std::to_string(std::max(1, hw)) + " threads"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(Metrics(dir / "out" / "first")["machine"]["jobs"], 1);
    EXPECT_EQ(Metrics(dir / "out" / "first")["machine"]["threads"],
              nlohmann::json::array({std::max(1, hw)}));
}

// Three scenes in one long-lived worker, and each in a worker of its own: the same bytes.
// Whatever a worker holds between scenarios (the database, the motion library, Embree's
// device, scratch buffers) must not change the next one's result.
TEST(BatchWorkers, AWorkerThatRanOtherScenariosFirstGivesTheSameOutputs) {
    MOCAPNAV_NEED_SHARED_DATA();
    const fs::path dir = MakeBatch("workers_reuse");
    // A low wall to jump, with room to run up to it (from 1.8 m the jump's take-off clips
    // the wall: a `penetrating` scenario, issue 35).
    std::string third = kScene;
    third.replace(third.find("NAME"), 4, "third");
    third.replace(third.find("obstacles: []"), 13,
                  "obstacles:\n  - box: {center: [0, 0, 0.12], size: [0.3, 3.0, 0.24]}");
    third.replace(third.find("[-2.5, -1.5], max: [2.5, 1.5]"), 29, "[-3, -1.5], max: [3, 1.5]");
    third.replace(third.find("x: -1.8"), 7, "x: -2.5");
    third.replace(third.find("x: 1.8"), 6, "x: 2.5");
    std::ofstream(dir / "third.yaml") << third;
    std::ofstream(dir / "three.yaml") << "name: three\nscenarios:\n  - scene: first.yaml\n"
                                         "  - scene: second.yaml\n  - scene: third.yaml\n";
    const CliResult one =
        RunCli({"batch", "three.yaml", "-o", "one", "--no-render", "--jobs", "1"}, dir);
    ASSERT_EQ(one.exit_code, 0) << one.output;
    EXPECT_NE(one.output.find("1 workers x"), std::string::npos) << one.output;
    const CliResult own =
        RunCli({"batch", "three.yaml", "-o", "own", "--no-render", "--jobs", "3"}, dir);
    ASSERT_EQ(own.exit_code, 0) << own.output;
    for (const char* name : {"first", "second", "third"}) {
        for (const char* file : {"motion.bvh", "path.csv", "motion.json"}) {
            SCOPED_TRACE(std::string(name) + "/" + file);
            const std::string a = core::ReadFile(dir / "one" / name / file);
            EXPECT_FALSE(a.empty());
            EXPECT_TRUE(a == core::ReadFile(dir / "own" / name / file));
        }
    }
}

// The output folder is locked while a batch writes it: a second batch is refused at once,
// told who holds it, and writes nothing.
TEST(BatchWorkers, ASecondBatchIntoAFolderAnotherHoldsIsRefusedAtOnce) {
    MOCAPNAV_NEED_SHARED_DATA();
    const fs::path dir = MakeBatch("workers_lock");
    const std::string cli = MOCAPNAV_CLI, batch = (dir / "batch.yaml").string(),
                      out = (dir / "out").string();
    setenv("MOCAPNAV_FAILPOINT", "first:plan:hang", 1);
    std::vector<char*> argv = {const_cast<char*>(cli.c_str()),
                               const_cast<char*>("batch"),
                               const_cast<char*>(batch.c_str()),
                               const_cast<char*>("-o"),
                               const_cast<char*>(out.c_str()),
                               const_cast<char*>("--no-render"),
                               const_cast<char*>("--jobs"),
                               const_cast<char*>("1"),
                               nullptr};
    pid_t holder = 0;
    ASSERT_EQ(posix_spawn(&holder, cli.c_str(), nullptr, nullptr, argv.data(), environ), 0);
    unsetenv("MOCAPNAV_FAILPOINT");
    ASSERT_TRUE(WaitFor(dir / "out" / "first" / "worker.pid"));
    const auto t0 = std::chrono::steady_clock::now();
    const CliResult second = RunCli({"batch", "batch.yaml", "-o", "out", "--no-render"}, dir);
    const double waited =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(second.exit_code, 2) << second.output;
    EXPECT_NE(second.output.find("another batch is writing into this folder (pid " +
                                 std::to_string(holder) + " on host "),
              std::string::npos)
        << second.output;
    EXPECT_LT(waited, 30) << "refused at once, not after the holder's scenarios";
    EXPECT_FALSE(fs::exists(dir / "out" / "second" / "metrics.json")) << "it wrote nothing";
    kill(holder, SIGTERM);
    int status = 0;
    waitpid(holder, &status, 0);
    // The lock goes with its holder: the next batch runs.
    const CliResult after = RunCli({"batch", "batch.yaml", "-o", "out", "--no-render"}, dir);
    EXPECT_EQ(after.exit_code, 0) << after.output;
}

// Two workers on two or more cores: when the quick one finishes, nothing is left to start,
// and the slow one still rendering is told to use the cores the quick one freed.
TEST(BatchWorkers, TheLastRunningWorkerIsWidened) {
    MOCAPNAV_NEED_SHARED_DATA();
    const int hw = core::HardwareThreads();
    if (hw < 2) GTEST_SKIP() << "one hardware thread: nothing to widen";
    const fs::path dir = MakeBatch("workers_widen");
    std::ofstream(dir / "uneven.yaml")
        << "name: uneven\nrender: {size: [64, 36], spp: 1, strobe: 0, video: false}\n"
           "scenarios:\n  - scene: first.yaml\n"
           "  - scene: second.yaml\n    render: {size: [480, 270], spp: 2}\n";
    const CliResult r = RunCli({"batch", "uneven.yaml", "-o", "out", "--jobs", "2"}, dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(Metrics(dir / "out" / "first")["machine"]["threads"],
              nlohmann::json::array({hw / 2}));
    EXPECT_EQ(Metrics(dir / "out" / "second")["machine"]["threads"],
              nlohmann::json::array({hw / 2, hw}))
        << r.output;
    EXPECT_FALSE(fs::exists(dir / "out" / "second" / "worker.threads"));
}

}  // namespace
}  // namespace mocapnav::testing
