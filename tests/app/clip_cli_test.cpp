// mocapnav clip ...: end to end through the binary.

#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "app/cli_runner.h"
#include "core/atomic_file.h"
#include "support/test_data.h"

namespace mocapnav::testing {
namespace {

TEST(ClipCli, BrokenBvhExitsNonZeroWithFileLineColumn) {
    const auto dir = ScratchDir("cli_broken");
    std::ofstream(dir / "broken.bvh") << "HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 0 zero\n";
    const CliResult r = RunCli({"clip", "info", (dir / "broken.bvh").string(), "--unit-to-m", "1"});
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("broken.bvh:4:13:"), std::string::npos) << r.output;
}

TEST(ClipCli, MissingFileAndUnknownOptionAreErrors) {
    EXPECT_NE(RunCli({"clip", "info", "/nonexistent.bvh"}).exit_code, 0);
    const CliResult r = RunCli({"clip", "heights", "x.bvh", "--no-such-option"});
    EXPECT_NE(r.exit_code, 0);
}

TEST(ClipCli, MissingDataSaysWhatIsMissingAndWhereToGetIt) {
    const CliResult r = RunCli({"clip", "sheet", "--mocap", "/nonexistent/cmu"});
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("/nonexistent/cmu"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("mocap.cs.cmu.edu"), std::string::npos) << r.output;
}

TEST(ClipCli, InfoJsonDescribesASharedClip) {
    MOCAPNAV_NEED_SHARED_DATA();
    const CliResult r = RunCli({"clip", "info", (SharedCmuDir() / "02_01.bvh").string(), "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto j = nlohmann::json::parse(r.output);
    EXPECT_EQ(j["dialect"], "cmu-motionbuilder");
    EXPECT_EQ(j["label"], "walk");
    EXPECT_EQ(j["frames"], 343);  // 344 minus the T-pose
    EXPECT_EQ(j["unit_source"], "manifest");
    EXPECT_NEAR(j["fps"].get<double>(), 120.0, 0.1);
    EXPECT_NEAR(j["mean_ground_speed_mps"].get<double>(), 1.18, 0.15);
}

TEST(ClipCli, HeightsWritesCsvAndFigure) {
    MOCAPNAV_NEED_SHARED_DATA();
    const auto dir = ScratchDir("cli_heights");
    const CliResult r = RunCli({"clip", "heights", (SharedCmuDir() / "02_06.bvh").string(), "-m",
                                "200", "-o", "h.csv", "--plot", "fig5b.png"},
                               dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string csv = core::ReadFile(dir / "h.csv");
    EXPECT_EQ(csv.substr(0, csv.find('\n')),
              "sample,t_norm,feet_m,knees_m,pelvis_m,spine_m,head_m");
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 201);
    EXPECT_EQ(PngSize(dir / "fig5b.png"), std::make_pair(900, 480));
    EXPECT_TRUE(std::filesystem::exists(dir / "fig5b.gp"));
    EXPECT_TRUE(std::filesystem::exists(dir / "fig5b.dat"));
}

}  // namespace
}  // namespace mocapnav::testing
