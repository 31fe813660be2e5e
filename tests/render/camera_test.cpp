// The demo camera: a three-quarter follow that keeps the character in view, does not swing
// with the pelvis, turns with the path, and gives the same camera for a frame however the
// frames are rendered.

#include <gtest/gtest.h>

#include <cmath>

#include "render/camera.h"

namespace mocapnav::render {
namespace {

// A walk along +x at 1.2 m/s whose root sways 5 cm sideways every step, then a 90-degree
// turn to +y.
Framing Walk() {
    Framing f;
    f.fps = 30;
    for (int k = 0; k < 300; ++k) {
        const float t = static_cast<float>(k) / f.fps;
        const float sway = 0.05f * std::sin(2 * 3.14159265f * t);  // one step a second
        f.trajectory.push_back(k < 150 ? Eigen::Vector3f(1.2f * t, sway, 0.95f)
                                       : Eigen::Vector3f(6.0f + sway, 1.2f * (t - 5), 0.95f));
    }
    f.bounds = Eigen::AlignedBox3f(Eigen::Vector3f(-1, -1, 0), Eigen::Vector3f(8, 8, 1.8f));
    return f;
}

TEST(DemoCamera, KeepsTheCharacterInViewFromThreeQuartersBehind) {
    const Framing f = Walk();
    for (int k : {0, 60, 120, 200, 299}) {
        const Camera c = FrameCamera(CameraKind::kDemo, f, 16.0f / 9.0f, k);
        Eigen::Vector2f image;
        ASSERT_TRUE(c.Project(f.trajectory[static_cast<size_t>(k)], image)) << k;
        EXPECT_GT(image.x(), 0.1f) << k;
        EXPECT_LT(image.x(), 0.9f) << k;
        EXPECT_GT(image.y(), 0.1f) << k;
        EXPECT_LT(image.y(), 0.9f) << k;
        EXPECT_GT(c.eye.z(), 1.8f) << "above the character, looking down";
        EXPECT_LT(c.forward.z(), -0.2f);
    }
    // Walking along +x, the camera looks along the travel (from behind), not across it only.
    const Camera c = FrameCamera(CameraKind::kDemo, f, 16.0f / 9.0f, 100);
    EXPECT_GT(c.forward.x(), 0.3f);
    // After the turn to +y it has turned with the path.
    const Camera after = FrameCamera(CameraKind::kDemo, f, 16.0f / 9.0f, 299);
    EXPECT_GT(after.forward.y(), 0.3f);
}

TEST(DemoCamera, GlidesInsteadOfSwingingWithEveryStep) {
    const Framing f = Walk();
    // Over the straight part the root sways 5 cm each way; the camera's heading barely moves
    // and its eye moves smoothly (no frame-to-frame acceleration spikes).
    double max_turn = 0, max_accel = 0;
    Eigen::Vector3f prev = FrameCamera(CameraKind::kDemo, f, 1.5f, 40).eye, prev_step(0, 0, 0);
    for (int k = 41; k < 110; ++k) {
        const Camera a = FrameCamera(CameraKind::kDemo, f, 1.5f, k - 1);
        const Camera b = FrameCamera(CameraKind::kDemo, f, 1.5f, k);
        max_turn = std::max(
            max_turn,
            static_cast<double>(std::acos(std::clamp(a.forward.dot(b.forward), -1.0f, 1.0f))));
        const Eigen::Vector3f step = b.eye - prev;
        if (k > 41) max_accel = std::max(max_accel, static_cast<double>((step - prev_step).norm()));
        prev_step = step;
        prev = b.eye;
    }
    EXPECT_LT(max_turn, 0.002) << "radians a frame while walking straight";
    EXPECT_LT(max_accel, 0.003) << "metres a frame squared";
}

TEST(DemoCamera, AFrameIsTheSameRenderedAloneOrInSequence) {
    const Framing f = Walk();
    const Camera alone = FrameCamera(CameraKind::kDemo, f, 1.5f, 180);
    for (int k = 0; k < 180; ++k) FrameCamera(CameraKind::kDemo, f, 1.5f, k);
    const Camera again = FrameCamera(CameraKind::kDemo, f, 1.5f, 180);
    EXPECT_EQ(alone.eye, again.eye);
    EXPECT_EQ(alone.forward, again.forward);
    CameraKind kind;
    ASSERT_TRUE(ParseCameraKind("demo", kind));
    EXPECT_EQ(kind, CameraKind::kDemo);
}

}  // namespace
}  // namespace mocapnav::render

namespace mocapnav::render {
namespace {

// The on-screen height (share of the image) of a 1.7 m tall body standing at `root`.
float ScreenHeight(const Camera& c, const Eigen::Vector3f& root) {
    Eigen::Vector2f feet, head;
    const Eigen::Vector3f ground(root.x(), root.y(), 0);
    if (!c.Project(ground, feet) || !c.Project(ground + Eigen::Vector3f(0, 0, 1.7f), head))
        return 0;
    return feet.y() - head.y();
}

TEST(DemoCamera, AWalkerFillsMoreThanAThirdOfTheImageHeight) {
    const Framing f = Walk();
    for (int k : {30, 90, 140, 250}) {
        const Camera c = FrameCamera(CameraKind::kDemo, f, 16.0f / 9.0f, k);
        EXPECT_GE(ScreenHeight(c, f.trajectory[static_cast<size_t>(k)]), 0.35f) << k;
    }
}

// A wall across the walk at x = 4 m: the wall is in view before the walker reaches it, the
// walker stays over a third of the image height all along, and the framing never cuts.
TEST(DemoCamera, ShowsTheNextObstacleAndStaysClose) {
    Framing f = Walk();
    for (auto& p : f.trajectory) p.y() = 0;  // straight on along +x, then +y after the turn
    const Eigen::AlignedBox3f wall(Eigen::Vector3f(4.0f, -1.5f, 0),
                                   Eigen::Vector3f(4.2f, 1.5f, 0.5f));
    f.obstacles.push_back(wall);
    const Camera near = FrameCamera(CameraKind::kDemo, f, 16.0f / 9.0f, 70);  // 1.3 s before it
    Eigen::Vector2f corner;
    ASSERT_TRUE(near.Project(wall.center(), corner));
    EXPECT_GT(corner.x(), 0) << "the wall is in view before it is reached";
    EXPECT_LT(corner.x(), 1);
    EXPECT_GT(corner.y(), 0);
    EXPECT_LT(corner.y(), 1);
    // No cut: the framing changes by at most 2% of the image a frame.
    float prev = ScreenHeight(FrameCamera(CameraKind::kDemo, f, 16.0f / 9.0f, 0), f.trajectory[0]);
    for (int k = 1; k < 150; ++k) {
        const float h = ScreenHeight(FrameCamera(CameraKind::kDemo, f, 16.0f / 9.0f, k),
                                     f.trajectory[static_cast<size_t>(k)]);
        EXPECT_LT(std::abs(h - prev), 0.02f) << k;
        EXPECT_GE(h, 0.35f) << k;
        prev = h;
    }
}

// An obstacle the close framing cannot show whole (a post 6 m tall beside the path): the
// camera pulls back until its top is in view.
TEST(DemoCamera, PullsBackWhereTheNextObstacleIsOutOfView) {
    Framing f = Walk();
    for (auto& p : f.trajectory) p.y() = 0;
    const Eigen::Vector3f at = f.trajectory[110];
    const Eigen::AlignedBox3f post(Eigen::Vector3f(at.x() + 0.3f, at.y() - 0.5f, 0),
                                   Eigen::Vector3f(at.x() + 0.5f, at.y() - 0.3f, 6.0f));
    const Camera open = FrameCamera(CameraKind::kDemo, f, 16.0f / 9.0f, 90);
    f.obstacles.push_back(post);
    const Camera near = FrameCamera(CameraKind::kDemo, f, 16.0f / 9.0f, 90);
    EXPECT_LT(ScreenHeight(near, f.trajectory[90]), ScreenHeight(open, f.trajectory[90]))
        << "pulled back to show the post's top";
}

}  // namespace
}  // namespace mocapnav::render
