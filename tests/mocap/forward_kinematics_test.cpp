#include "mocap/forward_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mocap/bvh.h"

namespace mocapnav::mocap {
namespace {

// A three-joint chain along +Y (file axes): root at the origin, a at +1, b at +2 (End Site).
Clip Chain(const std::string& root_rotation_channels, double r0, double r1, double r2, double a_z) {
    const std::string text =
        "HIERARCHY\nROOT root\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition " +
        root_rotation_channels +
        "\n JOINT a\n {\n  OFFSET 0 1 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  End Site\n  "
        "{\n   OFFSET 0 1 0\n"
        "  }\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.01\n" +
        "1 2 3 " + std::to_string(r0) + " " + std::to_string(r1) + " " + std::to_string(r2) + " " +
        std::to_string(a_z) + " 0 0\n";
    return ClipFromDocument(ParseBvh(text, "chain.bvh"), "chain", 0.5);
}

TEST(ForwardKinematics, HandComputedThreeJointChain) {
    // Root: translate (1,2,3) file units, rotate 90 deg about file Z; joint a rotates 90 deg
    // about Z again. File positions: root (1,2,3); a = root + Rz90*(0,1,0) = (0,2,3);
    // tip = a + Rz90*Rz90*(0,1,0) = (0,1,3). Scene: scale 0.5 and (x,y,z) -> (x,-z,y).
    const Clip clip = Chain("Zrotation Yrotation Xrotation", 90, 0, 0, 90);
    const JointPositions p = ComputeJointPositions(clip);
    ASSERT_EQ(p.num_joints(), 3);
    EXPECT_TRUE(p.At(0, 0).isApprox(Eigen::Vector3d(0.5, -1.5, 1.0), 1e-12))
        << p.At(0, 0).transpose();
    EXPECT_TRUE(p.At(0, 1).isApprox(Eigen::Vector3d(0.0, -1.5, 1.0), 1e-12))
        << p.At(0, 1).transpose();
    EXPECT_TRUE(p.At(0, 2).isApprox(Eigen::Vector3d(0.0, -1.5, 0.5), 1e-12))
        << p.At(0, 2).transpose();
}

TEST(ForwardKinematics, RotationChannelsApplyInFileOrder) {
    // Rx(90) * Rz(90) differs from Rz(90) * Rx(90): the order on the CHANNELS line decides.
    const Clip zx = Chain("Zrotation Xrotation Yrotation", 90, 90, 0, 0);  // Rz(90)*Rx(90)*Ry(0)
    const Clip xz = Chain("Xrotation Zrotation Yrotation", 90, 90, 0, 0);  // Rx(90)*Rz(90)*Ry(0)
    const Eigen::Vector3d a_zx = ComputeJointPositions(zx).At(0, 1),
                          a_xz = ComputeJointPositions(xz).At(0, 1);
    // File offsets (0,1,0): Rz90*Rx90*(0,1,0) = Rz90*(0,0,1) = (0,0,1); Rx90*Rz90*(0,1,0) =
    // Rx90*(-1,0,0) = (-1,0,0).
    const Eigen::Vector3d root(0.5, -1.5, 1.0);
    EXPECT_TRUE((a_zx - root).isApprox(0.5 * Eigen::Vector3d(0, -1, 0), 1e-12))
        << (a_zx - root).transpose();
    EXPECT_TRUE((a_xz - root).isApprox(0.5 * Eigen::Vector3d(-1, 0, 0), 1e-12))
        << (a_xz - root).transpose();
}

}  // namespace
}  // namespace mocapnav::mocap
