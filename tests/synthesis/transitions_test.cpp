#include "synthesis/transitions.h"

#include <gtest/gtest.h>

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
    // The root's horizontal position is never touched.
    for (int f = 0; f < n; ++f)
        EXPECT_EQ(inert[static_cast<size_t>(f)].pose.root_position.x(),
                  plain[static_cast<size_t>(f)].pose.root_position.x());
}

TEST(Transitions, ModesParseByName) {
    TransitionMode m{};
    EXPECT_TRUE(ParseTransitionMode("crossfade", m));
    EXPECT_EQ(m, TransitionMode::kCrossfade);
    EXPECT_FALSE(ParseTransitionMode("morph", m));
}

}  // namespace
}  // namespace mocapnav::synthesis
