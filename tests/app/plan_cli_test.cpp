// mocapnav plan: end to end through the binary.

#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "app/cli_runner.h"
#include "core/atomic_file.h"
#include "core/build_info.h"
#include "support/test_data.h"

namespace mocapnav::testing {
namespace {
namespace fs = std::filesystem;

fs::path Scene(const std::string& name) { return core::SourceDir() / "scenes" / (name + ".yaml"); }

TEST(PlanCli, WritesEveryOutputAndReusesASavedRoadmap) {
    const fs::path dir = ScratchDir("cli_plan");
    const CliResult r = RunCli(
        {"plan", Scene("walk-jump-walk").string(), "-o", "out", "--roadmap", "wjw.roadmap"}, dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* f : {"path.csv", "plan.json", "roadmap.vtp", "path.vtp", "fig_top_view.png",
                          "fig_box_heights.png"}) {
        EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
    }
    const auto plan = nlohmann::json::parse(core::ReadFile(dir / "out" / "plan.json"));
    EXPECT_EQ(plan["status"], "solved");
    EXPECT_FALSE(plan["roadmap_loaded"].get<bool>());
    EXPECT_GT(plan["chainmail_repairs"].get<int>(), 0);
    const std::string csv = core::ReadFile(dir / "out" / "path.csv");
    EXPECT_EQ(csv.substr(0, csv.find('\n')), "t_s,x,y,heading_deg,h1,h2,h3,h4,h5,hint");
    EXPECT_NE(csv.find(",jump\n"), std::string::npos);
    EXPECT_EQ(plan["frames"].get<size_t>() + 1,
              static_cast<size_t>(std::count(csv.begin(), csv.end(), '\n')));
    EXPECT_NE(core::ReadFile(dir / "out" / "roadmap.vtp").find("<VTKFile"), std::string::npos);

    const CliResult again = RunCli(
        {"plan", Scene("walk-jump-walk").string(), "-o", "out2", "--roadmap", "wjw.roadmap"}, dir);
    ASSERT_EQ(again.exit_code, 0) << again.output;
    const auto plan2 = nlohmann::json::parse(core::ReadFile(dir / "out2" / "plan.json"));
    EXPECT_TRUE(plan2["roadmap_loaded"].get<bool>());
    EXPECT_EQ(plan2["sampler_attempts"],
              plan["sampler_attempts"]);  // the learning stats travel with the file
    EXPECT_EQ(core::ReadFile(dir / "out2" / "path.csv"), csv);
}

TEST(PlanCli, UnreachableGoalExitsNonZeroWithItsStatus) {
    const fs::path dir = ScratchDir("cli_plan_walled");
    core::WriteFileAtomic(dir / "walled.yaml", R"(name: walled
floor: {min: [-5, -3], max: [5, 3]}
start: {x: -4, y: 0}
goal: {x: 3, y: 0}
obstacles:
  - box: {center: [3, 1, 1], size: [2.2, 0.2, 2]}
  - box: {center: [3, -1, 1], size: [2.2, 0.2, 2]}
  - box: {center: [2, 0, 1], size: [0.2, 2.2, 2]}
  - box: {center: [4, 0, 1], size: [0.2, 2.2, 2]}
)");
    const CliResult r = RunCli({"plan", "walled.yaml", "-o", "out"}, dir);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("no_connection"), std::string::npos) << r.output;
    EXPECT_EQ(nlohmann::json::parse(core::ReadFile(dir / "out" / "plan.json"))["status"],
              "no_connection");
}

TEST(PlanCli, BadSceneAndBadOptionsAreErrors) {
    const fs::path dir = ScratchDir("cli_plan_bad");
    core::WriteFileAtomic(dir / "bad.yaml",
                          "start: {x: 0, y: 0}\ngoal: {x: 1, y: 0}\nobstacle: []\n");
    const CliResult r = RunCli({"plan", "bad.yaml"}, dir);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("bad.yaml:3:1: obstacle: unknown key"), std::string::npos) << r.output;
    EXPECT_NE(RunCli({"plan", Scene("composite").string(), "--planner", "astar"}, dir).exit_code,
              0);
}

}  // namespace
}  // namespace mocapnav::testing
