// The planner's bounds, through the binary: a time or memory budget that runs out ends the plan
// with its status, start and goal in plain sight need no roadmap, and Ctrl-C or SIGTERM stop
// plan, run and render within a second, leaving nothing half-written.

#include <signal.h>

#include <chrono>
#include <cmath>
#include <functional>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/cli_runner.h"
#include "core/atomic_file.h"
#include "core/build_info.h"
#include "support/test_data.h"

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

TEST(PlanCli, AMemoryBudgetThatRunsOutEndsThePlanWithItsStatus) {
    const fs::path dir = ScratchDir("plan_memory");
    PostsScene(dir, 100);
    // A roadmap far beyond 4 MB (about 0.6 KB a milestone), with no time budget.
    const CliResult r =
        RunCli({"plan", "posts.yaml", "-o", "out", "--stature", "1.57", "--milestones", "1000000",
                "--max-planning-s", "0", "--max-planning-mb", "4"},
               dir);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("planning_budget: the planning budget of 4 MB (--max-planning-mb) "
                            "ran out:"),
              std::string::npos)
        << r.output;
    const auto plan = nlohmann::json::parse(core::ReadFile(dir / "out" / "plan.json"));
    EXPECT_EQ(plan["status"], "planning_budget");
    // How far it got depends on the allocator (about 0.6 KB a milestone, ten times that under
    // the address sanitizer), but it got somewhere and stopped long before the million.
    EXPECT_GT(plan["nodes"].get<long>(), 0);
    EXPECT_LT(plan["nodes"].get<long>(), 1000000);
}

// Start and goal 8 m apart with nothing between them on the largest floor a scene may have: the
// straight path, with no roadmap of the 10 km floor.
TEST(PlanCli, StartAndGoalInPlainSightNeedNoRoadmap) {
    const fs::path dir = ScratchDir("plan_plain_sight");
    core::WriteFileAtomic(dir / "far.yaml",
                          "name: far\nfloor: {min: [-5000, -5000], max: [5000, 5000]}\n"
                          "start: {x: -4, y: 0, heading_deg: 0}\n"
                          "goal: {x: 4, y: 0, heading_deg: 0}\n");
    const CliResult r = RunCli({"plan", "far.yaml", "-o", "out", "--stature", "1.57"}, dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("start and goal in plain sight, no roadmap learned"), std::string::npos)
        << r.output;
    const auto plan = nlohmann::json::parse(core::ReadFile(dir / "out" / "plan.json"));
    EXPECT_TRUE(plan["plain_sight"].get<bool>());
    EXPECT_EQ(plan["nodes"], 0);
    EXPECT_NEAR(plan["path_length_m"]["smoothed"].get<double>(), 8.0, 1e-6);
    // A post between them on a 40 m floor: not in plain sight, so a roadmap goes round it.
    core::WriteFileAtomic(dir / "post.yaml",
                          "name: post\nfloor: {min: [-20, -20], max: [20, 20]}\n"
                          "start: {x: -4, y: 0, heading_deg: 0}\n"
                          "goal: {x: 4, y: 0, heading_deg: 0}\n"
                          "obstacles:\n  - box: {center: [0, 0, 1], size: [0.3, 0.3, 2]}\n");
    const CliResult round = RunCli({"plan", "post.yaml", "-o", "out2", "--stature", "1.57"}, dir);
    ASSERT_EQ(round.exit_code, 0) << round.output;
    const auto plan2 = nlohmann::json::parse(core::ReadFile(dir / "out2" / "plan.json"));
    EXPECT_FALSE(plan2["plain_sight"].get<bool>());
    EXPECT_GT(plan2["nodes"].get<long>(), 0);
}

// Each command stopped by each signal at a stage that takes a while: it exits within a second
// with 130, and leaves no file half-written.
void ExpectStoppedWithinASecond(const SignalledRun& r, int sig) {
    EXPECT_LT(r.seconds_after_signal, 1.0) << "signal " << sig;
    ASSERT_TRUE(r.exited) << "signal " << sig << " killed it";
    EXPECT_EQ(r.exit_code, 130) << "signal " << sig;
}

void ExpectNoTemporaryFiles(const fs::path& dir) {
    if (!fs::exists(dir)) return;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

std::function<bool(int)> After(double seconds) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    return [until](int) { return std::chrono::steady_clock::now() >= until; };
}

std::function<bool(int)> FramesIn(const fs::path& dir, long count) {
    return [dir, count](int) {
        return fs::exists(dir) &&
               std::distance(fs::directory_iterator(dir), fs::directory_iterator()) >= count;
    };
}

// `plan` asked for a roadmap far beyond what it can learn in the test's time.
TEST(PlanCli, SigintAndSigtermStopPlanningWithinASecond) {
    const fs::path dir = ScratchDir("plan_signal");
    PostsScene(dir, 100);
    for (const int sig : {SIGINT, SIGTERM}) {
        const fs::path out = dir / ("out" + std::to_string(sig));
        const SignalledRun r =
            RunCliUntil({"plan", (dir / "posts.yaml").string(), "-o", out.string(), "--stature",
                         "1.57", "--milestones", "1000000", "--max-planning-s", "0"},
                        After(1.5), sig);
        ExpectStoppedWithinASecond(r, sig);
        EXPECT_FALSE(fs::exists(out)) << "nothing written";
    }
}

// `run` while it reads its clips, while it plans, and while it renders its frames.
TEST(RunCli, SigintAndSigtermStopARunAtEachStage) {
    MOCAPNAV_NEED_SHARED_DATA();
    const fs::path dir = ScratchDir("run_signal");
    PostsScene(dir, 100);
    core::WriteFileAtomic(dir / "big.yaml",
                          core::ReadFile(dir / "posts.yaml") + "planner: {milestones: 1000000}\n");
    const std::string walk = (core::SourceDir() / "scenes" / "walk-jump-walk.yaml").string();
    for (const int sig : {SIGINT, SIGTERM}) {
        // While it reads and analyses the motion clips, before any planning: as soon as its
        // handler is in place (before, a signal ends it as it would any program).
        const fs::path reading = dir / ("reads" + std::to_string(sig));
        ExpectStoppedWithinASecond(RunCliUntil(
                                       {"run", walk, "-o", reading.string(), "--no-render"},
                                       [sig](int pid) { return CatchesSignal(pid, sig); }, sig),
                                   sig);
        EXPECT_FALSE(fs::exists(reading / "metrics.json"));
        ExpectNoTemporaryFiles(reading);
        const fs::path planning = dir / ("plans" + std::to_string(sig));
        ExpectStoppedWithinASecond(RunCliUntil({"run", (dir / "big.yaml").string(), "-o",
                                                planning.string(), "--max-planning-s", "0"},
                                               After(4), sig),
                                   sig);
        EXPECT_FALSE(fs::exists(planning / "plan.json")) << "nothing of the plan written";
        ExpectNoTemporaryFiles(planning);
        const fs::path rendering = dir / ("renders" + std::to_string(sig));
        ExpectStoppedWithinASecond(
            RunCliUntil({"run", walk, "-o", rendering.string(), "--size", "320x180", "--spp", "2"},
                        FramesIn(rendering / "frames", 3), sig),
            sig);
        EXPECT_FALSE(fs::exists(rendering / "video.mp4"));
        EXPECT_FALSE(fs::exists(rendering / "metrics.json")) << "not taken for done";
        ExpectNoTemporaryFiles(rendering);
    }
}

// `render` of a motion written before.
TEST(RenderCli, SigintAndSigtermStopARenderWithinASecond) {
    MOCAPNAV_NEED_SHARED_DATA();
    const fs::path dir = ScratchDir("render_signal");
    const std::string walk = (core::SourceDir() / "scenes" / "walk-jump-walk.yaml").string();
    ASSERT_EQ(
        RunCli({"run", walk, "-o", "motion", "--no-render", "--figures", "none"}, dir).exit_code,
        0);
    for (const int sig : {SIGINT, SIGTERM}) {
        const fs::path out = dir / ("out" + std::to_string(sig));
        ExpectStoppedWithinASecond(
            RunCliUntil({"render", walk, "--motion", (dir / "motion" / "motion.bvh").string(), "-o",
                         out.string(), "--size", "320x180", "--spp", "2", "--video"},
                        FramesIn(out / "frames", 3), sig),
            sig);
        EXPECT_FALSE(fs::exists(out / "video.mp4"));
        EXPECT_FALSE(fs::exists(out / "render.json")) << "not taken for done";
        ExpectNoTemporaryFiles(out);
    }
}

}  // namespace
}  // namespace mocapnav::testing
