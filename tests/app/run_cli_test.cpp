// mocapnav run --no-render: plan -> segment -> classify -> synthesize, through the binary.

#include <gtest/gtest.h>

#include <algorithm>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/cli_runner.h"
#include "core/atomic_file.h"
#include "core/build_info.h"
#include "support/test_data.h"

namespace mocapnav::testing {
namespace {
namespace fs = std::filesystem;

TEST(RunCli, WritesTheMotionItsSegmentsAndItsMetrics) {
    MOCAPNAV_NEED_SHARED_DATA();
    const fs::path dir = ScratchDir("cli_run");
    const CliResult r =
        RunCli({"run", (core::SourceDir() / "scenes" / "walk-bend-walk.yaml").string(), "-o", "out",
                "--no-render"},
               dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("walk-bend-walk (paper: walk-bend-walk)"), std::string::npos)
        << r.output;
    const auto motion = nlohmann::json::parse(core::ReadFile(dir / "out" / "motion.json"));
    ASSERT_EQ(motion["segments"].size(), 3u);
    EXPECT_EQ(motion["segments"][1]["label"], "bend");
    EXPECT_FALSE(motion["segments"][1]["clips"].empty());
    const auto metrics = nlohmann::json::parse(core::ReadFile(dir / "out" / "synthesis.json"));
    EXPECT_LE(metrics["quality"]["root_deviation_max_m"].get<double>(), 0.15);
    EXPECT_EQ(metrics["quality"]["penetrating_frames"].get<int>(), 0);
    EXPECT_NE(metrics["data"].get<std::string>().find("CMU"), std::string::npos);
    const std::string bvh = core::ReadFile(dir / "out" / "motion.bvh");
    EXPECT_EQ(bvh.rfind("HIERARCHY\nROOT Hips", 0), 0u);
    EXPECT_NE(bvh.find("Frames: " + std::to_string(motion["frames"].get<int>())),
              std::string::npos);
}

// Two events close together (issue 35's scene, whose wall the crawl once swallowed, so the
// character crawled through it): both are kept, the crawl ends early and the character stands
// up into the jump's run-up, and nothing passes through an obstacle.
TEST(RunCli, TwoEventsCloseTogetherAreBothKeptAndNothingPenetrates) {
    MOCAPNAV_NEED_SHARED_DATA();
    const fs::path dir = ScratchDir("cli_run_close_events");
    const CliResult r = RunCli(
        {"run", (core::SourceDir() / "tests" / "app" / "scenes" / "table-then-wall.yaml").string(),
         "-o", "out", "--no-render", "--figures", "none"},
        dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto motion = nlohmann::json::parse(core::ReadFile(dir / "out" / "motion.json"));
    std::vector<std::string> labels;
    for (const auto& s : motion["segments"]) labels.push_back(s["label"]);
    const auto crawl = std::find(labels.begin(), labels.end(), "crawl");
    ASSERT_NE(crawl, labels.end()) << r.output;
    EXPECT_NE(std::find(crawl, labels.end(), "jump"), labels.end()) << r.output;
    EXPECT_EQ(labels.back(), "walk");
    const auto q = nlohmann::json::parse(core::ReadFile(dir / "out" / "synthesis.json"))["quality"];
    EXPECT_EQ(q["penetrating_frames"].get<int>(), 0);
}

// A low wall 1 m before the goal, past twenty crates (issue 35's scene, which ended in the
// jump, stretched to the goal): the landing still walks out, with frames of its own.
TEST(RunCli, ALandingRightBeforeTheGoalStillWalksOutOfIt) {
    MOCAPNAV_NEED_SHARED_DATA();
    const fs::path dir = ScratchDir("cli_run_landing");
    const CliResult r = RunCli(
        {"run", (core::SourceDir() / "tests" / "app" / "scenes" / "crates-then-wall.yaml").string(),
         "-o", "out", "--no-render", "--figures", "none"},
        dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto segments =
        nlohmann::json::parse(core::ReadFile(dir / "out" / "motion.json"))["segments"];
    ASSERT_GE(segments.size(), 3u);
    const auto& last = segments[segments.size() - 1];
    EXPECT_EQ(segments[segments.size() - 2]["label"], "jump");
    EXPECT_EQ(last["label"], "walk");
    EXPECT_GT(last["frames"][1].get<int>(), last["frames"][0].get<int>());
    const auto q = nlohmann::json::parse(core::ReadFile(dir / "out" / "synthesis.json"))["quality"];
    EXPECT_EQ(q["penetrating_frames"].get<int>(), 0);
}

// The labels of a run's motion, and its synthesis.json.
struct RunOutput {
    CliResult cli;
    std::vector<std::string> labels;
    nlohmann::json motion, synthesis;
};
RunOutput RunTestScene(const std::string& name) {
    const fs::path dir = ScratchDir("cli_run_" + name);
    RunOutput out;
    out.cli =
        RunCli({"run", (core::SourceDir() / "tests" / "app" / "scenes" / (name + ".yaml")).string(),
                "-o", "out", "--no-render", "--figures", "none"},
               dir);
    if (out.cli.exit_code != 0) return out;
    out.motion = nlohmann::json::parse(core::ReadFile(dir / "out" / "motion.json"));
    out.synthesis = nlohmann::json::parse(core::ReadFile(dir / "out" / "synthesis.json"));
    for (const auto& seg : out.motion["segments"]) out.labels.push_back(seg["label"]);
    return out;
}

// A bend right after a crawl (a beam 3.4 m past a low table): the crawl ends a walk before the
// bend, so that the switch from getting up is blended there; the head stays out of the beam.
TEST(RunCli, ABendRightAfterACrawlIsWalkedIntoAndClearsTheBeam) {
    MOCAPNAV_NEED_SHARED_DATA();
    const RunOutput r = RunTestScene("table-then-beam");
    ASSERT_EQ(r.cli.exit_code, 0) << r.cli.output;
    const auto crawl = std::find(r.labels.begin(), r.labels.end(), "crawl");
    ASSERT_NE(crawl, r.labels.end()) << r.cli.output;
    const auto bend = std::find(crawl, r.labels.end(), "bend");
    ASSERT_NE(bend, r.labels.end()) << r.cli.output;
    const auto& notes = r.motion["segments"][bend - r.labels.begin()]["notes"];
    EXPECT_TRUE(std::any_of(notes.begin(), notes.end(), [](const auto& n) {
        return n.template get<std::string>().find("the crawl before ends") != std::string::npos;
    })) << notes.dump();
    EXPECT_EQ(r.synthesis["quality"]["penetrating_frames"].get<int>(), 0);
}

// A jump over a wall turned to the path, right after a crawl: the walk's last step, blended
// into the run-up, swung a toe into the wall; the foot is moved out across its side.
TEST(RunCli, ATakeOffNextToAWallTurnedToThePathKeepsTheFootOutOfIt) {
    MOCAPNAV_NEED_SHARED_DATA();
    const RunOutput r = RunTestScene("table-then-angled-wall");
    ASSERT_EQ(r.cli.exit_code, 0) << r.cli.output;
    const auto crawl = std::find(r.labels.begin(), r.labels.end(), "crawl");
    ASSERT_NE(crawl, r.labels.end()) << r.cli.output;
    EXPECT_NE(std::find(crawl, r.labels.end(), "jump"), r.labels.end()) << r.cli.output;
    EXPECT_GT(r.synthesis["foot_clearance"]["frames_moved"].get<int>(), 0);
    EXPECT_EQ(r.synthesis["quality"]["penetrating_frames"].get<int>(), 0);
}

// A jump with no room to land and walk before the goal: refused with the event and the
// metres missing, and no motion written to be taken for a result.
TEST(RunCli, AJumpWithNoRoomToLandIsRefusedWithWhatIsMissing) {
    MOCAPNAV_NEED_SHARED_DATA();
    const fs::path dir = ScratchDir("cli_run_no_motion");
    const CliResult r = RunCli(
        {"run",
         (core::SourceDir() / "tests" / "app" / "scenes" / "table-then-wall-at-goal.yaml").string(),
         "-o", "out", "--no-render", "--figures", "none"},
        dir);
    EXPECT_NE(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("no_motion"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("the jump (segment"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("m more path than is left before the goal"), std::string::npos)
        << r.output;
    const auto synthesis = nlohmann::json::parse(core::ReadFile(dir / "out" / "synthesis.json"));
    EXPECT_EQ(synthesis["status"], "no_motion");
    ASSERT_EQ(synthesis["conflicts"].size(), 1u);
    EXPECT_EQ(synthesis["conflicts"][0]["before"], "jump");
    EXPECT_GT(synthesis["conflicts"][0]["missing_m"].get<double>(), 0.0);
    EXPECT_FALSE(fs::exists(dir / "out" / "motion.bvh"));
}

}  // namespace
}  // namespace mocapnav::testing
