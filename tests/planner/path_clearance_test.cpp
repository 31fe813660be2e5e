// The planner benchmark's clearance: how far every box of the model could grow and stay clear.

#include <gtest/gtest.h>

#include <algorithm>

#include "planner/one_obstacle.h"
#include "planner/path_clearance.h"
#include "scene/scene.h"

namespace mocapnav::planner {
namespace {

using testing::OneObstacle;

PathSample At(double x, double y, const BoxHeights& h) {
    PathSample s;
    s.position = {x, y};
    s.heading_rad = 0;  // along +x
    s.heights = h;
    return s;
}

TEST(PathClearance, BesideATallBoxIsTheSidewaysGap) {
    // A 2 m tall box over y in [-0.1, 0.1]; the path runs along x at y = 0.6.
    const scene::Scene s = OneObstacle({0, 0, 1}, {1, 0.2, 2});
    const CollisionWorld world(s);
    const BoxModelParams p = BoxModelParams::FromStature(1.57);
    const BoxModelChecker checker(world, p);
    std::vector<PathSample> path;
    for (double x = -1.5; x <= 1.5; x += 0.1) path.push_back(At(x, 0.6, p.Neutral()));
    double widest = 0;
    for (const BoxParams& b : p.boxes) widest = std::max(widest, b.half_width_m);
    EXPECT_NEAR(PathClearance(checker, path), 0.5 - widest, 0.0015);
    // Farther than the cap: the cap.
    for (auto& sample : path) sample.position.y() = 3;
    EXPECT_DOUBLE_EQ(PathClearance(checker, path, 0.5), 0.5);
}

TEST(PathClearance, OverALowWallIsTheVerticalGap) {
    const scene::Scene s = OneObstacle({0, 0, 0.125}, {0.2, 6, 0.25});
    const CollisionWorld world(s);
    const BoxModelParams p = BoxModelParams::FromStature(1.57);
    const BoxModelChecker checker(world, p);
    const RepairResult r = checker.Repair(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0));
    ASSERT_TRUE(r.freed) << r.why;
    // Chainmail stops where the boxes just clear the wall: no clearance to spare.
    EXPECT_LT(PathClearance(checker, {At(0, 0, r.heights)}), 0.0015);
    BoxHeights raised = r.heights;
    for (double& h : raised) h += 0.03;
    EXPECT_NEAR(PathClearance(checker, {At(0, 0, raised)}), 0.03, 0.0015);
    // Neutral heights stand in the wall.
    EXPECT_EQ(PathClearance(checker, {At(0, 0, p.Neutral())}), 0.0);
}

}  // namespace
}  // namespace mocapnav::planner
