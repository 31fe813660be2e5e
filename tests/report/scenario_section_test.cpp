// A scenario's section of the report: the quality table's targets are synthesis.json's, as
// metrics.json carries them, not the report's own.

#include "report/scenario_section.h"

#include <gtest/gtest.h>

#include "support/test_data.h"

namespace mocapnav::report {
namespace {

using nlohmann::json;

ScenarioRecord WithQuality(const json& targets) {
    ScenarioRecord r;
    r.dir = testing::ScratchDir("scenario_section");
    r.metrics = {{"name", "walk-jump-walk"},
                 {"status", "ok"},
                 {"quality",
                  {{"root_deviation_max_m", 0.049},
                   {"penetrating_frames", 0},
                   {"foot_skating_mps", 0.0118},
                   {"transition_speed_jump_rad_per_s", 0.5},
                   {"pelvis_step_max_m", 0.0036}}},
                 {"comparisons", {{"foot_skating_reduction", 0.79}}}};
    if (!targets.is_null()) r.metrics["targets"] = targets;
    return r;
}

TEST(ScenarioSection, TheQualityTargetsAreTheMetricsOwn) {
    const json targets = {{"root_deviation_max_m", 0.25}, {"penetrating_frames", 2},
                          {"foot_skating_mps", 0.07},     {"foot_skating_reduction", 0.4},
                          {"pelvis_step_max_m", 0.004},   {"transition_speed_jump_rad_per_s", 2.5}};
    const ScenarioRecord r = WithQuality(targets);
    const std::string h = ScenarioSection(r, r.dir);
    for (const char* cell : {"<td>&le; 0.25 m</td>", "<td>2</td>", "<td>&le; 0.07 m/s</td>",
                             "<td>&ge; 40%</td>", "<td>&le; 4 mm</td>", "<td>&le; 2.5 rad/s</td>"})
        EXPECT_NE(h.find(cell), std::string::npos) << cell << " in\n" << h;
    EXPECT_EQ(h.find("0.15 m"), std::string::npos);
}

TEST(ScenarioSection, MetricsWithoutTargetsShowNone) {
    const ScenarioRecord r = WithQuality(json());
    const std::string h = ScenarioSection(r, r.dir);
    EXPECT_NE(h.find("<td class=n>0.049 m</td><td>&ndash;</td>"), std::string::npos) << h;
    EXPECT_EQ(h.find("&le;"), std::string::npos);
}

}  // namespace
}  // namespace mocapnav::report
