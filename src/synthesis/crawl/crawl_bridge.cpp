#include "synthesis/crawl/crawl_bridge.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "anim/sequence_smoothing.h"
#include "anim/two_bone_ik.h"
#include "synthesis/crawl/crawl_support_planting.h"

namespace mocapnav::synthesis {
namespace {

// The mean of the toes' positions along `yaw` from the root (m).
double ToesAlongM(const CharacterRig& rig, const SourceMotion& m, int f, double yaw) {
    Eigen::Matrix3Xd p;
    PoseJointPositions(*rig.skeleton, m.poses[static_cast<size_t>(f)], p);
    const Eigen::Vector3d toes = 0.5 * (p.col(rig.toe[0]) + p.col(rig.toe[1])) - p.col(0);
    return toes.dot(YawRotation(yaw) * Eigen::Vector3d::UnitZ()) * rig.unit_to_m;
}

}  // namespace

PlacedStretch Bridge(const CharacterRig& rig, const ClipStretch& from, double from_yaw,
                     const ClipStretch& to, double to_yaw, bool arms_first) {
    constexpr double kBridgeS = 1.0, kMostM = 0.6;
    PlacedStretch b;
    b.stretch = {from.motion, from.last, from.last};
    b.yaw = from_yaw;
    b.length_m = std::clamp(ToesAlongM(rig, *from.motion, from.last, from_yaw) -
                                ToesAlongM(rig, *to.motion, to.first, to_yaw),
                            -kMostM, kMostM);
    b.bridge_to = {to.motion, to.first, to.first};
    b.bridge_yaw = to_yaw;
    b.bridge_s = kBridgeS;
    b.arms_first = arms_first;
    return b;
}

namespace {

// The bridge's two ends: their poses, their pelvis rotations without the heading, and as each
// stands on the path, its joints' positions and rotations (for its toes' and wrists' spots).
struct BridgeEnds {
    const Pose* a = nullptr;
    const Pose* b = nullptr;
    Eigen::Quaterniond root_a, root_b;
    Eigen::Matrix3Xd pa, pb;
    std::vector<Eigen::Quaterniond> ra, rb;
    double kneel = std::numeric_limits<double>::infinity();  // the lower end's knee height
};

BridgeEnds PlaceBridgeEnds(const CharacterRig& rig, const PlacedStretch& p, const FilePath& path) {
    BridgeEnds e;
    e.a = &p.stretch.motion->poses[static_cast<size_t>(p.stretch.first)];
    e.b = &p.bridge_to.motion->poses[static_cast<size_t>(p.bridge_to.first)];
    e.root_a = YawRotation(-p.yaw) * e.a->rotations[0];
    e.root_b = YawRotation(-p.bridge_yaw) * e.b->rotations[0];
    auto placed = [&](const Pose& pose, const Eigen::Quaterniond& root, double s_m) {
        Pose w = pose;
        const PathPoint pt = path.At(s_m);
        w.root_position = {pt.position.x(), pose.root_position.y(), pt.position.z()};
        w.rotations[0] = YawRotation(pt.yaw) * root;
        return w;
    };
    const Pose a_placed = placed(*e.a, e.root_a, p.s_m),
               b_placed = placed(*e.b, e.root_b, p.s_m + p.length_m);
    PoseJointPositions(*rig.skeleton, a_placed, e.pa);
    PoseJointRotations(*rig.skeleton, a_placed, e.ra);
    PoseJointPositions(*rig.skeleton, b_placed, e.pb);
    PoseJointRotations(*rig.skeleton, b_placed, e.rb);
    for (const int knee : rig.knee) e.kneel = std::min({e.kneel, e.pa(1, knee), e.pb(1, knee)});
    return e;
}

// The legs by IK, and the hips raised where that leaves a knee under the height it kneels at:
// the knee comes down to the floor, not through it. The knee rises by less than the hips (the
// ankle holds it): three passes.
void KneelLegs(const CharacterRig& rig, const BridgeEnds& e, double w_legs, Pose& pose) {
    const mocap::Skeleton& skeleton = *rig.skeleton;
    const Pose unlifted = pose;
    Eigen::Matrix3Xd q;
    double lift = 0;
    for (int pass = 0; pass < 3; ++pass) {
        pose = unlifted;
        pose.root_position.y() += lift;
        for (int side = 0; side < 2; ++side) {
            const auto i = static_cast<size_t>(side);
            const auto j = static_cast<Eigen::Index>(rig.ankle[i]);
            const auto toe = static_cast<Eigen::Index>(rig.toe[i]);
            // The foot pivots on its toes: they go straight from the one end's spot to the
            // other's (the bridge's travel keeps them nearly still), the ankle rolling about
            // them; carried straight, the ankle swung the toes through an arc under the floor.
            const Eigen::Quaterniond foot =
                e.ra[static_cast<size_t>(j)].slerp(w_legs, e.rb[static_cast<size_t>(j)]);
            const Eigen::Vector3d toe_at = (1 - w_legs) * e.pa.col(toe) + w_legs * e.pb.col(toe);
            const Eigen::Vector3d target = toe_at - foot * skeleton.offset(static_cast<int>(toe));
            SolveLegIk(rig, pose, side, target, 1.0, &foot);
        }
        PoseJointPositions(skeleton, pose, q);
        lift += std::max(0.0, e.kneel - std::min(q(1, rig.knee[0]), q(1, rig.knee[1])));
    }
}

// The hands go from the one end's spot to the other's, lifted clear of the floor on the way.
void StepHands(const CharacterRig& rig, const std::vector<SupportChain>& chains,
               const BridgeEnds& e, double w_arms, Pose& pose) {
    constexpr double kHandLiftM = 0.06;
    for (const SupportChain& chain : chains) {
        if (!chain.arm) continue;
        const auto j = static_cast<Eigen::Index>(chain.joints[2]);
        Eigen::Vector3d target = (1 - w_arms) * e.pa.col(j) + w_arms * e.pb.col(j);
        target.y() += kHandLiftM / rig.unit_to_m * std::sin(std::numbers::pi * w_arms);
        const Eigen::Quaterniond hand =
            e.ra[static_cast<size_t>(j)].slerp(w_arms, e.rb[static_cast<size_t>(j)]);
        SolveTwoBoneIk(*rig.skeleton, pose, chain.joints, target, 1.0, &hand);
    }
}

}  // namespace

void RunBridge(const CharacterRig& rig, const PlacedStretch& p, const FilePath& path, double fps,
               std::vector<SynthFrame>& out) {
    std::vector<bool> upper(static_cast<size_t>(rig.skeleton->num_joints()), false);
    for (int j : rig.upper_body) upper[static_cast<size_t>(j)] = true;
    const BridgeEnds e = PlaceBridgeEnds(rig, p, path);
    const Pose &a = *e.a, &b = *e.b;
    const std::vector<SupportChain> chains = CrawlSupportChains(rig);
    const auto& ca = p.stretch.motion->contacts[static_cast<size_t>(p.stretch.first)];
    const auto& cb = p.bridge_to.motion->contacts[static_cast<size_t>(p.bridge_to.first)];
    const int frames = std::max(1, static_cast<int>(std::lround(p.bridge_s * fps)));
    for (int t = 1; t <= frames; ++t) {
        const double u = static_cast<double>(t) / (frames + 1);
        const double early = SmoothStep(std::min(1.0, u / 0.7));
        const double late = SmoothStep(std::max(0.0, (u - 0.3) / 0.7));
        const double w_arms = p.arms_first ? early : late, w_legs = p.arms_first ? late : early;
        SynthFrame f;
        f.pose = a;
        for (size_t j = 1; j < a.rotations.size(); ++j)
            f.pose.rotations[j] = a.rotations[j].slerp(upper[j] ? w_arms : w_legs, b.rotations[j]);
        const PathPoint pt = path.At(p.s_m + w_arms * p.length_m);
        f.pose.root_position = pt.position;
        f.pose.root_position.y() =
            (1 - w_legs) * a.root_position.y() + w_legs * b.root_position.y();
        f.pose.rotations[0] = YawRotation(pt.yaw) * e.root_a.slerp(w_arms, e.root_b);
        KneelLegs(rig, e, w_legs, f.pose);
        StepHands(rig, chains, e, w_arms, f.pose);
        const auto& contact = u < 0.5 ? ca : cb;
        f.contact = {contact[0] ? 1.0 : 0.0, contact[1] ? 1.0 : 0.0};
        out.push_back(std::move(f));
    }
}

}  // namespace mocapnav::synthesis
