#include "planner/chainmail.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "planner/box_model.h"
#include "planner/box_model_checker.h"
#include "planner/curve_checker.h"
#include "planner/one_obstacle.h"
#include "scene/scene.h"

namespace mocapnav::planner {
namespace {

// ---- validity ------------------------------------------------------------------------

TEST(BoxModelParams, ValidateNamesTheBadField) {
    BoxModelParams p = BoxModelParams::FromStature(1.7);
    p.boxes[2].neutral_m = p.boxes[2].highest_m + 0.1;
    try {
        p.Validate();
        FAIL();
    } catch (const core::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("boxes[2].neutral_m"), std::string::npos) << e.what();
    }
    BoxModelParams q = BoxModelParams::FromStature(1.7);
    q.links[1].stretch_m = -1;
    EXPECT_THROW(q.Validate(), core::InputError);
    EXPECT_THROW(BoxModelParams::FromStature(0.1), core::InputError);
}

TEST(BoxModelParams, BoxesTileTheBodyFromFloorToStature) {
    const BoxModelParams p = BoxModelParams::FromStature(1.57);
    EXPECT_NEAR(p.Bottom(0, p.boxes[0].neutral_m), 0.0, 1e-12);
    EXPECT_NEAR(p.Top(4, p.boxes[4].neutral_m), 1.57, 1e-12);
    for (int i = 0; i + 1 < kNumBoxes; ++i) {
        EXPECT_NEAR(p.Top(i, p.boxes[static_cast<size_t>(i)].neutral_m),
                    p.Bottom(i + 1, p.boxes[static_cast<size_t>(i + 1)].neutral_m), 1e-12);
    }
}

// ---- Chainmail propagation (Eq. 2) ---------------------------------------------------

class Chainmail : public ::testing::Test {
  protected:
    BoxModelParams p = BoxModelParams::FromStature(1.57);
    BoxHeights n = p.Neutral();
    double Move(const BoxHeights& h, int i) const {
        return h[static_cast<size_t>(i)] - n[static_cast<size_t>(i)];
    }
};

TEST_F(Chainmail, SmallMoveIsAbsorbedByTheLink) {
    const double small = 0.5 * p.links[0].compress_from_below_m;
    const ChainmailMove m = DisplaceBox(p, n, 0, small);
    ASSERT_TRUE(m.ok);
    EXPECT_NEAR(Move(m.heights, 0), small, 1e-12);
    for (int i = 1; i < kNumBoxes; ++i)
        EXPECT_EQ(Move(m.heights, i), 0.0) << i;  // local effect only
}

TEST_F(Chainmail, LargeUpwardMovePropagatesPastEachLinkLimit) {
    const double up = 0.3;
    const ChainmailMove m = DisplaceBox(p, n, 0, up);
    ASSERT_TRUE(m.ok);
    double expected = up;
    for (int i = 0; i < kNumBoxes; ++i) {
        EXPECT_NEAR(Move(m.heights, i), expected, 1e-12) << i;
        if (i + 1 < kNumBoxes)
            expected =
                std::max(0.0, expected - p.links[static_cast<size_t>(i)].compress_from_below_m);
    }
    EXPECT_GT(Move(m.heights, 4), 0.0);  // a large move moves the whole chain
}

TEST_F(Chainmail, DownwardMoveFoldsFromAboveWithTheSofterLimits) {
    const double down = -0.5;
    const ChainmailMove m = DisplaceBox(p, n, 4, down);
    ASSERT_TRUE(m.ok);
    double expected = down;
    for (int i = 4; i >= 0; --i) {
        EXPECT_NEAR(Move(m.heights, i), expected, 1e-12) << i;
        if (i > 0)
            expected =
                std::min(0.0, expected + p.links[static_cast<size_t>(i - 1)].compress_from_above_m);
    }
    EXPECT_EQ(Move(m.heights, 0), 0.0);  // the feet stay on the floor
}

TEST_F(Chainmail, StretchPullsNeighboursAlong) {
    // Lowering the spine pulls the head down once the spine-head gap exceeds its stretch.
    const ChainmailMove m = DisplaceBox(p, n, 3, -0.2);
    ASSERT_TRUE(m.ok);
    EXPECT_NEAR(Move(m.heights, 4), -0.2 + p.links[3].stretch_m, 1e-12);
}

TEST_F(Chainmail, FailsAtTheJointLimits) {
    EXPECT_FALSE(DisplaceBox(p, n, 0, p.boxes[0].highest_m - n[0] + 0.01)
                     .ok);  // feet above their jump limit
    EXPECT_FALSE(DisplaceBox(p, n, 4, p.boxes[4].bend_lowest_m - n[4] - 0.01)
                     .ok);                         // head below its bend limit
    EXPECT_FALSE(DisplaceBox(p, n, 0, -0.01).ok);  // feet cannot sink into the floor
    EXPECT_TRUE(DisplaceBox(p, n, 0, p.boxes[0].highest_m - n[0]).ok);
}

// ---- repair against obstacles ---------------------------------------------------------

using testing::OneObstacle;

TEST(ChainmailRepair, LowWallRaisesTheBoxesOverIt) {
    const scene::Scene s = OneObstacle({0, 0, 0.125}, {0.2, 6, 0.25});
    const CollisionWorld world(s);
    const BoxModelParams p = BoxModelParams::FromStature(1.57);
    const BoxModelChecker checker(world, p);
    const RepairResult r = checker.Repair(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0));
    ASSERT_TRUE(r.freed) << r.why;
    EXPECT_TRUE(r.moved);
    EXPECT_GE(p.Bottom(0, r.heights[0]), 0.25 - 1e-9);  // feet box clears the wall top
    for (int i = 0; i < kNumBoxes; ++i)
        EXPECT_GE(r.heights[static_cast<size_t>(i)], p.boxes[static_cast<size_t>(i)].neutral_m);
    EXPECT_TRUE(checker.IsFree(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), r.heights));
}

TEST(ChainmailRepair, HighBeamLowersTheBoxesUnderIt) {
    const scene::Scene s = OneObstacle({0, 0, 1.3}, {0.3, 6, 0.3});  // underside 1.15 m
    const CollisionWorld world(s);
    const BoxModelParams p = BoxModelParams::FromStature(1.57);
    const BoxModelChecker checker(world, p);
    const RepairResult r = checker.Repair(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0));
    ASSERT_TRUE(r.freed) << r.why;
    EXPECT_LE(p.Top(4, r.heights[4]), 1.15 + 1e-9);
    EXPECT_EQ(r.heights[0], p.boxes[0].neutral_m);
}

TEST(ChainmailRepair, SlabTooLowToBendUnderLaysTheModelIntoTheCrawlPosture) {
    const BoxModelParams p = BoxModelParams::FromStature(1.57);
    const Eigen::Vector2d at(0, 0), forward(1, 0);
    // Underside 0.70 m: the deepest bend keeps the head box top at 0.89 m.
    ASSERT_GT(p.Top(4, p.boxes[4].bend_lowest_m), 0.70);
    const scene::Scene slab = OneObstacle({0, 0, 0.8}, {1.6, 6, 0.2});
    const CollisionWorld world(slab);
    const RepairResult r = BoxModelChecker(world, p).Repair(at, forward);
    ASSERT_TRUE(r.freed) << r.why;
    for (int i = 0; i < kNumBoxes; ++i)
        EXPECT_EQ(r.heights[static_cast<size_t>(i)], p.CrawlPosture()[static_cast<size_t>(i)]);
    EXPECT_LE(p.Top(4, r.heights[4]), 0.70);
    // The crawl posture folds the chain further than any push: local paths still accept it.
    EXPECT_TRUE(ChainConsistent(p, r.heights));
    // A beam the bend passes under is still bent under, not crawled.
    const scene::Scene table = OneObstacle({0, 0, 1.1}, {1.2, 6, 0.2});  // underside 1.0 m
    const CollisionWorld table_world(table);
    const RepairResult bend = BoxModelChecker(table_world, p).Repair(at, forward);
    ASSERT_TRUE(bend.freed) << bend.why;
    EXPECT_GT(bend.heights[4], p.boxes[4].bend_lowest_m - 1e-9);
    EXPECT_GT(bend.heights[2], p.boxes[2].crawl_m + 0.2);  // the pelvis stays up
    // Under 0.40 m even the crawl posture's head box (top 0.48 m) collides.
    const scene::Scene low = OneObstacle({0, 0, 0.5}, {1.6, 6, 0.2});
    const CollisionWorld low_world(low);
    const RepairResult none = BoxModelChecker(low_world, p).Repair(at, forward);
    EXPECT_FALSE(none.freed);
    EXPECT_NE(none.why.find("too low to crawl under"), std::string::npos) << none.why;
}

TEST(ChainmailRepair, TallBoxCannotBeFreed) {
    const scene::Scene s = OneObstacle({0, 0, 1.0}, {1, 1, 2});
    const CollisionWorld world(s);
    const BoxModelParams p = BoxModelParams::FromStature(1.57);
    const RepairResult r =
        BoxModelChecker(world, p).Repair(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0));
    EXPECT_FALSE(r.freed);
    EXPECT_FALSE(r.why.empty());
    // Beside it the model is free without moving.
    const RepairResult beside =
        BoxModelChecker(world, p).Repair(Eigen::Vector2d(0, 1.5), Eigen::Vector2d(1, 0));
    EXPECT_TRUE(beside.freed);
    EXPECT_FALSE(beside.moved);
}

}  // namespace
}  // namespace mocapnav::planner

namespace mocapnav::planner {
namespace {
TEST(ChainmailRepair, MeasuredCharacterClearsTheLowWall) {
    const scene::Scene s = OneObstacle({0, 0, 0.125}, {0.2, 6, 0.25});
    const CollisionWorld world(s);
    const BoxModelParams p = BoxModelParams::FromPointHeights({0.12, 0.48, 0.97, 1.21, 1.38}, 1.57);
    const RepairResult r =
        BoxModelChecker(world, p).Repair(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0));
    EXPECT_TRUE(r.freed) << r.why << " " << p.ToString();
}
}  // namespace
}  // namespace mocapnav::planner
