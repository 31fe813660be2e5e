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
    const Tolerances& c = f.For("composite");
    EXPECT_EQ(c.fail_fraction.fail, 0.02);
    EXPECT_EQ(c.ssim.fail, 0.99) << "the defaults carry into the override";
    EXPECT_EQ(c.masks.size(), 1u);
    EXPECT_EQ(&f.For("walk-around"), &f.defaults);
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
    EXPECT_NE(message("defaults:\n  pixel_threshold: 3\n").find("expected 0 to 1"),
              std::string::npos);
}

}  // namespace
}  // namespace mocapnav::compare
