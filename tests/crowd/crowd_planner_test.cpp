// Many characters planned together on one roadmap: small scenes whose answer is known.
#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/build_info.h"
#include "crowd/crowd_planner.h"
#include "scenegen/steerbench_import.h"
#include "support/test_data.h"

namespace mocapnav::crowd {
namespace {

const planner::BoxModelParams& Params() {
    static const planner::BoxModelParams p =
        planner::BoxModelParams::FromPointHeights({0.12, 0.48, 0.97, 1.21, 1.38}, 1.57);
    return p;
}

scene::Scene Scene(const std::string& name, const std::string& yaml) {
    const auto dir = testing::ScratchDir("crowd_" + name);
    core::WriteFileAtomic(dir / "scene.yaml", yaml);
    return scene::LoadScene(dir / "scene.yaml");
}

CrowdPlan Plan(const scene::Scene& s) {
    planner::PlannerSettings ps;
    ps.seed = s.seed;
    if (s.planner.milestones) ps.milestones = *s.planner.milestones;
    planner::Planner planner(s, Params(), ps);
    planner.Learn();
    return PlanCrowd(planner, s);
}

// The smallest centre distance between two plans, every 1/30 s, while both are on the floor
// (`leave`: until each arrives).
double Closest(const AgentPlan& a, const AgentPlan& b, bool leave = false) {
    const auto at = [](const AgentPlan& p, double t) {
        const auto& s = p.plan.samples;
        const double k = std::clamp((t - p.depart_s) * 30.0, 0.0, double(s.size() - 1));
        return s[static_cast<size_t>(k)].position;
    };
    double best = 1e9;
    const double end =
        leave ? std::min(a.arrive_s, b.arrive_s) : std::max(a.arrive_s, b.arrive_s) + 1;
    for (double t = 0; t < end; t += 1 / 30.0) best = std::min(best, (at(a, t) - at(b, t)).norm());
    return best;
}

const char* kOncoming = R"(name: oncoming
floor: {min: [-6, -3], max: [6, 3]}
characters:
  - {name: a, start: {x: -5, y: 0}, goal: {x: 5, y: 0}}
  - {name: b, start: {x: 5, y: 0.1, heading_deg: 180}, goal: {x: -5, y: 0.1, heading_deg: 180}}
obstacles:
  - box: {center: [0, 2.2, 1], size: [1, 1, 2]}
)";

TEST(CrowdPlanner, OncomingCharactersPassEachOther) {
    const CrowdPlan p = Plan(Scene("oncoming", kOncoming));
    ASSERT_EQ(p.solved(), 2) << p.agents[1].reason;
    // Each stands at the other's goal until it leaves: one of them went first, and passed
    // the other beside the line rather than through it.
    const double closest = Closest(p.agents[0], p.agents[1]);
    EXPECT_GE(closest, CrowdSettings{}.spacing_m - 0.05);
    EXPECT_NEAR(p.min_centre_distance_m, closest, 0.1);
    const double longest =
        std::max(p.agents[0].plan.samples.back().s_m, p.agents[1].plan.samples.back().s_m);
    EXPECT_GT(longest, 10.05);  // someone stepped aside
    EXPECT_LT(longest, 1.3 * 10);
}

const char* kCrossing = R"(name: crossing
floor: {min: [-6, -6], max: [6, 6]}
characters:
  - {name: east, start: {x: -5, y: 0}, goal: {x: 5, y: 0}}
  - {name: north, start: {x: 0, y: -5, heading_deg: 90}, goal: {x: 0, y: 5, heading_deg: 90}}
arrivals: leave
seed: 3
)";

TEST(CrowdPlanner, CrossingCharactersKeepTheSpacing) {
    const CrowdPlan p = Plan(Scene("crossing", kCrossing));
    ASSERT_EQ(p.solved(), 2);
    EXPECT_GE(Closest(p.agents[0], p.agents[1]), CrowdSettings{}.spacing_m - 0.05);
    // Both on straight lines through the same point at the same speed: one waits, slows or
    // steps aside (the spacing above), and neither takes more than a few seconds longer than
    // alone.
    for (const AgentPlan& a : p.agents) {
        EXPECT_LE(a.plan.samples.back().s_m, 1.3 * a.straight_m) << a.name;
        EXPECT_LE(a.arrive_s, 10 / 1.2 + 4) << a.name;
    }
}

TEST(CrowdPlanner, AWalledInCharacterFailsAloneWithItsReason) {
    const std::string yaml = std::string(kCrossing) + R"(obstacles:
  - box: {center: [5, 1.2, 1], size: [2.6, 0.2, 2]}
  - box: {center: [5, -1.2, 1], size: [2.6, 0.2, 2]}
  - box: {center: [3.8, 0, 1], size: [0.2, 2.6, 2]}
  - box: {center: [6.2, 0, 1], size: [0.2, 2.6, 2]}
)";
    const CrowdPlan p = Plan(Scene("walled", yaml));
    EXPECT_EQ(p.agents[0].status, AgentStatus::kNoRoute) << p.agents[0].reason;
    EXPECT_FALSE(p.agents[0].reason.empty());
    EXPECT_TRUE(p.agents[1].solved());
}

TEST(CrowdPlanner, TheSamePlanEveryTime) {
    const scene::Scene s = Scene("same", kOncoming);
    const CrowdPlan a = Plan(s), b = Plan(s);
    for (size_t i = 0; i < a.agents.size(); ++i) {
        EXPECT_EQ(a.agents[i].depart_s, b.agents[i].depart_s);
        EXPECT_EQ(a.agents[i].speed_mps, b.agents[i].speed_mps);
        ASSERT_EQ(a.agents[i].plan.samples.size(), b.agents[i].plan.samples.size());
        EXPECT_EQ(a.agents[i].plan.samples.back().position,
                  b.agents[i].plan.samples.back().position);
    }
}

// The SteerBench-style fixtures (tests/fixtures/steerbench): every character reaches its goal
// keeping the spacing from every other, on a path at most 1.3x the straight line.
TEST(CrowdPlanner, SteerBenchCasesAreSolvedApartAndShort) {
    for (const char* name :
         {"oncoming-obstacle", "crossing", "doorway-two-way", "4-way-confusion-obstacle"}) {
        const auto xml =
            core::SourceDir() / "tests" / "fixtures" / "steerbench" / (std::string(name) + ".xml");
        const scene::Scene scene = Scene(name, scenegen::ToYaml(scenegen::ImportSteerBench(xml)));
        const CrowdPlan p = Plan(scene);
        EXPECT_EQ(p.solved(), static_cast<int>(p.agents.size())) << name;
        EXPECT_GE(p.min_centre_distance_m, CrowdSettings{}.spacing_m) << name;
        for (const AgentPlan& a : p.agents) {
            if (!a.solved()) continue;
            EXPECT_LE(a.plan.samples.back().s_m, 1.3 * a.straight_m) << name << " " << a.name;
            EXPECT_NEAR(a.speed_mps, 1.3, 0.4)
                << name << " " << a.name;  // its desired speed, or a share
        }
        for (size_t i = 0; i < p.agents.size(); ++i)
            for (size_t j = i + 1; j < p.agents.size(); ++j)
                EXPECT_GE(Closest(p.agents[i], p.agents[j], scene.arrivals_leave),
                          CrowdSettings{}.spacing_m - 0.05)
                    << name << ": " << p.agents[i].name << ", " << p.agents[j].name;
    }
}

}  // namespace
}  // namespace mocapnav::crowd
