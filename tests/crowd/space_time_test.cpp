// Timed paths and the space-time table that keeps characters apart.
#include <gtest/gtest.h>

#include "crowd/space_time_table.h"

namespace mocapnav::crowd {
namespace {

// A straight path from a to b, a point every 5 cm, leaving at `depart` at `speed`.
TimedPath Straight(Eigen::Vector2d a, Eigen::Vector2d b, double depart, double speed = 1.0) {
    TimedPath t;
    const double length = (b - a).norm();
    const int n = static_cast<int>(length / 0.05);
    for (int i = 0; i <= n; ++i) {
        t.points.push_back(a + (b - a) * (i / double(n)));
        t.s_m.push_back(length * i / n);
    }
    t.depart_s = depart;
    t.speed_mps = speed;
    return t;
}

TEST(TimedPath, StandsThenWalksThenStands) {
    const TimedPath t = Straight({0, 0}, {4, 0}, 1.0, 2.0);
    EXPECT_NEAR(t.arrive_s(), 3.0, 1e-9);
    EXPECT_TRUE(t.At(0.5).isApprox(Eigen::Vector2d(0, 0)));
    EXPECT_NEAR(t.At(1.5).x(), 1.0, 1e-9);
    EXPECT_NEAR(t.At(2.26).x(), 2.52, 1e-9);  // between two points
    EXPECT_TRUE(t.At(9).isApprox(Eigen::Vector2d(4, 0)));
}

TEST(SpaceTimeTable, CrossingAtOnceConflictsAndWaitingClears) {
    SpaceTimeTable table(1.0, 0.1);
    table.Reserve(Straight({-5, 0}, {5, 0}, 0));
    TimedPath across = Straight({0, -5}, {0, 5}, 0);
    const auto met = table.FirstConflict(across);
    ASSERT_TRUE(met);
    EXPECT_NEAR(met->y(), 0, 1e-9);  // where the reserved one was
    EXPECT_LT(std::abs(met->x()), 1.2);
    across.depart_s = 2.0;  // it passes the crossing at 7 s, the other left it at 6
    EXPECT_TRUE(table.Clear(across));
    EXPECT_NEAR(table.Closest(across), std::sqrt(2.0), 1e-9);  // at 6 s: (1, 0) and (0, -1)
}

TEST(SpaceTimeTable, ArrivedCharactersStandAtTheirGoalsUnlessTheyLeave) {
    SpaceTimeTable stays(1.0, 0.1), leaves(1.0, 0.1);
    TimedPath first = Straight({-5, 0}, {0, 0}, 0);
    stays.Reserve(first);
    first.leaves = true;
    leaves.Reserve(first);
    const TimedPath later = Straight({0, -5}, {0, 5}, 6);  // reaches (0, 0) at 11 s
    EXPECT_FALSE(stays.Clear(later));
    EXPECT_TRUE(leaves.Clear(later));
    EXPECT_DOUBLE_EQ(stays.last_arrival_s(), 5.0);
}

TEST(SpaceTimeTable, WaitingAtTheStartIsCheckedToo) {
    SpaceTimeTable table(1.0, 0.1);
    table.Reserve(Straight({-5, 0.5}, {5, 0.5}, 0));  // passes x = 0 at 5 s
    // Waiting beside that line until 8 s: met while it waits, though its own path runs away.
    EXPECT_FALSE(table.Clear(Straight({0, 0}, {0, -5}, 8)));
    EXPECT_TRUE(table.Clear(Straight({0, -1}, {0, -5}, 8)));
}

}  // namespace
}  // namespace mocapnav::crowd
