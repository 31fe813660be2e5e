#include "synthesis/passes/arm_turning.h"

#include <algorithm>
#include <cmath>

#include "anim/sequence_smoothing.h"
#include "synthesis/crawl/crawl_support_planting.h"
#include "synthesis/passes/obstacle_distance.h"

namespace mocapnav::synthesis {
namespace {

// The turn of the shoulder (in its parent's frame) that takes the arm to the margin in a pose.
Eigen::Quaterniond RequiredTurn(const CharacterRig& rig, const Arm& arm, Pose pose,
                                const ClosestFn& closest, double margin) {
    const mocap::Skeleton& s = *rig.skeleton;
    Eigen::Quaterniond total = Eigen::Quaterniond::Identity();
    Eigen::Matrix3Xd p;
    std::vector<Eigen::Quaterniond> world;
    // A few Newton steps: a turn moves the point along an arc, not the line.
    for (int step = 0; step < 4; ++step) {
        PoseJointPositions(s, pose, p);
        const Approach a = closest(p);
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

}  // namespace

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

namespace {

// One pass: the turns each frame needs, eased in and out, applied. Returns the frames turned.
int TurnOnce(const CharacterRig& rig, const Arm& arm, const ClosestFn& closest,
             std::vector<SynthFrame>& frames, int ease, double margin, double& largest) {
    const size_t n = frames.size();
    std::vector<Eigen::Vector3d> need(n, Eigen::Vector3d::Zero());
    std::vector<double> amount(n, 0.0);
    bool any = false;
    for (size_t f = 0; f < n; ++f) {
        need[f] = RotationVector(RequiredTurn(rig, arm, frames[f].pose, closest, margin));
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

int TurnArmsAway(const CharacterRig& rig, const Arm& arm, const ClosestFn& closest,
                 std::vector<SynthFrame>& frames, int ease, double margin, double& largest) {
    // A second pass takes what the first left: where the eased turn's direction, a mean over
    // neighbouring frames, fell short of one frame's need.
    int turned = 0;
    for (int pass = 0; pass < 2; ++pass) {
        const int t = TurnOnce(rig, arm, closest, frames, ease, margin, largest);
        if (t == 0) break;
        turned = std::max(turned, t);
    }
    return turned;
}

}  // namespace mocapnav::synthesis
