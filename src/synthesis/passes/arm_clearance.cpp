#include "synthesis/passes/arm_clearance.h"

#include <algorithm>
#include <cmath>

#include "anim/body_capsules.h"
#include "anim/sequence_smoothing.h"
#include "synthesis/crawl/crawl_support_planting.h"
#include "synthesis/passes/obstacle_distance.h"

namespace mocapnav::synthesis {
namespace {

// An arm: its shoulder and the capsules that move when the shoulder turns.
struct Arm {
    int shoulder = 0;
    std::vector<BodyCapsule> capsules;
};

// Each arm, and first its clavicle where the rig has one (the upper arm's parent, with no
// other child): a shoulder passing close to a box puts the clavicle's capsule in it, which
// no turn of the arm below moves. The clavicle turns only for its own capsule.
std::vector<Arm> ArmsOf(const CharacterRig& rig) {
    const mocap::Skeleton& s = *rig.skeleton;
    std::vector<Arm> out;
    for (const SupportChain& chain : CrawlSupportChains(rig)) {
        if (!chain.arm) continue;
        const int clavicle = s.parent(chain.joints[0]);
        if (clavicle >= 0 && s.Children(clavicle).size() == 1) {
            Arm up{clavicle, {}};
            for (const BodyCapsule& c : BodyCapsules(rig))
                if (c.from == clavicle && c.to == chain.joints[0]) up.capsules.push_back(c);
            if (!up.capsules.empty()) out.push_back(std::move(up));
        }
        Arm arm{chain.joints[0], {}};
        for (const BodyCapsule& c : BodyCapsules(rig)) {
            for (int j = c.from; j >= 0; j = s.parent(j)) {
                if (j != arm.shoulder) continue;
                arm.capsules.push_back(c);
                break;
            }
        }
        out.push_back(std::move(arm));
    }
    return out;
}

// Where an arm comes closest to an obstacle's side: the point on a capsule's axis (file frame),
// the clearance of its capsule (m), and the horizontal direction away from the obstacle (scene
// frame). `side` is false when nothing is near, or the nearest obstacle is above or below.
struct Approach {
    bool side = false;
    double clearance_m = 1e300;
    Eigen::Vector3d point = Eigen::Vector3d::Zero(), away = Eigen::Vector3d::Zero();
};

Approach Closest(const CharacterRig& rig, const Arm& arm, const Eigen::Matrix3Xd& p,
                 const ObstacleIndex& index, double margin) {
    Approach out;
    const Eigen::Vector3d shoulder = ScenePoint(rig, p.col(arm.shoulder));
    double reach = 0;
    for (const BodyCapsule& c : arm.capsules)
        reach = std::max(reach, (ScenePoint(rig, p.col(c.to)) - shoulder).norm() + c.radius_m);
    const scene::Obstacle* nearest = nullptr;
    Eigen::Vector3d at = Eigen::Vector3d::Zero();
    for (const scene::Obstacle* near : index.Near(shoulder, shoulder, reach + margin)) {
        const scene::Obstacle& o = *near;
        if (index.Distance(o, shoulder, reach + margin) > reach + margin) continue;
        for (const BodyCapsule& c : arm.capsules) {
            const Eigen::Vector3d a = p.col(c.from), b = p.col(c.to);
            const double length = (ScenePoint(rig, b) - ScenePoint(rig, a)).norm();
            const int steps = std::max(1, static_cast<int>(std::ceil(length / 0.02)));
            for (int k = 0; k <= steps; ++k) {
                const Eigen::Vector3d q = a + (b - a) * (static_cast<double>(k) / steps);
                const Eigen::Vector3d qs = ScenePoint(rig, q);
                const double d = index.Distance(o, qs, c.radius_m + margin) - c.radius_m;
                if (d >= out.clearance_m) continue;
                out.clearance_m = d;
                out.point = q;
                at = qs;
                nearest = &o;
            }
        }
    }
    if (!nearest || out.clearance_m >= margin) return out;
    out.away = SideAway(index, *nearest, at);
    out.side = !out.away.isZero();
    return out;
}

// The turn of the shoulder (in its parent's frame) that takes the arm to the margin in a pose.
Eigen::Quaterniond RequiredTurn(const CharacterRig& rig, const Arm& arm, Pose pose,
                                const ObstacleIndex& index, double margin) {
    const mocap::Skeleton& s = *rig.skeleton;
    Eigen::Quaterniond total = Eigen::Quaterniond::Identity();
    Eigen::Matrix3Xd p;
    std::vector<Eigen::Quaterniond> world;
    // A few Newton steps: a turn moves the point along an arc, not the line.
    for (int step = 0; step < 4; ++step) {
        PoseJointPositions(s, pose, p);
        const Approach a = Closest(rig, arm, p, index, margin);
        if (!a.side || a.clearance_m >= margin) break;
        // A little past the margin, so the arc's shortfall does not leave it just inside.
        const Eigen::Vector3d move_scene = a.away * (margin + 0.002 - a.clearance_m);
        const Eigen::Vector3d move = FileMove(rig, move_scene);
        const Eigen::Vector3d r = a.point - p.col(arm.shoulder);
        if (r.squaredNorm() < 1e-12) break;
        PoseJointRotations(s, pose, world);
        const Eigen::Vector3d omega =
            world[static_cast<size_t>(s.parent(arm.shoulder))].conjugate() *
            (r.cross(move) / r.squaredNorm());
        const Eigen::Quaterniond turn(Eigen::AngleAxisd(omega.norm(), omega.normalized()));
        pose.rotations[static_cast<size_t>(arm.shoulder)] =
            turn * pose.rotations[static_cast<size_t>(arm.shoulder)];
        total = turn * total;
    }
    return total;
}

Eigen::Vector3d RotationVector(const Eigen::Quaterniond& q) {
    const Eigen::AngleAxisd aa(q);
    return aa.axis() * aa.angle();
}

// One pass: the turns each frame needs, eased in and out, applied. Returns the frames turned.
int TurnArmsAway(const CharacterRig& rig, const Arm& arm, const ObstacleIndex& index,
                 std::vector<SynthFrame>& frames, int ease, const ArmClearanceParams& params,
                 double& largest) {
    const size_t n = frames.size();
    std::vector<Eigen::Vector3d> need(n, Eigen::Vector3d::Zero());
    std::vector<double> amount(n, 0.0);
    bool any = false;
    for (size_t f = 0; f < n; ++f) {
        need[f] = RotationVector(RequiredTurn(rig, arm, frames[f].pose, index, params.margin_m));
        amount[f] = need[f].norm();
        any = any || amount[f] > 0;
    }
    if (!any) return 0;
    // How much: the need held over `ease` frames each side, then smoothed (it still meets the
    // need where it arises). Which way: the needs' Gaussian mean around the frame.
    const double sigma = ease / 3.0;
    const std::vector<double> envelope =
        GaussianSmooth(RunningMax(amount, ease), ease, std::max(1.0, sigma));
    int turned = 0;
    for (size_t f = 0; f < n; ++f) {
        if (envelope[f] < 1e-6) continue;
        Eigen::Vector3d way = Eigen::Vector3d::Zero();
        const size_t from =
            f >= static_cast<size_t>(2 * ease) ? f - static_cast<size_t>(2 * ease) : 0;
        for (size_t g = from; g <= std::min(n - 1, f + static_cast<size_t>(2 * ease)); ++g) {
            const double dt = static_cast<double>(g) - static_cast<double>(f);
            way += need[g] * std::exp(-dt * dt / (2 * ease * ease / 4.0));
        }
        if (way.norm() < 1e-12) continue;
        const Eigen::Quaterniond turn(Eigen::AngleAxisd(envelope[f], way.normalized()));
        Eigen::Quaterniond& q = frames[f].pose.rotations[static_cast<size_t>(arm.shoulder)];
        q = turn * q;
        largest = std::max(largest, envelope[f]);
        ++turned;
    }
    return turned;
}

}  // namespace

ArmClearanceReport KeepArmsClear(const CharacterRig& rig, const scene::Scene& scene,
                                 std::vector<SynthFrame>& frames, double fps,
                                 const ArmClearanceParams& params) {
    ArmClearanceReport report;
    if (scene.obstacles.empty() || frames.empty()) return report;
    const int ease = std::max(2, static_cast<int>(std::lround(params.ease_s * fps)));
    const ObstacleIndex index(scene);
    for (const Arm& arm : ArmsOf(rig)) {
        // A second pass takes what the first left: where the eased turn's direction, a mean
        // over neighbouring frames, fell short of one frame's need.
        int turned = 0;
        for (int pass = 0; pass < 2; ++pass) {
            const int t =
                TurnArmsAway(rig, arm, index, frames, ease, params, report.largest_turn_rad);
            if (t == 0) break;
            turned = std::max(turned, t);
        }
        report.frames_turned += turned;
    }
    return report;
}

}  // namespace mocapnav::synthesis
