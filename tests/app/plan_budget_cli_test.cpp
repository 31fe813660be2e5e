// The planner's bounds, through the binary: a time budget that runs out ends the plan with its
// status, and Ctrl-C or SIGTERM stop it within a second, leaving nothing half-written.

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/cli_runner.h"
#include "core/atomic_file.h"
#include "support/test_data.h"

extern char** environ;

namespace mocapnav::testing {
namespace {
namespace fs = std::filesystem;

// A 60 x 60 m floor with `posts` thin posts on a grid, start and goal at opposite corners.
fs::path PostsScene(const fs::path& dir, int posts) {
    std::string yaml =
        "name: posts\nfloor: {min: [-30, -30], max: [30, 30]}\n"
        "start: {x: -29, y: -29, heading_deg: 45}\ngoal: {x: 29, y: 29, heading_deg: 45}\n"
        "obstacles:\n";
    const int side = static_cast<int>(std::ceil(std::sqrt(posts)));
    for (int i = 0; i < posts; ++i) {
        const double x = -27 + 54.0 * (i % side) / side, y = -27 + 54.0 * (i / side) / side;
        yaml += "  - box: {center: [" + std::to_string(x) + ", " + std::to_string(y) +
                ", 1.0], size: [0.2, 0.2, 2.0], yaw_deg: 30}\n";
    }
    core::WriteFileAtomic(dir / "posts.yaml", yaml);
    return dir / "posts.yaml";
}

TEST(PlanCli, ABudgetThatRunsOutEndsThePlanWithItsStatusAndSavesNoRoadmap) {
    const fs::path dir = ScratchDir("plan_budget");
    PostsScene(dir, 400);
    const CliResult r = RunCli({"plan", "posts.yaml", "-o", "out", "--stature", "1.57",
                                "--max-planning-s", "0.001", "--roadmap", "posts.roadmap"},
                               dir);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("planning_budget: the planning budget of 0.001 s (--max-planning-s) "
                            "ran out:"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("milestones and"), std::string::npos) << r.output;  // how far it got
    EXPECT_EQ(nlohmann::json::parse(core::ReadFile(dir / "out" / "plan.json"))["status"],
              "planning_budget");
    EXPECT_FALSE(fs::exists(dir / "posts.roadmap")) << "a roadmap cut short is no roadmap";
    // With the default budget the same scene is planned, and its roadmap saved.
    const CliResult whole = RunCli(
        {"plan", "posts.yaml", "-o", "out", "--stature", "1.57", "--roadmap", "posts.roadmap"},
        dir);
    EXPECT_EQ(whole.exit_code, 0) << whole.output;
    EXPECT_TRUE(fs::exists(dir / "posts.roadmap"));
}

// `plan` asked for a roadmap far beyond what it can learn in the test's time, stopped by each
// signal 1.5 s in: it exits within a second with 130, and writes nothing.
TEST(PlanCli, SigintAndSigtermStopPlanningWithinASecond) {
    const fs::path dir = ScratchDir("plan_signal");
    PostsScene(dir, 100);
    for (const int sig : {SIGINT, SIGTERM}) {
        const std::string cli = MOCAPNAV_CLI, scene = (dir / "posts.yaml").string(),
                          out = (dir / ("out" + std::to_string(sig))).string();
        std::vector<std::string> args = {
            cli,         "plan", scene,          "-o",      out,
            "--stature", "1.57", "--milestones", "1000000", "--max-planning-s",
            "0"};
        std::vector<char*> argv;
        for (std::string& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        pid_t pid = 0;
        ASSERT_EQ(posix_spawn(&pid, cli.c_str(), nullptr, nullptr, argv.data(), environ), 0);
        std::this_thread::sleep_for(std::chrono::milliseconds(1500));
        const auto signalled = std::chrono::steady_clock::now();
        ASSERT_EQ(kill(pid, sig), 0);
        int status = 0;
        waitpid(pid, &status, 0);
        const double took =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - signalled).count();
        EXPECT_LT(took, 1.0) << "signal " << sig;
        ASSERT_TRUE(WIFEXITED(status)) << "signal " << sig << " killed it";
        EXPECT_EQ(WEXITSTATUS(status), 130) << "signal " << sig;
        EXPECT_FALSE(fs::exists(out)) << "nothing written";
    }
}

}  // namespace
}  // namespace mocapnav::testing
