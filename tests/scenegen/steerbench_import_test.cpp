// SteerBench test cases (our own fixtures in SteerSuite's format) read into scenes.
#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/build_info.h"
#include "core/error.h"
#include "scene/scene.h"
#include "scenegen/steerbench_import.h"
#include "support/test_data.h"

namespace mocapnav::scenegen {
namespace {

std::filesystem::path Fixture(const std::string& name) {
    return core::SourceDir() / "tests" / "fixtures" / "steerbench" / (name + ".xml");
}

TEST(SteerBenchImport, AgentsAndObstaclesComeOverYUpToZUp) {
    const SceneSpec s = ImportSteerBench(Fixture("oncoming-obstacle"));
    EXPECT_EQ(s.name, "oncoming-obstacle");
    ASSERT_EQ(s.agents.size(), 2u);
    EXPECT_EQ(s.agents[0].name, "A");
    // SteerSuite's (x, y, z) is the scene's (x, -z, y).
    EXPECT_TRUE(s.agents[0].start.head<2>().isApprox(Eigen::Vector2d(-8, -0.1)));
    EXPECT_TRUE(s.agents[0].goal.head<2>().isApprox(Eigen::Vector2d(8, -0.1)));
    EXPECT_NEAR(std::abs(s.agents[1].start.z()), 180, 1e-9);  // facing -x
    EXPECT_DOUBLE_EQ(s.agents[0].speed_mps, 1.3);
    ASSERT_EQ(s.obstacles.size(), 1u);
    EXPECT_TRUE(s.obstacles[0].center.isApprox(Eigen::Vector3d(0, 0, 0.5)));
    EXPECT_TRUE(s.obstacles[0].size.isApprox(Eigen::Vector3d(1, 1, 1)));
    EXPECT_TRUE(s.arrivals_leave);
    // The floor reaches 3 m beyond what it holds.
    EXPECT_TRUE(s.floor_min.isApprox(Eigen::Vector2d(-11, -3.5)));
    // Scaled: twice the units, twice the metres.
    const SceneSpec big = ImportSteerBench(Fixture("oncoming-obstacle"), {2.0, 1, 1.2});
    EXPECT_TRUE(big.agents[0].start.head<2>().isApprox(Eigen::Vector2d(-16, -0.2)));
}

TEST(SteerBenchImport, RegionsAreSeededAndTheSceneReadsBack) {
    const SceneSpec a = ImportSteerBench(Fixture("hallway-two-way-200"));
    ASSERT_EQ(a.agents.size(), 200u);
    const SceneSpec same = ImportSteerBench(Fixture("hallway-two-way-200"));
    const SceneSpec other = ImportSteerBench(Fixture("hallway-two-way-200"), {1.0, 2, 1.2});
    EXPECT_EQ(ToYaml(a), ToYaml(same));
    EXPECT_NE(ToYaml(a), ToYaml(other));
    for (size_t i = 0; i < 100; ++i) {  // the first region: its bounds, and the far end's target
        EXPECT_GE(a.agents[i].start.x(), -40);
        EXPECT_LE(a.agents[i].start.x(), -10);
        EXPECT_LE(std::abs(a.agents[i].start.y()), 4.4);
        EXPECT_DOUBLE_EQ(a.agents[i].goal.x(), 40);
    }
    const auto dir = testing::ScratchDir("steerbench_hallway");
    core::WriteFileAtomic(dir / "scene.yaml", ToYaml(a));
    const scene::Scene loaded = scene::LoadScene(dir / "scene.yaml");
    EXPECT_EQ(loaded.characters.size(), 200u);  // sharing goals: they leave there
    EXPECT_TRUE(loaded.arrivals_leave);
}

void ExpectError(const std::string& xml, int line, const std::string& phrase) {
    const auto dir = testing::ScratchDir("steerbench_bad");
    core::WriteFileAtomic(dir / "case.xml", xml);
    try {
        ImportSteerBench(dir / "case.xml");
        ADD_FAILURE() << "accepted: " << xml;
    } catch (const core::InputError& e) {
        EXPECT_EQ(e.where().line, line) << e.what();
        EXPECT_NE(std::string(e.what()).find(phrase), std::string::npos) << e.what();
        EXPECT_NE(e.where().file.find("case.xml"), std::string::npos);
    }
}

TEST(SteerBenchImport, WhatItCannotReadIsAnErrorWithItsLine) {
    const std::string agent =
        "  <agent><initialConditions><position><x>0</x><y>0</y><z>0</z></position>"
        "</initialConditions>\n  <goalSequence><seekStaticTarget><targetLocation><x>4</x><y>0</y>"
        "<z>0</z></targetLocation></seekStaticTarget></goalSequence></agent>\n";
    ExpectError("<SteerBenchTestCase>\n" + agent + "  <teleporter/>\n</SteerBenchTestCase>\n", 4,
                "<teleporter> in <SteerBenchTestCase>: unknown element");
    std::string bad = agent;
    bad.replace(bad.find("<x>4</x>"), 8, "<x>far</x>");
    ExpectError("<SteerBenchTestCase>\n" + bad + "</SteerBenchTestCase>\n", 3,
                "<x>: expected a number");
    ExpectError("<SteerBenchTestCase>\n</SteerBenchTestCase>\n", 1, "has no agent");
    ExpectError("<SteerBenchTestCase>\n  <agent>\n</SteerBenchTestCase>\n", 2,
                "not a readable XML");
}

}  // namespace
}  // namespace mocapnav::scenegen
