// Tolerance files: levels, per-scenario overrides, masks, and strict errors.

#include <fstream>

#include <gtest/gtest.h>

#include "compare/tolerance.h"
#include "core/error.h"
#include "support/test_data.h"

namespace mocapnav::compare {
namespace {

namespace fs = std::filesystem;

fs::path Write(const std::string& name, const std::string& text) {
    const fs::path p = testing::ScratchDir("compare_tolerance_" + name) / "tolerance.yaml";
    std::ofstream(p) << text;
    return p;
}

TEST(Tolerance, LevelsJudgeInTheirDirection) {
    const Level lower{0.1, 0.2}, higher{0.9, 0.8, true};
    EXPECT_STREQ(lower.Judge(0.05), "pass");
    EXPECT_STREQ(lower.Judge(0.15), "warn");
    EXPECT_STREQ(lower.Judge(0.25), "fail");
    EXPECT_STREQ(higher.Judge(0.95), "pass");
    EXPECT_STREQ(higher.Judge(0.85), "warn");
    EXPECT_STREQ(higher.Judge(0.5), "fail");
}

TEST(Tolerance, DefaultsAndPerScenarioOverrides) {
    const ToleranceFile f = LoadTolerances(Write("ok", R"(defaults:
  ssim: {warn: 0.995, fail: 0.99}
  masks: [[0, 0, 10, 4]]
scenarios:
  composite:
    fail_fraction: {fail: 0.02}
)"));
    EXPECT_EQ(f.defaults.ssim.fail, 0.99);
    EXPECT_EQ(f.defaults.masks.size(), 1u);
    const Tolerances c = f.For("composite");
    EXPECT_EQ(c.fail_fraction.fail, 0.02);
    EXPECT_EQ(c.ssim.fail, 0.99) << "the defaults carry into the override";
    EXPECT_EQ(c.masks.size(), 1u);
    EXPECT_EQ(f.For("walk-around").fail_fraction.fail, f.defaults.fail_fraction.fail);
    EXPECT_EQ(f.For("walk-around").ssim.warn, 0.995);
}

TEST(Tolerance, PlatformOverridesApplyOnlyWhereTheyMatch) {
    const ToleranceFile f = LoadTolerances(Write("platform", R"(defaults:
  psnr_db: {warn: 35, fail: 28}
scenarios:
  composite:
    ssim: {warn: 0.98, fail: 0.96}
overrides:
  - isa: avx512
    set: {psnr_db: {warn: 33, fail: 26}}
  - machine: old-runner
    scenarios: [composite]
    set: {ssim: {warn: 0.95, fail: 0.9}}
)"));
    ASSERT_EQ(f.overrides.size(), 2u);
    EXPECT_EQ(f.For("walk-around", {"avx2", "ci"}).psnr_db.fail, 28);
    EXPECT_EQ(f.For("walk-around", {"avx512", "ci"}).psnr_db.fail, 26);
    EXPECT_EQ(f.For("composite", {"avx512", "ci"}).ssim.fail, 0.96) << "scenario level kept";
    EXPECT_EQ(f.For("composite", {"avx2", "old-runner"}).ssim.fail, 0.9);
    EXPECT_EQ(f.For("walk-around", {"avx2", "old-runner"}).ssim.fail, f.defaults.ssim.fail)
        << "that override names one scenario";
    const Tolerances both = f.For("composite", {"avx512", "old-runner"});
    EXPECT_EQ(both.psnr_db.fail, 26);
    EXPECT_EQ(both.ssim.fail, 0.9);
}

TEST(Tolerance, BadFilesNameTheLineAndKey) {
    auto message = [](const std::string& text) {
        try {
            LoadTolerances(Write("bad", text));
        } catch (const core::InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(message("defaults:\n  ssmi: {fail: 0.9}\n").find(":2:3: defaults.ssmi: unknown key"),
              std::string::npos)
        << message("defaults:\n  ssmi: {fail: 0.9}\n");
    EXPECT_NE(
        message("defaults:\n  ssim: {warn: 0.9, fail: 0.95}\n").find("warn must not be below"),
        std::string::npos);
    EXPECT_NE(message("defaults:\n  masks: [[1, 2, 0, 4]]\n").find("with a size"),
              std::string::npos);
    // The fuzzer's find: a side of 1.2e122 was cast to int (undefined behaviour) and passed.
    const std::string huge = message("defaults:\n  masks: [[0, 0, 64, 1.22222e122]]\n");
    EXPECT_NE(huge.find(":2:22: defaults.masks[0][3]: '1.22222e122' is not a whole number from 0 "
                        "to 65536"),
              std::string::npos)
        << huge;
    EXPECT_NE(message("defaults:\n  masks: [[0.5, 0, 64, 64]]\n").find("'0.5'"), std::string::npos);
    EXPECT_NE(message("defaults:\n  pixel_threshold: 3\n").find("expected 0 to 1"),
              std::string::npos);
    EXPECT_NE(message("defaults:\n  noise: {mode: sometimes}\n").find("noise.mode"),
              std::string::npos);
    EXPECT_NE(message("overrides:\n  - set: {ssim: {fail: 0.9}}\n").find("needs an isa"),
              std::string::npos);
    const std::string bad_set = message("overrides:\n  - isa: avx2\n    set: {psnr: 3}\n");
    EXPECT_NE(bad_set.find(":3:11: overrides[0].set.psnr: unknown key"), std::string::npos)
        << bad_set;
}

}  // namespace
}  // namespace mocapnav::compare
