// Poses on a hand-built skeleton (support/bvh_fixtures.h): channels in and out, interpolation
// and blending. No shared data needed.

#include "anim/pose.h"

#include <gtest/gtest.h>

#include <vector>

#include "mocap/bvh.h"
#include "support/bvh_fixtures.h"

namespace mocapnav::anim {
namespace {

mocap::Clip HandBuiltClip(const testing::FixtureStyle& style) {
    return mocap::ClipFromDocument(
        mocap::ParseBvh(testing::FixtureBvh(testing::FixtureSkeleton("cmu-motionbuilder"), style),
                        "hand-built.bvh"),
        "hand-built", 0.057);
}

double LargestAngle(const Pose& a, const Pose& b) {
    double largest = 0;
    for (size_t j = 0; j < a.rotations.size(); ++j)
        largest = std::max(largest, a.rotations[j].angularDistance(b.rotations[j]));
    return largest;
}

TEST(Pose, ChannelsWrittenBackReadAsTheSamePoseInEveryRotationOrder) {
    for (const char* order : {"ZYX", "XYZ", "YXZ"}) {
        testing::FixtureStyle style;
        style.rotation = order;
        style.frames = 4;
        const mocap::Clip clip = HandBuiltClip(style);
        const mocap::Skeleton& s = *clip.skeleton;
        std::vector<double> row(static_cast<size_t>(clip.num_channels()));
        for (int f = 0; f < clip.num_frames(); ++f) {
            const Pose pose = PoseFromChannels(s, clip.row(f));
            PoseToChannels(s, pose, nullptr, row.data());
            const Pose back = PoseFromChannels(s, row.data());
            EXPECT_LT(LargestAngle(pose, back), 1e-9) << order << " frame " << f;
            EXPECT_LT((pose.root_position - back.root_position).norm(), 1e-12);
        }
    }
}

TEST(Pose, InterpolationAndBlendingMeetTheirEnds) {
    testing::FixtureStyle style;
    style.frames = 4;
    const mocap::Clip clip = HandBuiltClip(style);
    const mocap::Skeleton& s = *clip.skeleton;
    const Pose a = PoseFromChannels(s, clip.row(0)), b = PoseFromChannels(s, clip.row(3));
    ASSERT_GT(LargestAngle(a, b), 0.4);  // knees 30 degrees apart
    EXPECT_LT(LargestAngle(Interpolate(a, b, 0), a), 1e-12);
    EXPECT_LT(LargestAngle(Interpolate(a, b, 1), b), 1e-9);
    // Equal weights blend to the halfway pose; weights need not sum to one.
    const Pose mid = Interpolate(a, b, 0.5);
    const Pose blended = Blend({&a, &b}, {2.0, 2.0});
    EXPECT_LT(LargestAngle(mid, blended), 1e-9);
    EXPECT_LT((mid.root_position - blended.root_position).norm(), 1e-12);
    EXPECT_NEAR(LargestAngle(a, mid), LargestAngle(a, b) / 2, 1e-9);
    // A weight of zero leaves a pose out.
    EXPECT_LT(LargestAngle(Blend({&a, &b}, {1.0, 0.0}), a), 1e-9);
    EXPECT_NEAR(PoseDistance(a, a, 0.057), 0.0, 1e-12);
    EXPECT_GT(PoseDistance(a, b, 0.057), 0.4);
}

}  // namespace
}  // namespace mocapnav::anim
