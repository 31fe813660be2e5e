// mocapnav run --no-render: plan -> segment -> classify -> synthesize, through the binary.

#include <gtest/gtest.h>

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

// Whatever else it gets right, a motion through an obstacle is never a success: the run that
// makes one names its frames and exits non-zero, its outputs still written to look at. The
// scene is issue 35's, whose wall the crawl swallowed; should synthesis keep both events, the
// run must then be clean.
TEST(RunCli, AMotionThroughAnObstacleExitsNonZeroAndNamesItsFrames) {
    MOCAPNAV_NEED_SHARED_DATA();
    const fs::path dir = ScratchDir("cli_run_penetrating");
    const CliResult r = RunCli(
        {"run", (core::SourceDir() / "tests" / "app" / "scenes" / "table-then-wall.yaml").string(),
         "-o", "out", "--no-render", "--figures", "none"},
        dir);
    const auto q = nlohmann::json::parse(core::ReadFile(dir / "out" / "synthesis.json"))["quality"];
    const int frames = q["penetrating_frames"].get<int>();
    if (frames == 0) {
        EXPECT_EQ(r.exit_code, 0) << r.output;
        return;
    }
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("penetrating: the motion passes through an obstacle: " +
                            std::to_string(frames) + " frames"),
              std::string::npos)
        << r.output;
    // Every run of frames is named, and together they are the count.
    int in_runs = 0;
    for (const auto& run : q["penetrating_frame_runs"]) {
        const int a = run[0].get<int>(), b = run[1].get<int>();
        ASSERT_LE(a, b);
        in_runs += b - a + 1;
        EXPECT_NE(r.output.find(a == b ? std::to_string(a) : fmt::format("{}-{}", a, b)),
                  std::string::npos)
            << r.output;
    }
    EXPECT_EQ(in_runs, frames);
    EXPECT_TRUE(fs::exists(dir / "out" / "motion.bvh")) << "written, to see where";
}

}  // namespace
}  // namespace mocapnav::testing
