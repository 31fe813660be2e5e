#include "synthesis/passes/pelvis_smoothing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "synthesis/quality_metrics.h"

namespace mocapnav::synthesis {
namespace {

// A walk at 1.3 m/s with a 3 cm bob at 2 Hz (30 fps, metres), both feet down, and the hips
// dropping `drop_m` in one frame at `jolt`, as a captured crouch does.
std::vector<SynthFrame> WalkWithAJolt(int n, int jolt, double drop_m) {
    std::vector<SynthFrame> frames(static_cast<size_t>(n));
    for (int f = 0; f < n; ++f) {
        const double t = f / 30.0;
        SynthFrame& s = frames[static_cast<size_t>(f)];
        s.pose.root_position = Eigen::Vector3d(
            1.3 * t, 0.95 + 0.015 * std::sin(4 * M_PI * t) - (f >= jolt ? drop_m : 0), 0);
        s.contact = {1.0, 1.0};
    }
    return frames;
}

double MaxStep(const std::vector<SynthFrame>& frames, double unit_to_m = 1.0) {
    const std::vector<double> s = PelvisSteps(frames, unit_to_m);
    return *std::max_element(s.begin(), s.end());
}

TEST(PelvisSmoothing, AOneFrameDropIsSmoothedUnderTheThresholdAndNothingFarFromItMoves) {
    const int n = 90, jolt = 45;
    const std::vector<SynthFrame> original = WalkWithAJolt(n, jolt, 0.012);
    std::vector<SynthFrame> frames = original;
    ASSERT_GT(MaxStep(frames), 0.008);  // the drop scores as a step
    const int changed = SmoothPelvisJolts(frames, 1.0, 0.004);
    EXPECT_LE(MaxStep(frames), 0.004);
    EXPECT_GT(changed, 0);
    EXPECT_LT(changed, 16);
    for (int f = 0; f < n; ++f) {
        const double moved = (frames[static_cast<size_t>(f)].pose.root_position -
                              original[static_cast<size_t>(f)].pose.root_position)
                                 .norm();
        EXPECT_LE(moved, 0.012) << "frame " << f;  // never more than the drop itself
        if (std::abs(f - jolt) > 10) {
            EXPECT_EQ(moved, 0.0) << "frame " << f;
        }
    }
    // The drop is kept: the hips end as low as they went.
    EXPECT_NEAR(frames.back().pose.root_position.y(), original.back().pose.root_position.y(),
                1e-12);
}

TEST(PelvisSmoothing, ASmoothWalkIsLeftAloneAndAFlightKeepsItsImpact) {
    std::vector<SynthFrame> walk = WalkWithAJolt(90, 1000, 0);
    const std::vector<SynthFrame> original = walk;
    EXPECT_EQ(SmoothPelvisJolts(walk, 1.0, 0.004), 0);
    // A landing: both feet up over frames 40-50, the hips dropping at the touch-down.
    std::vector<SynthFrame> jump = WalkWithAJolt(90, 51, 0.02);
    for (int f = 40; f <= 50; ++f) jump[static_cast<size_t>(f)].contact = {0.0, 0.0};
    const std::vector<SynthFrame> before = jump;
    EXPECT_EQ(SmoothPelvisJolts(jump, 1.0, 0.004), 0);
    for (size_t f = 0; f < jump.size(); ++f)
        EXPECT_EQ(jump[f].pose.root_position, before[f].pose.root_position);
}

TEST(PelvisSmoothing, TheThresholdIsInMetresWhateverTheFileUnit) {
    // The same 12 mm drop in centimetres: over 4 mm in metres, so smoothed.
    std::vector<SynthFrame> cm = WalkWithAJolt(90, 45, 0.012);
    for (SynthFrame& f : cm) f.pose.root_position *= 100.0;
    EXPECT_GT(SmoothPelvisJolts(cm, 0.01, 0.004), 0);
    EXPECT_LE(MaxStep(cm, 0.01), 0.004);
}

}  // namespace
}  // namespace mocapnav::synthesis
