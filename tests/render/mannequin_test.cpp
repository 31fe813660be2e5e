// The mannequin built from a real CMU skeleton: sized by its bones, sides told apart, the
// head on top, the nose pointing where the character walks.

#include <gtest/gtest.h>

#include "mocap/body_parts.h"
#include "mocap/clip_library.h"
#include "mocap/forward_kinematics.h"
#include "render/mannequin.h"
#include "support/test_data.h"

namespace mocapnav::render {
namespace {

TEST(Mannequin, FromTheCmuWalkerReadsAsABodyFacingItsWalk) {
    MOCAPNAV_NEED_SHARED_DATA();
    const mocap::Clip clip = mocap::LoadClipAnywhere(testing::SharedCmuDir() / "02_01.bvh", 0);
    const mocap::BodyPartMap parts = mocap::MapBodyParts(*clip.skeleton, clip.name);
    const Mannequin m(*clip.skeleton, parts, clip.unit_to_m);
    EXPECT_NEAR(m.scale(), 1.0, 0.15);  // a 1.57 m subject has legs of about 0.85 m
    const mocap::JointPositions joints = mocap::ComputeJointPositions(clip);
    DynamicShapes shapes;
    const int f = clip.num_frames() / 2;
    m.Pose(joints.Frame(f), std::nullopt, shapes);
    // Every non-zero bone plus the hip and shoulder fillers; the head and nose spheres.
    EXPECT_EQ(static_cast<int>(shapes.capsules.size()), m.num_bones() + 2);
    ASSERT_EQ(shapes.spheres.size(), 2u);
    // Left limbs blue, right limbs red.
    int left = 0, right = 0;
    for (const Capsule& c : shapes.capsules) {
        left += c.color.z() > c.color.x() + 0.2f ? 1 : 0;
        right += c.color.x() > c.color.z() + 0.2f ? 1 : 0;
    }
    EXPECT_EQ(left, right);
    EXPECT_GE(left, 6);  // thigh, shin, foot, toe, upper arm, forearm at least
    // The head sphere is the highest shape and sits at the head's height.
    const Sphere& head = shapes.spheres[0];
    for (const Capsule& c : shapes.capsules) {
        EXPECT_LT(std::max(c.a.z() + c.radius_a, c.b.z() + c.radius_b),
                  head.center.z() + head.radius);
    }
    EXPECT_NEAR(head.center.z() + head.radius,
                joints.Height(f, parts[mocap::BodyPart::kHead]) + 0.16, 0.06);
    // The nose points along the walk (the root's displacement over the clip).
    const Eigen::Vector3f walk =
        (joints.At(clip.num_frames() - 1, 0) - joints.At(0, 0)).cast<float>().normalized();
    const Eigen::Vector3f nose = (shapes.spheres[1].center - head.center).normalized();
    EXPECT_GT(nose.head<2>().normalized().dot(walk.head<2>().normalized()), 0.8f);
    // Coloured by a behaviour, every capsule takes that hue.
    DynamicShapes jump;
    m.Pose(joints.Frame(f), Rgb(0.8f, 0.1f, 0.1f), jump);
    for (const Capsule& c : jump.capsules) EXPECT_GT(c.color.x(), c.color.z());
}

}  // namespace
}  // namespace mocapnav::render
