#include "anim/two_bone_ik.h"

#include <algorithm>
#include <cmath>

namespace mocapnav::anim {

namespace {

// Where joint j is with every rotation the identity (file units).
Eigen::Vector3d BindPosition(const mocap::Skeleton& s, int j) {
    Eigen::Vector3d at = Eigen::Vector3d::Zero();
    for (; j >= 0; j = s.parent(j)) at += s.offset(j);
    return at;
}

}  // namespace

void SolveLegIk(const CharacterRig& rig, Pose& pose, int side, const Eigen::Vector3d& target,
                double weight, const Eigen::Quaterniond* foot_world, double softness) {
    const mocap::Skeleton& s = *rig.skeleton;
    const auto i = static_cast<size_t>(side);
    // The knee bends to the body's front: the hips' line crossed with up, turned the way the
    // toes point in the bind pose. Bent as the pose had it, a knee just past straight (a heel
    // strike) would bend further back, then flip forward in a frame.
    const Eigen::Vector3d up = Eigen::Vector3d::UnitY();
    auto front_of = [&](const Eigen::Vector3d& across) { return across.cross(up); };
    const Eigen::Vector3d bind_toe = BindPosition(s, rig.toe[i]) - BindPosition(s, rig.ankle[i]);
    const Eigen::Vector3d bind_across = BindPosition(s, rig.hip[0]) - BindPosition(s, rig.hip[1]);
    const double sign = front_of(bind_across).dot(bind_toe) < 0 ? -1.0 : 1.0;
    // The hips' line turned with the pelvis (the root's rotation), not by forward kinematics:
    // this runs per foot and frame, and the side needs only to be clear.
    const Eigen::Vector3d front = sign * front_of(pose.rotations[0] * bind_across);
    SolveTwoBoneIk(s, pose, {rig.hip[i], rig.knee[i], rig.ankle[i]}, target, weight, foot_world,
                   softness, &front);
}

namespace {

// A chain bent past straight the wrong way (the middle joint on the other side of the
// root-to-end line from `bend_toward`) is first bent as far the right way (the middle joint's
// rotation mirrored through straight), so that the solve bends it on. Only where that side is
// clear: along the chain (lying, the legs out behind) it is not. Returns whether it flipped.
bool FlipToTheBendSide(const std::array<int, 3>& chain, const Eigen::Vector3d& bend_toward,
                       const Eigen::Matrix3Xd& p, const std::vector<Eigen::Quaterniond>& world,
                       Pose& pose) {
    const int hip = chain[0], knee = chain[1], ankle = chain[2];
    const Eigen::Vector3d u = p.col(knee) - p.col(hip), v = p.col(ankle) - p.col(knee);
    const Eigen::Vector3d axis = (u + v).normalized();
    const Eigen::Vector3d side = u - axis * axis.dot(u);
    const Eigen::Vector3d n = u.cross(v);
    const Eigen::Vector3d want = bend_toward - axis * axis.dot(bend_toward);
    if (!(want.norm() > 0.5 * bend_toward.norm() && side.dot(want) < 0 && n.norm() > 1e-9))
        return false;
    const double bent = std::acos(std::clamp(u.normalized().dot(v.normalized()), -1.0, 1.0));
    const Eigen::Quaterniond mirror(Eigen::AngleAxisd(-2 * bent, n.normalized()));
    pose.rotations[static_cast<size_t>(knee)] =
        (world[static_cast<size_t>(hip)].inverse() * mirror * world[static_cast<size_t>(knee)])
            .normalized();
    return true;
}

// The middle joint's bend that brings the end to distance `d` from the root: about the
// chain plane's normal (a straight chain: the root's hinge axis, its x), whichever way round
// reaches the wanted interior angle.
Eigen::Quaterniond BendForReach(const Eigen::Vector3d& H, const Eigen::Vector3d& K,
                                const Eigen::Vector3d& A, const Eigen::Quaterniond& root_world,
                                double l1, double l2, double d) {
    Eigen::Vector3d n = (K - H).cross(A - K);
    if (n.norm() < 1e-9) n = root_world * Eigen::Vector3d::UnitX();  // straight: hinge axis
    n.normalize();
    const double interior_now =
        std::acos(std::clamp((H - K).normalized().dot((A - K).normalized()), -1.0, 1.0));
    const double interior_want =
        std::acos(std::clamp((l1 * l1 + l2 * l2 - d * d) / (2 * l1 * l2), -1.0, 1.0));
    Eigen::Quaterniond bend(Eigen::AngleAxisd(interior_now - interior_want, n));
    if (std::abs(std::acos(std::clamp((H - K).normalized().dot((bend * (A - K)).normalized()), -1.0,
                                      1.0)) -
                 interior_want) > 1e-6) {
        bend = Eigen::Quaterniond(Eigen::AngleAxisd(interior_want - interior_now, n));
    }
    return bend;
}

}  // namespace

void SolveTwoBoneIk(const mocap::Skeleton& s, Pose& pose, const std::array<int, 3>& chain,
                    const Eigen::Vector3d& target, double weight,
                    const Eigen::Quaterniond* end_world, double softness,
                    const Eigen::Vector3d* bend_toward) {
    if (weight <= 0) return;
    const int hip = chain[0], knee = chain[1], ankle = chain[2];
    std::vector<Eigen::Quaterniond> world;
    Eigen::Matrix3Xd p;
    PoseJointRotations(s, pose, world);
    PoseJointPositions(s, pose, p);
    const Eigen::Quaterniond end_now = world[static_cast<size_t>(ankle)];
    if (bend_toward && FlipToTheBendSide(chain, *bend_toward, p, world, pose)) {
        PoseJointRotations(s, pose, world);
        PoseJointPositions(s, pose, p);
    }
    const Eigen::Vector3d H = p.col(hip), K = p.col(knee), A = p.col(ankle);
    const double l1 = (K - H).norm(), l2 = (A - K).norm();
    Eigen::Vector3d to_target = target - H;
    // Soft IK: within the last few per cent of the chain's length the reach approaches full
    // extension exponentially, so the middle joint straightens smoothly instead of popping.
    const double reach = l1 + l2, soft = softness * reach, hard = reach - soft;
    double d = to_target.norm();
    if (d > hard && soft > 0) {
        d = hard + soft * (1 - std::exp(-(d - hard) / soft));
        to_target = to_target.normalized() * d;
    }
    d = std::clamp(d, std::abs(l1 - l2) + 1e-6, reach - 1e-6);
    // 1. The middle joint bends to reach distance d; 2. the root swings the end onto the target.
    const Eigen::Quaterniond bend =
        BendForReach(H, K, A, world[static_cast<size_t>(hip)], l1, l2, d);
    const Eigen::Vector3d A1 = K + bend * (A - K);
    const Eigen::Quaterniond swing = Eigen::Quaterniond::FromTwoVectors(A1 - H, to_target);
    const Eigen::Quaterniond hip_world = swing * world[static_cast<size_t>(hip)];
    const Eigen::Quaterniond knee_world = swing * bend * world[static_cast<size_t>(knee)];
    const Eigen::Quaterniond parent_world = world[static_cast<size_t>(s.parent(hip))];
    const Eigen::Quaterniond hip_local = parent_world.inverse() * hip_world;
    const Eigen::Quaterniond knee_local = hip_world.inverse() * knee_world;
    // The end keeps its world orientation (or takes the one given).
    const Eigen::Quaterniond ankle_local =
        knee_world.inverse() * (end_world ? *end_world : end_now);
    auto& r = pose.rotations;
    r[static_cast<size_t>(hip)] = r[static_cast<size_t>(hip)].slerp(weight, hip_local);
    r[static_cast<size_t>(knee)] = r[static_cast<size_t>(knee)].slerp(weight, knee_local);
    r[static_cast<size_t>(ankle)] = r[static_cast<size_t>(ankle)].slerp(weight, ankle_local);
}

}  // namespace mocapnav::anim
