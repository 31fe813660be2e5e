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
