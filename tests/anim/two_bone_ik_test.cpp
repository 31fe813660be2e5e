// Two-bone IK on a hand-built skeleton (the fixture humanoid of support/bvh_fixtures.h, its
// knees bent 10 degrees a frame): no shared data needed.

#include "anim/two_bone_ik.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mocap/bvh.h"
#include "support/bvh_fixtures.h"

namespace mocapnav::anim {
namespace {

// CMU-sized file units: a 0.84 m leg of 14.7 units.
constexpr double kUnitToM = 0.057;

struct HandBuilt {
    mocap::Clip clip;
    CharacterRig rig;
};

const HandBuilt& Humanoid() {
    static const HandBuilt h = [] {
        testing::FixtureStyle style;
        style.frames = 5;
        HandBuilt x;
        x.clip = mocap::ClipFromDocument(
            mocap::ParseBvh(
                testing::FixtureBvh(testing::FixtureSkeleton("cmu-motionbuilder"), style),
                "hand-built.bvh"),
            "hand-built", kUnitToM);
        x.rig = MakeRig(x.clip, "hand-built.bvh");
        return x;
    }();
    return h;
}

Pose FramePose(int frame) {
    const HandBuilt& h = Humanoid();
    return PoseFromChannels(*h.rig.skeleton, h.clip.row(frame));
}

// Where a leg's knee is, across the hip-to-ankle line, along +Z (the fixture faces +Z), metres.
double KneeFront(const CharacterRig& rig, const Pose& pose, int side) {
    Eigen::Matrix3Xd p;
    PoseJointPositions(*rig.skeleton, pose, p);
    const auto i = static_cast<size_t>(side);
    const Eigen::Vector3d axis = (p.col(rig.ankle[i]) - p.col(rig.hip[i])).normalized();
    const Eigen::Vector3d u = p.col(rig.knee[i]) - p.col(rig.hip[i]);
    return (u - axis * axis.dot(u)).z() * rig.unit_to_m;
}

TEST(TwoBoneIk, TheAnkleReachesAReachableTargetAndTheFootKeepsItsOrientation) {
    const CharacterRig& rig = Humanoid().rig;
    for (int frame : {1, 2, 4}) {
        for (int side = 0; side < 2; ++side) {
            Pose pose = FramePose(frame);
            Eigen::Matrix3Xd p;
            std::vector<Eigen::Quaterniond> world;
            PoseJointPositions(*rig.skeleton, pose, p);
            PoseJointRotations(*rig.skeleton, pose, world);
            const int ankle = rig.ankle[static_cast<size_t>(side)];
            const Eigen::Vector3d hip = p.col(rig.hip[static_cast<size_t>(side)]);
            const Eigen::Vector3d target = p.col(ankle) + 0.06 * (hip - p.col(ankle)) +
                                           Eigen::Vector3d(0.02, 0, -0.03) / rig.unit_to_m;
            const Eigen::Quaterniond foot = world[static_cast<size_t>(ankle)];
            SolveLegIk(rig, pose, side, target, 1.0);
            PoseJointPositions(*rig.skeleton, pose, p);
            PoseJointRotations(*rig.skeleton, pose, world);
            EXPECT_LT((p.col(ankle) - target).norm() * rig.unit_to_m, 1e-3)
                << "frame " << frame << " side " << side;
            EXPECT_LT(world[static_cast<size_t>(ankle)].angularDistance(foot), 1e-6);
        }
    }
}

// A knee bent past straight the wrong way is bent to the body's front by the leg IK: bent on
// as the pose had it, it would go further back.
TEST(TwoBoneIk, AKneePastStraightIsBentToTheFront) {
    const CharacterRig& rig = Humanoid().rig;
    const mocap::Skeleton& s = *rig.skeleton;
    for (int side = 0; side < 2; ++side) {
        const int hip = rig.hip[static_cast<size_t>(side)],
                  knee = rig.knee[static_cast<size_t>(side)],
                  ankle = rig.ankle[static_cast<size_t>(side)];
        Pose pose = FramePose(2);
        const double front_before = KneeFront(rig, pose, side);
        ASSERT_NE(front_before, 0.0);
        // Mirrored through straight: as far past it as it was bent.
        Eigen::Matrix3Xd p;
        std::vector<Eigen::Quaterniond> world;
        PoseJointPositions(s, pose, p);
        PoseJointRotations(s, pose, world);
        const Eigen::Vector3d u = p.col(knee) - p.col(hip), v = p.col(ankle) - p.col(knee);
        const double bent = std::acos(u.normalized().dot(v.normalized()));
        pose.rotations[static_cast<size_t>(knee)] =
            world[static_cast<size_t>(hip)].inverse() *
            Eigen::Quaterniond(Eigen::AngleAxisd(-2 * bent, u.cross(v).normalized())) *
            world[static_cast<size_t>(knee)];
        const double front_mirrored = KneeFront(rig, pose, side);
        ASSERT_LT(front_mirrored * front_before, 0.0);
        PoseJointPositions(s, pose, p);
        const Eigen::Vector3d target = p.col(ankle) + 0.05 * (p.col(hip) - p.col(ankle));
        SolveLegIk(rig, pose, side, target, 1.0);
        EXPECT_GT(KneeFront(rig, pose, side), 0.02) << "side " << side;
        PoseJointPositions(s, pose, p);
        EXPECT_LT((p.col(ankle) - target).norm() * rig.unit_to_m, 1e-3);
    }
}

// Out of reach, the chain points at the target and stops short of straight (the soft end of
// the reach), so the middle joint never pops.
TEST(TwoBoneIk, AnOutOfReachTargetIsPointedAtWithTheChainNotQuiteStraight) {
    const CharacterRig& rig = Humanoid().rig;
    const mocap::Skeleton& s = *rig.skeleton;
    Pose pose = FramePose(3);
    Eigen::Matrix3Xd p;
    PoseJointPositions(s, pose, p);
    const std::array<int, 3> chain = {rig.hip[0], rig.knee[0], rig.ankle[0]};
    const Eigen::Vector3d H = p.col(chain[0]);
    const double reach = (p.col(chain[1]) - H).norm() + (p.col(chain[2]) - p.col(chain[1])).norm();
    const Eigen::Vector3d direction = Eigen::Vector3d(0.3, -1, 0.4).normalized();
    SolveTwoBoneIk(s, pose, chain, H + 2 * reach * direction, 1.0);
    PoseJointPositions(s, pose, p);
    const Eigen::Vector3d end = p.col(chain[2]) - H;
    EXPECT_GT(end.normalized().dot(direction), 1 - 1e-9);
    EXPECT_LT(end.norm(), reach);
    EXPECT_GT(end.norm(), (1 - 0.03) * reach);
}

// Weight 0 leaves the pose as it was; weight 1/2 lands between it and the full solution.
TEST(TwoBoneIk, TheWeightBlendsTheSolutionWithThePose) {
    const CharacterRig& rig = Humanoid().rig;
    const mocap::Skeleton& s = *rig.skeleton;
    const Pose original = FramePose(2);
    Eigen::Matrix3Xd p;
    PoseJointPositions(s, original, p);
    const Eigen::Vector3d target =
        p.col(rig.ankle[1]) + Eigen::Vector3d(0.05, 0.1, 0.08) / rig.unit_to_m;
    auto solved = [&](double weight) {
        Pose pose = original;
        SolveLegIk(rig, pose, 1, target, weight);
        Eigen::Matrix3Xd q;
        PoseJointPositions(s, pose, q);
        return Eigen::Vector3d(q.col(rig.ankle[1]));
    };
    EXPECT_LT((solved(0) - p.col(rig.ankle[1])).norm(), 1e-12);
    const Eigen::Vector3d full = solved(1), half = solved(0.5);
    EXPECT_LT((full - target).norm() * rig.unit_to_m, 1e-3);
    const double to_start = (half - p.col(rig.ankle[1])).norm(), to_full = (half - full).norm();
    EXPECT_GT(to_start, 0.2 * (full - p.col(rig.ankle[1])).norm());
    EXPECT_GT(to_full, 0.2 * (full - p.col(rig.ankle[1])).norm());
}

}  // namespace
}  // namespace mocapnav::anim
