// mocapnav compare's noise-aware mode end to end: renders that differ only in their render
// seed (the plan is the same) pass against each other's noise and fail an exact comparison;
// a moved obstacle and a changed colour fail even against the noise.

#include <fstream>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/cli_runner.h"
#include "app/wall_scene.h"
#include "core/atomic_file.h"
#include "support/test_data.h"

namespace mocapnav::testing {
namespace {
namespace fs = std::filesystem;

std::string Scene(const std::string& center, const std::string& color) {
    return WallScene(center, color, "render: {size: [128, 72], spp: 4}");
}

nlohmann::json Json(const fs::path& p) { return ReadJson(p); }

class CompareNoiseCli : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        if (SharedCmuDir().empty()) return;
        dir_ = new fs::path(ScratchDir("cli_compare_noise"));
        const fs::path& d = *dir_;
        std::ofstream(d / "wall.yaml") << Scene("[0, 0, 0.125]", "");
        std::ofstream(d / "moved.yaml") << Scene("[0.1, 0, 0.125]", "");
        std::ofstream(d / "blue.yaml") << Scene("[0, 0, 0.125]", "[0.2, 0.35, 0.8]");
        std::ofstream(d / "exact.yaml") << "defaults:\n  pixel_threshold: 0\n"
                                           "  fail_fraction: {warn: 0, fail: 0}\n"
                                           "  noise: {mode: 'off'}\n";
        const auto run = [&](const char* scene, const char* out, std::vector<std::string> extra) {
            std::vector<std::string> args = {"run",          scene, "-o",       out, "--variance",
                                             "--frame-step", "4",   "--strobe", "0", "--no-video"};
            args.insert(args.end(), extra.begin(), extra.end());
            const CliResult r = RunCli(args, d);
            ASSERT_EQ(r.exit_code, 0) << r.output;
        };
        run("wall.yaml", "seed1", {});
        run("wall.yaml", "seed2", {"--render-seed", "12345"});
        run("moved.yaml", "moved", {"--render-seed", "12345"});
        run("blue.yaml", "blue", {"--render-seed", "12345"});
    }
    static void TearDownTestSuite() { delete dir_; }
    void SetUp() override {
        MOCAPNAV_NEED_SHARED_DATA();
        ASSERT_NE(dir_, nullptr);
    }
    CliResult Compare(const std::string& a, const std::string& b, const std::string& out,
                      std::vector<std::string> extra = {}) {
        std::vector<std::string> args = {"compare", a, b, "-o", out};
        args.insert(args.end(), extra.begin(), extra.end());
        return RunCli(args, *dir_);
    }
    static fs::path* dir_;
};
fs::path* CompareNoiseCli::dir_ = nullptr;

TEST_F(CompareNoiseCli, TheRendererWritesAStandardErrorImageOfEveryFrame) {
    const fs::path frames = *dir_ / "seed1" / "frames";
    int pngs = 0;
    for (const auto& e : fs::directory_iterator(frames)) {
        if (e.path().extension() != ".png") continue;
        ++pngs;
        EXPECT_TRUE(fs::exists(frames / "variance" / (e.path().stem().string() + ".exr")))
            << e.path();
    }
    EXPECT_GT(pngs, 3);
    // Every 4th frame only: frame_00000, frame_00004, ...
    EXPECT_TRUE(fs::exists(frames / "frame_00004.png"));
    EXPECT_FALSE(fs::exists(frames / "frame_00001.png"));
}

TEST_F(CompareNoiseCli, ARenderSeedChangeFailsAnExactComparisonAndPassesTheNoiseAwareOne) {
    CliResult r = Compare("seed1", "seed2", "exact", {"--tolerance", "exact.yaml"});
    EXPECT_EQ(r.exit_code, 1) << r.output;
    r = Compare("seed1", "seed2", "noisy");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const auto j = Json(*dir_ / "noisy" / "compare.json");
    EXPECT_EQ(j["status"], "pass") << r.output;
    const auto& frames = j["scenarios"][0]["frames"];
    ASSERT_FALSE(frames.empty());
    for (const auto& f : frames) {
        ASSERT_TRUE(f.contains("noise")) << f.dump();
        EXPECT_GT(f["noise"]["critical_t"].get<double>(), 3.0);
        // The seeds differ: the pixels do too, only not beyond their noise.
        EXPECT_GT(f["fail_fraction"].get<double>() + f["noise"]["max_t"].get<double>(), 0);
    }
}

TEST_F(CompareNoiseCli, AMovedObstacleAndAChangedColourFailAgainstTheNoise) {
    for (const char* variant : {"moved", "blue"}) {
        const std::string out = std::string("n_") + variant;
        const CliResult r = Compare("seed1", variant, out);
        EXPECT_EQ(r.exit_code, 1) << variant << "\n" << r.output;
        const auto j = Json(*dir_ / out / "compare.json");
        bool pixels_failed = false;
        for (const auto& c : j["scenarios"][0]["checks"])
            if (c["name"] == "frames.noise_significant_fraction")
                pixels_failed = c["status"] == "fail";
        EXPECT_TRUE(pixels_failed) << variant << ": the pixels alone fail\n" << r.output;
    }
}

TEST_F(CompareNoiseCli, NoiseModeOnNeedsTheStandardErrorImages) {
    const fs::path& d = *dir_;
    fs::copy(d / "seed2", d / "novar", fs::copy_options::recursive);
    fs::remove_all(d / "novar" / "frames" / "variance");
    std::ofstream(d / "on.yaml") << "defaults:\n  noise: {mode: 'on'}\n";
    const CliResult r = Compare("seed1", "novar", "n_novar", {"--tolerance", "on.yaml"});
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("novar/frames/variance/frame_"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("--variance"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace mocapnav::testing
