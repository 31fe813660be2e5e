#include "synthesis/crawl/crawl_support_planting.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "anim/body_capsules.h"
#include "anim/sequence_smoothing.h"
#include "synthesis/crawl/crawl_arm_planting.h"
#include "synthesis/crawl/crawl_support_targets.h"

namespace mocapnav::synthesis {
namespace {

// Turns joint `pivot` (its world rotation premultiplied) so that `point` moves toward `target`.
void Aim(const mocap::Skeleton& s, Pose& pose, int pivot, int point,
         const Eigen::Vector3d& target) {
    std::vector<Eigen::Quaterniond> world;
    Eigen::Matrix3Xd p;
    PoseJointRotations(s, pose, world);
    PoseJointPositions(s, pose, p);
    const Eigen::Vector3d from = p.col(point) - p.col(pivot), to = target - p.col(pivot);
    if (from.norm() < 1e-9 || to.norm() < 1e-9) return;
    const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(from, to);
    const Eigen::Quaterniond parent = world[static_cast<size_t>(s.parent(pivot))];
    pose.rotations[static_cast<size_t>(pivot)] =
        (parent.inverse() * turn * world[static_cast<size_t>(pivot)]).normalized();
}

// The hips raised where a resting knee, held on its spot, would go under the floor: the
// performer's thighs are shorter for the height of their hips than this character's. The
// lift is the most any frame within 0.2 s needs, smoothed over 0.1 s, so it rises and falls
// in time with the knees' rests, not in a frame. Returns the lift per frame (file units).
std::vector<double> LiftHipsOverRestingKnees(const CharacterRig& rig,
                                             const std::vector<SupportChain>& chains,
                                             const std::vector<PointTargets>& targets,
                                             const std::vector<double>& radius, double fps,
                                             const std::vector<Eigen::Matrix3Xd>& p,
                                             std::span<SynthFrame> frames) {
    const size_t n = p.size();
    std::vector<double> need(n, 0.0);
    for (size_t c = 0; c < chains.size(); ++c) {
        if (chains[c].arm) continue;
        const int hip = chains[c].joints[0], knee = chains[c].joints[1];
        const double floor_y = radius[static_cast<size_t>(knee)] / rig.unit_to_m;
        for (size_t f = 0; f < n; ++f) {
            if (targets[c].set[f] != kRest) continue;
            const Eigen::Vector3d h = p[f].col(hip);
            const double thigh = (p[f].col(knee) - h).norm();
            const double across =
                std::hypot(targets[c].at[f].x() - h.x(), targets[c].at[f].z() - h.z());
            if (across >= thigh) continue;
            const double down = std::sqrt(thigh * thigh - across * across);
            need[f] = std::max(need[f], floor_y + down - h.y());
        }
    }
    const int reach = std::max(1, static_cast<int>(std::lround(0.2 * fps)));
    const std::vector<double> envelope = RunningMax(need, reach);
    const double sigma = std::max(1.0, 0.1 * fps);
    const std::vector<double> lift =
        GaussianSmooth(envelope, static_cast<int>(std::ceil(3 * sigma)), sigma);
    for (size_t f = 0; f < n; ++f)
        if (lift[f] > 0) frames[f].pose.root_position.y() += lift[f];
    return lift;
}

// A knee: the hip turns it onto its spot, then the knee turns the shin back to where the
// ankle was (`before`: the frame's joints before any turn), the foot keeping its orientation.
// A resting knee is not lifted or lowered more than this onto the thigh's sphere: with the
// hips sat back low over folded legs the sphere is steep, and a spot a little further out
// would put the knee far up for a frame.
constexpr double kMostSphereLiftM = 0.06;

void PlantKnee(const CharacterRig& rig, const SupportChain& chain, const PointTargets& t, size_t f,
               const std::vector<double>& radius, const Eigen::Matrix3Xd& before,
               double clearance_m, int ease, Pose& pose) {
    const mocap::Skeleton& s = *rig.skeleton;
    const int hip = chain.joints[0], knee = chain.joints[1], end = chain.joints[2];
    std::vector<Eigen::Quaterniond> world;
    Eigen::Matrix3Xd q;
    PoseJointRotations(s, pose, world);
    const Eigen::Quaterniond end_world = world[static_cast<size_t>(end)];
    PoseJointPositions(s, pose, q);
    // Resting, on the thigh's sphere about the hip above the spot: aimed at the spot at its
    // own height instead, the knee falls short of it or overshoots, and slides. Not between
    // rests: there the change of height makes the switches jump. Never under the floor
    // (LiftHipsOverRestingKnees raised the hips for that).
    const Eigen::Vector3d h = q.col(hip);
    const double thigh = (q.col(knee) - h).norm();
    Eigen::Vector3d aim = q.col(knee);
    // A carried correction is not pushed under the floor: there the knee keeps its own place.
    if (t.set[f] == kRest ||
        (t.set[f] && aim.y() * rig.unit_to_m >= radius[static_cast<size_t>(knee)]))
        aim = Eigen::Vector3d(t.at[f].x(), aim.y(), t.at[f].z());
    const double across = std::hypot(aim.x() - h.x(), aim.z() - h.z());
    if (across < thigh && t.set[f] == kRest) {
        const double down = std::sqrt(thigh * thigh - across * across);
        const double on_sphere = std::abs(h.y() - down - aim.y()) < std::abs(h.y() + down - aim.y())
                                     ? h.y() - down
                                     : h.y() + down;
        // Eased onto the sphere over the rest's first and last `ease` frames: moved at once,
        // a knee jumps in its rest's first frame.
        size_t into = 0, left = 0;
        while (into < static_cast<size_t>(ease) && into < f && t.set[f - into - 1] == kRest) ++into;
        while (left < static_cast<size_t>(ease) && f + left + 1 < t.set.size() &&
               t.set[f + left + 1] == kRest)
            ++left;
        const double w = SmoothStep(static_cast<double>(std::min(into, left) + 1) / (ease + 1));
        if (std::abs(on_sphere - aim.y()) * rig.unit_to_m < kMostSphereLiftM)
            aim.y() += w * (on_sphere - aim.y());
    }
    // Under the floor (or within `clearance_m` of it): the point of the thigh's sphere at
    // that height toward the aim instead.
    const double floor_y = (radius[static_cast<size_t>(knee)] + clearance_m) / rig.unit_to_m;
    if (aim.y() < floor_y && h.y() - floor_y < thigh && across > 1e-9) {
        const double reach = std::sqrt(thigh * thigh - (h.y() - floor_y) * (h.y() - floor_y));
        aim = Eigen::Vector3d(h.x() + (aim.x() - h.x()) * reach / across, floor_y,
                              h.z() + (aim.z() - h.z()) * reach / across);
    }
    if ((aim - q.col(knee)).norm() > 1e-9) Aim(s, pose, hip, knee, aim);
    Aim(s, pose, knee, end, before.col(end));
    PoseJointRotations(s, pose, world);
    pose.rotations[static_cast<size_t>(end)] =
        (world[static_cast<size_t>(s.parent(end))].inverse() * end_world).normalized();
}

}  // namespace

std::vector<SupportChain> CrawlSupportChains(const CharacterRig& rig) {
    const mocap::Skeleton& s = *rig.skeleton;
    std::vector<SupportChain> out;
    for (int side = 0; side < 2; ++side)
        out.push_back({{rig.hip[static_cast<size_t>(side)], rig.knee[static_cast<size_t>(side)],
                        rig.ankle[static_cast<size_t>(side)]},
                       false});
    // An arm starts at the first joint of arm radius below the trunk (the shoulder); its elbow
    // and wrist are the next two joints down.
    std::vector<int> arm;
    for (const BodyCapsule& c : BodyCapsules(rig)) {
        const bool upper =
            std::find(rig.upper_body.begin(), rig.upper_body.end(), c.to) != rig.upper_body.end();
        if (upper && c.radius_m < 0.05) arm.push_back(c.to);
    }
    for (int shoulder : arm) {
        if (std::find(arm.begin(), arm.end(), s.parent(shoulder)) != arm.end()) continue;
        const std::vector<int> below = s.Children(shoulder);
        if (below.size() != 1) continue;
        const int elbow = below.front();
        const std::vector<int> hand = s.Children(elbow);
        const int head = rig.parts[mocap::BodyPart::kHead];
        if (hand.empty() || shoulder == head || elbow == head) continue;  // the neck's bones
        out.push_back({{shoulder, elbow, hand.front()}, true});
    }
    return out;
}

void PlantCrawlSupports(const CharacterRig& rig, std::vector<SynthFrame>& frames, int first,
                        int last, double fps, double crawl_pelvis_m) {
    first = std::max(0, first);
    last = std::min(last, static_cast<int>(frames.size()) - 1);
    if (last - first < 2) return;
    const mocap::Skeleton& s = *rig.skeleton;
    const size_t n = static_cast<size_t>(last - first + 1);
    std::vector<Eigen::Matrix3Xd> p(n);
    for (size_t f = 0; f < n; ++f)
        PoseJointPositions(s, frames[static_cast<size_t>(first) + f].pose, p[f]);
    // Each point's capsule radius, as the support metric sees it (BodyCapsules; the renderer's
    // mannequin is slimmer).
    std::vector<double> radius(static_cast<size_t>(s.num_joints()), 0.045);
    for (const BodyCapsule& c : BodyCapsules(rig)) radius[static_cast<size_t>(c.to)] = c.radius_m;
    const std::vector<SupportChain> chains = CrawlSupportChains(rig);
    std::vector<PointTargets> targets;
    for (const SupportChain& chain : chains) {
        targets.push_back(PlanSupport(
            rig, p, chain.support(), chain.arm, radius[static_cast<size_t>(chain.support())], fps,
            crawl_pelvis_m, chain.arm ? RoomToFoldTheArm(rig, chain, p, radius) : PlaceRest()));
        if (targets.back().at.empty()) return;  // nothing in the stretch is crawling
    }
    // The hands and feet stay where the clip put them (`p`, before the lift); the trunk rises.
    const std::vector<double> lift =
        LiftHipsOverRestingKnees(rig, chains, targets, radius, fps, p,
                                 std::span(frames).subspan(static_cast<size_t>(first), n));
    const int fade = FadeFrames(fps), carry = CarryFrames(fps);
    for (size_t c = 0; c < chains.size(); ++c) {
        const std::vector<Eigen::Quaterniond> hand =
            chains[c].arm ? PlanHandTurns(rig, chains[c], targets[c], radius,
                                          std::span(frames).subspan(static_cast<size_t>(first), n),
                                          carry, fade)
                          : std::vector<Eigen::Quaterniond>();
        const std::vector<ElbowHold> hold =
            chains[c].arm ? PlanElbowHolds(rig, chains[c], targets[c], hand, radius, p,
                                           std::span(frames).subspan(static_cast<size_t>(first), n),
                                           crawl_pelvis_m, fps)
                          : std::vector<ElbowHold>();
        for (size_t f = 0; f < n; ++f) {
            Pose& pose = frames[static_cast<size_t>(first) + f].pose;
            const double clearance =
                SweepClearance(rig, p, targets[c], chains[c].support(), f, fps);
            if (chains[c].arm) {
                PlantWrist(rig, chains[c], targets[c], f, radius, p[f], hand[f], hold[f],
                           WristClearance(rig, p, targets[c], chains[c], f, fps, crawl_pelvis_m),
                           pose);
            } else {
                // Nothing to do for a knee that neither rests nor carries a correction, is
                // clear of the floor and whose hips were not lifted.
                const double knee_m = p[f](1, chains[c].support()) * rig.unit_to_m;
                if (!targets[c].set[f] && lift[f] <= 0 &&
                    knee_m >= radius[static_cast<size_t>(chains[c].support())] + clearance)
                    continue;
                PlantKnee(rig, chains[c], targets[c], f, radius, p[f], clearance, fade / 2, pose);
            }
        }
    }
}

}  // namespace mocapnav::synthesis
