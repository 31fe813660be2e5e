// Generated scene families: every file is a valid scene, the same seed gives the same files,
// and each expectation follows from the geometry by the box model's limits.

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "scene/scene.h"
#include "scenegen/scene_families.h"
#include "support/test_data.h"

namespace mocapnav::scenegen {
namespace {

const planner::BoxModelParams& Box() {
    static const planner::BoxModelParams b = planner::BoxModelParams::FromStature(1.57);
    return b;
}

// One obstacle across the 6 m wide floor at x = 0 (or a shorter one), start and goal at -4, 4.
SceneSpec With(std::vector<BoxSpec> obstacles) {
    SceneSpec s;
    s.obstacles = std::move(obstacles);
    DeriveExpectation(Box(), s);
    return s;
}
BoxSpec Across(double bottom, double height, double depth = 0.3, double width = 7) {
    return {{0, 0, bottom + 0.5 * height}, {depth, width, height}, 0};
}

using Labels = std::vector<std::string>;

TEST(DeriveExpectation, HeightsAndClearancesDecideTheBehaviour) {
    EXPECT_EQ(With({Across(0, 0.25)}).expected_behaviours, Labels({"walk", "jump", "walk"}));
    EXPECT_EQ(With({Across(1.15, 0.3)}).expected_behaviours, Labels({"walk", "bend", "walk"}));
    EXPECT_EQ(With({Across(0.70, 0.2, 1.6)}).expected_behaviours,
              Labels({"walk", "crawl", "walk"}));
    EXPECT_EQ(With({Across(1.8, 0.3)}).expected_behaviours, Labels({"walk"}));  // above the head
    // Not across the whole floor: walked around, whatever its height.
    EXPECT_EQ(With({Across(0, 2.0, 1.0, 3.0)}).expected_behaviours, Labels({"walk"}));
    // Several: in the order met.
    SceneSpec s;
    s.floor_min = {-9, -3};
    s.floor_max = {9, 3};
    s.start = {-8, 0, 0};
    s.goal = {8, 0, 0};
    s.obstacles = {Across(1.15, 0.3), Across(0, 0.2)};
    s.obstacles[0].center.x() = 3;
    s.obstacles[1].center.x() = -3;
    DeriveExpectation(Box(), s);
    EXPECT_EQ(s.expected_behaviours, Labels({"walk", "jump", "walk", "bend", "walk"}));
}

TEST(DeriveExpectation, RefusalsFromTheGeometry) {
    // Too low to crawl under, too high to jump: no way across.
    const SceneSpec low = With({Across(0.3, 0.2, 1.6)});
    EXPECT_EQ(low.expected_status, core::ScenarioStatus::kNoConnection);
    EXPECT_TRUE(low.expected_behaviours.empty());
    EXPECT_EQ(With({Across(0, 1.0)}).expected_status,
              core::ScenarioStatus::kNoConnection);  // a tall wall
    SceneSpec inside;
    inside.obstacles = {{{-4, 0, 1}, {1, 1, 2}, 0}};
    DeriveExpectation(Box(), inside);
    EXPECT_EQ(inside.expected_status, core::ScenarioStatus::kStartBlocked);
}

TEST(SceneFamilies, EveryFamilyWritesValidScenesReproducibly) {
    for (const std::string& family : FamilyNames()) {
        const auto scenes = GenerateFamily(family, 6, 11, Box());
        ASSERT_EQ(scenes.size(), 6u) << family;
        const auto dir = testing::ScratchDir("scenegen_" + family);
        WriteFamily(scenes, family, dir);
        for (const SceneSpec& s : scenes) {
            const scene::Scene loaded = scene::LoadScene(dir / (s.name + ".yaml"));
            EXPECT_EQ(loaded.expected_behaviours, s.expected_behaviours) << s.name;
            EXPECT_EQ(loaded.expected_status, s.expected_status) << s.name;
            EXPECT_EQ(loaded.obstacles.size(), s.obstacles.size()) << s.name;
            EXPECT_TRUE(!s.expected_behaviours.empty() || s.expected_status.has_value()) << s.name;
        }
        EXPECT_TRUE(std::filesystem::exists(dir / "batch.yaml"));
        // Same seed, same scenes; another seed, others.
        const auto again = GenerateFamily(family, 6, 11, Box());
        const auto other = GenerateFamily(family, 6, 12, Box());
        for (size_t i = 0; i < scenes.size(); ++i) EXPECT_EQ(ToYaml(scenes[i]), ToYaml(again[i]));
        EXPECT_NE(ToYaml(scenes[1]), ToYaml(other[1])) << family;
    }
    // Each family expects what it is made of.
    for (const SceneSpec& s : GenerateFamily("walls", 5, 3, Box()))
        EXPECT_EQ(s.expected_behaviours, Labels({"walk", "jump", "walk"})) << ToYaml(s);
    for (const SceneSpec& s : GenerateFamily("slabs", 5, 3, Box()))
        EXPECT_EQ(s.expected_behaviours, Labels({"walk", "crawl", "walk"})) << ToYaml(s);
    for (const SceneSpec& s : GenerateFamily("mazes", 5, 3, Box()))
        EXPECT_EQ(s.expected_behaviours, Labels({"walk"})) << ToYaml(s);
    for (const SceneSpec& s : GenerateFamily("refused", 4, 3, Box()))
        EXPECT_TRUE(s.expected_status.has_value());
}

// Where a box's footprint crosses the line across the floor at y: [from, to] along x (empty,
// from > to, where it does not), from its corners.
std::pair<double, double> CrossingAt(const BoxSpec& b, double y) {
    const double t = b.yaw_deg * M_PI / 180, c = std::cos(t), sn = std::sin(t);
    std::vector<Eigen::Vector2d> corners;  // around the footprint
    for (const auto& [u, v] : {std::pair{-0.5, -0.5}, {-0.5, 0.5}, {0.5, 0.5}, {0.5, -0.5}})
        corners.push_back(b.center.head<2>() +
                          Eigen::Vector2d(c * u * b.size.x() - sn * v * b.size.y(),
                                          sn * u * b.size.x() + c * v * b.size.y()));
    double from = 1e300, to = -1e300;
    for (size_t k = 0; k < 4; ++k) {
        const Eigen::Vector2d a = corners[k], e = corners[(k + 1) % 4];
        if ((a.y() - y) * (e.y() - y) > 0 || a.y() == e.y()) continue;
        const double x = a.x() + (e.x() - a.x()) * (y - a.y()) / (e.y() - a.y());
        from = std::min(from, x);
        to = std::max(to, x);
    }
    return {from, to};
}

// Spacing: neighbours stand 1.5 to 5 m of floor apart where they come closest, along any line
// across the room (walls turned up to 20 degrees once stood 1 m apart at the room's side).
TEST(SceneFamilies, SpacingLeavesItsFloorBetweenNeighboursWhereverAcross) {
    for (const SceneSpec& s : GenerateFamily("spacing", 40, 9, Box())) {
        ASSERT_GE(s.obstacles.size(), 2u) << s.name;
        for (size_t k = 1; k < s.obstacles.size(); ++k) {
            double closest = 1e300;
            for (int i = 0; i <= 60; ++i) {
                const double y = s.floor_min.y() + (s.floor_max.y() - s.floor_min.y()) * i / 60.0;
                const auto before = CrossingAt(s.obstacles[k - 1], y),
                           next = CrossingAt(s.obstacles[k], y);
                ASSERT_LE(before.first, before.second) << s.name << " does not cross at " << y;
                closest = std::min(closest, next.first - before.second);
            }
            EXPECT_GE(closest, 1.5 - 1e-6) << ToYaml(s);
            EXPECT_LE(closest, 5.0 + 1e-6) << ToYaml(s);
        }
    }
}

TEST(SceneFamilies, UnknownFamiliesAndBadExpectationsAreClearErrors) {
    EXPECT_THROW(GenerateFamily("forest", 3, 1, Box()), core::InputError);
    EXPECT_THROW(GenerateFamily("walls", 0, 1, Box()), core::InputError);
    const auto dir = testing::ScratchDir("scenegen_bad");
    SceneSpec s = GenerateFamily("walls", 1, 1, Box())[0];
    std::string yaml = ToYaml(s);
    yaml = yaml.substr(0, yaml.find("expected:")) + "expected: {status: exploded}\n";
    core::WriteFileAtomic(dir / "bad.yaml", yaml);
    try {
        scene::LoadScene(dir / "bad.yaml");
        FAIL() << "accepted an unknown status";
    } catch (const core::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("bad.yaml:"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("start_blocked"), std::string::npos) << e.what();
    }
}

TEST(SceneFamilies, CrowdScenesHoldTheirCharactersApartAndReproduce) {
    const auto scenes = GenerateFamily("crowd", 2, 5, Box(), 40);
    const auto dir = testing::ScratchDir("scenegen_crowd");
    WriteFamily(scenes, "crowd", dir);
    for (const SceneSpec& s : scenes) {
        // Loading checks that no start or goal stands in an obstacle or in another character.
        const scene::Scene loaded = scene::LoadScene(dir / (s.name + ".yaml"));
        ASSERT_EQ(loaded.characters.size(), 40u);
        EXPECT_TRUE(loaded.arrivals_leave);
        EXPECT_EQ(loaded.planner.milestones.value_or(0), 2000);
        for (const scene::CharacterSpec& c : loaded.characters) {
            // From one side to the other: at least 16 m, and inside the 30 x 30 m floor.
            EXPECT_GT(std::hypot(c.goal.x - c.start.x, c.goal.y - c.start.y), 16) << c.name;
            EXPECT_LT(std::max(std::abs(c.start.x), std::abs(c.start.y)), 15) << c.name;
        }
    }
    EXPECT_EQ(ToYaml(scenes[1]), ToYaml(GenerateFamily("crowd", 2, 5, Box(), 40)[1]));
    EXPECT_NE(ToYaml(scenes[1]), ToYaml(GenerateFamily("crowd", 2, 6, Box(), 40)[1]));
}

}  // namespace
}  // namespace mocapnav::scenegen
