// mocapnav run --no-render: plan -> segment -> classify -> synthesize, through the binary.

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace mocapnav::testing
