#include "synthesis/passes/transitions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace mocapnav::synthesis {
namespace {

// Two pieces: a joint turning steadily about X, then one about Y from another angle.
std::vector<SynthFrame> TwoPieces(int n, int boundary) {
    std::vector<SynthFrame> frames(static_cast<size_t>(n));
    for (int f = 0; f < n; ++f) {
        Pose p;
        p.rotations.assign(3, Eigen::Quaterniond::Identity());
        const double t = f / 30.0;
        p.rotations[1] =
            f < boundary
                ? Eigen::Quaterniond(Eigen::AngleAxisd(0.8 * t, Eigen::Vector3d::UnitX()))
                : Eigen::Quaterniond(Eigen::AngleAxisd(1.2 - 0.5 * t, Eigen::Vector3d::UnitY()));
        p.root_position = Eigen::Vector3d(t, f < boundary ? 1.0 : 1.3, 0);
        frames[static_cast<size_t>(f)].pose = p;
    }
    return frames;
}

TEST(Transitions, InertializationRemovesTheJumpThatACutHas) {
    const int n = 60, b = 30;
    auto cut = TwoPieces(n, b), fade = TwoPieces(n, b), inert = TwoPieces(n, b);
    ApplyTransitions(cut, {b}, TransitionMode::kCut, 0.4, 30);
    ApplyTransitions(fade, {b}, TransitionMode::kCrossfade, 0.4, 30);
    ApplyTransitions(inert, {b}, TransitionMode::kInertialization, 0.4, 30);
    const double j_cut = LargestAngularSpeedJump(cut, {b}, 30);
    const double j_fade = LargestAngularSpeedJump(fade, {b}, 30);
    const double j_inert = LargestAngularSpeedJump(inert, {b}, 30);
    EXPECT_GT(j_cut, 20.0);    // a 1.2 rad step in one frame
    EXPECT_LT(j_inert, 0.05);  // pose and velocity carried through the switch
    EXPECT_LT(j_inert, j_fade);
    // Inertialization ends on the new motion exactly, and its root height is continuous.
    const auto plain = TwoPieces(n, b);
    for (int f = b + 12; f < n; ++f) {
        EXPECT_LT(inert[static_cast<size_t>(f)].pose.rotations[1].angularDistance(
                      plain[static_cast<size_t>(f)].pose.rotations[1]),
                  1e-9);
    }
    EXPECT_NEAR(inert[b].pose.root_position.y(), 1.0, 1e-9);
    // The root's ground speed is the same in both pieces, so its horizontal position stays.
    for (int f = 0; f < n; ++f)
        EXPECT_NEAR(inert[static_cast<size_t>(f)].pose.root_position.x(),
                    plain[static_cast<size_t>(f)].pose.root_position.x(), 1e-12);
}

// A walk at 1.2 m/s along X that ends at x = 3.6 m, then a piece standing there (`stop`), or
// the reverse (a piece standing at 0 that walks off).
std::vector<SynthFrame> WalkAndStand(int n, int boundary, bool stop) {
    std::vector<SynthFrame> frames(static_cast<size_t>(n));
    for (int f = 0; f < n; ++f) {
        Pose p;
        p.rotations.assign(2, Eigen::Quaterniond::Identity());
        const bool walking = stop ? f < boundary : f >= boundary;
        const double x = walking ? 1.2 * (f - boundary) / 30.0 : 0.0;
        p.root_position = Eigen::Vector3d(3.6 + x, 1.0, 0);
        frames[static_cast<size_t>(f)].pose = p;
    }
    return frames;
}

// The largest change of the root's ground speed from one frame to the next, m/s.
double LargestSpeedChange(const std::vector<SynthFrame>& frames) {
    double worst = 0;
    for (size_t f = 2; f < frames.size(); ++f) {
        const double v1 = (frames[f].pose.root_position - frames[f - 1].pose.root_position).x();
        const double v0 = (frames[f - 1].pose.root_position - frames[f - 2].pose.root_position).x();
        worst = std::max(worst, std::abs(v1 - v0) * 30);
    }
    return worst;
}

TEST(Transitions, TheRootSlowsIntoAStopAndSpeedsUpOutOfOne) {
    const int n = 60, b = 30;
    for (bool stop : {true, false}) {
        const auto plain = WalkAndStand(n, b, stop);
        auto cut = plain, inert = plain;
        ApplyTransitions(cut, {b}, TransitionMode::kCut, 0.4, 30);
        ApplyTransitions(inert, {b}, TransitionMode::kInertialization, 0.4, 30);
        EXPECT_GT(LargestSpeedChange(cut), 1.1);  // 1.2 m/s gone in a frame
        EXPECT_LT(LargestSpeedChange(inert), 0.4) << (stop ? "stopping" : "starting");
        // The faster side takes the change: the standing piece stays where it stands, so a
        // stop never overshoots into what is ahead of it (the obstacle a jump faces).
        for (int f = 0; f < n; ++f) {
            const bool standing = stop ? f >= b : f < b;
            const auto& got = inert[static_cast<size_t>(f)].pose.root_position;
            const auto& was = plain[static_cast<size_t>(f)].pose.root_position;
            if (standing) {
                EXPECT_EQ(got.x(), was.x()) << f;
            }
            if (stop) {
                EXPECT_LE(got.x(), 3.6 + 1e-9) << f;
            }
        }
        // Beyond the ground speed's blend (twice the 12 frames), both are as they were.
        for (int f : {0, b - 25, b + 24, n - 1}) {
            EXPECT_NEAR(inert[static_cast<size_t>(f)].pose.root_position.x(),
                        plain[static_cast<size_t>(f)].pose.root_position.x(), 1e-9);
        }
    }
}

TEST(Transitions, ModesParseByName) {
    TransitionMode m{};
    EXPECT_TRUE(ParseTransitionMode("crossfade", m));
    EXPECT_EQ(m, TransitionMode::kCrossfade);
    EXPECT_FALSE(ParseTransitionMode("morph", m));
}

}  // namespace
}  // namespace mocapnav::synthesis
