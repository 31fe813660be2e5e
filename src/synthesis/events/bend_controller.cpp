#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "anim/sequence_smoothing.h"
#include "anim/two_bone_ik.h"
#include "core/error.h"
#include "synthesis/events/bend_controller.h"
#include "synthesis/events/event_source.h"
#include "synthesis/frames/synth_frame.h"
#include "synthesis/locomotion/locomotion_controller.h"

namespace mocapnav::synthesis {
namespace {

// Root and legs from `walk`, the upper body (and the pelvis tilt that carries it) from the
// bend pose, by `alpha` in [0, 1].
Pose Compose(const CharacterRig& rig, const Pose& walk, double walk_yaw, const Pose& bend,
             const Eigen::Quaterniond& bend_rel, double alpha) {
    Pose out = walk;
    const Eigen::Quaterniond heading = YawRotation(walk_yaw);
    const Eigen::Quaterniond walk_rel = heading.inverse() * walk.rotations[0];
    const Eigen::Quaterniond rel = walk_rel.slerp(alpha, bend_rel);
    out.rotations[0] = heading * rel;
    const mocap::Skeleton& s = *rig.skeleton;
    for (int c : s.Children(0)) {
        if (std::find(rig.upper_body.begin(), rig.upper_body.end(), c) == rig.upper_body.end()) {
            // Legs keep their world orientation although the pelvis tilts.
            out.rotations[static_cast<size_t>(c)] =
                rel.inverse() * walk_rel * walk.rotations[static_cast<size_t>(c)];
        }
    }
    for (int j : rig.upper_body) {
        out.rotations[static_cast<size_t>(j)] = walk.rotations[static_cast<size_t>(j)].slerp(
            alpha, bend.rotations[static_cast<size_t>(j)]);
    }
    return out;
}

}  // namespace

namespace {
double DropAt(const std::vector<std::pair<double, double>>& profile, double s) {
    if (profile.empty()) return 0;
    if (s <= profile.front().first) return profile.front().second;
    if (s >= profile.back().first) return profile.back().second;
    const auto it = std::upper_bound(profile.begin(), profile.end(), s,
                                     [](double v, const auto& p) { return v < p.first; });
    const auto& b = *it;
    const auto& a = *(it - 1);
    const double t = (s - a.first) / std::max(1e-12, b.first - a.first);
    return (1 - t) * a.second + t * b.second;
}
// The largest drop over the span from the hips at `s` to the head `lead` ahead of them: the
// whole span must be low enough.
double DropAhead(const std::vector<std::pair<double, double>>& drops, double s, double lead) {
    double drop = 0;
    for (double d = 0; d <= lead + 1e-9; d += 0.02) drop = std::max(drop, DropAt(drops, s + d));
    return drop;
}

// A smooth profile never below `u`: the largest value within kRadius frames, averaged over a
// Gaussian no wider. The planner's head profile is piecewise linear, and a pelvis that
// follows its corners changes speed in one frame.
std::vector<double> SmoothAbove(const std::vector<double>& u) {
    constexpr int kRadius = 4;
    constexpr double kSigma = 2.0;
    const int n = static_cast<int>(u.size());
    std::vector<double> peak(u.size());
    for (int i = 0; i < n; ++i) {
        double m = 0;
        for (int j = std::max(0, i - kRadius); j <= std::min(n - 1, i + kRadius); ++j)
            m = std::max(m, u[static_cast<size_t>(j)]);
        peak[static_cast<size_t>(i)] = m;
    }
    return GaussianSmooth(peak, kRadius, kSigma);
}

// The bend's depth, frame by frame, raised where the depth scaled from the planner's drop
// leaves the head above what the obstacle over it allows: the head's height is not linear in
// the bend, and under two beams of different heights the higher one took the head's top.
void RaiseWhereTheHeadHits(const CharacterRig& rig, const std::vector<SynthFrame>& walk,
                           const FilePath& path, const BendRequest& req, const Pose& bend,
                           const Eigen::Quaterniond& bend_rel, double alpha_max, double crouch,
                           double lead, double deepest, double step, std::vector<double>& depth) {
    bool raised = false;
    for (size_t i = 0; i < depth.size(); ++i) {
        const double s = req.s_from + static_cast<double>(i) * step;
        const double drop = DropAhead(req.head_drop_m, s, lead);
        if (drop <= 0) continue;
        // Where the planner lowered the head box by `drop`, its top is this high (and clear of
        // the obstacle).
        const double top = (req.head_limit_m + deepest - drop) / rig.unit_to_m;
        const double yaw = path.At(s).yaw;
        auto head = [&](double u) {
            Pose p = Compose(rig, walk[i].pose, yaw, bend, bend_rel, alpha_max * u);
            p.root_position.y() -= crouch * u;
            return HeadTopHeight(rig, p);
        };
        if (head(depth[i]) <= top) continue;
        double lo = depth[i], hi = 1.0;
        for (int it = 0; it < 20; ++it) {
            const double mid = 0.5 * (lo + hi);
            (head(mid) <= top ? hi : lo) = mid;
        }
        depth[i] = hi;
        raised = true;
    }
    if (raised) depth = SmoothAbove(depth);
}

}  // namespace

void RunBend(const CharacterRig& rig, const LocomotionBlender& blender,
             const std::vector<EventSource>& bends, const FilePath& path, const BendRequest& req,
             double fps, double& phase, std::vector<SynthFrame>& out, ControllerReport& report) {
    MOCAPNAV_CHECK(!bends.empty(), "no bend example can drive the character");
    double deepest = 0, deepest_s = req.s_from;
    for (const auto& [s, d] : req.head_drop_m) {
        if (d > deepest) {
            deepest = d;
            deepest_s = s;
        }
    }
    // 1. The bend example closest in depth; its lowest-head frame is the pose to bend into.
    const EventSource* best = &bends.front();
    for (const EventSource& e : bends) {
        if (std::abs(e.params.bend_depth_m - deepest) <
            std::abs(best->params.bend_depth_m - deepest))
            best = &e;
    }
    const SourceMotion& m = *best->motion;
    const int peak =
        best->window.peak >= 0 ? best->window.peak : (best->window.first + best->window.last) / 2;
    const Pose& bend = m.poses[static_cast<size_t>(peak)];
    const Eigen::Quaterniond bend_rel =
        YawRotation(FacingYaw(bend.rotations[0])).inverse() * bend.rotations[0];
    // 2. Walk through the piece; the legs and root come from locomotion.
    std::vector<SynthFrame> walk;
    ControllerReport walk_report;
    const int n = RunLocomotion(blender, path, req.s_from, req.s_to, req.speed_mps, fps, phase,
                                walk, walk_report);
    for (const auto& [clip, w] : walk_report.clips) report.clips[clip] += w;
    for (const std::string& note : walk_report.notes) report.notes.push_back(note);
    const double step = (req.s_to - req.s_from) / n;
    // 3. The bend factor (bisection) for the head to clear the obstacle at the deepest frame.
    const size_t k = static_cast<size_t>(
        std::clamp(static_cast<int>(std::lround((deepest_s - req.s_from) / step)), 0, n - 1));
    const double limit = req.head_limit_m / rig.unit_to_m - 0.03 / rig.unit_to_m;
    const double yaw_k = path.At(req.s_from + k * step).yaw;
    auto head_top = [&](double alpha, double drop) {
        Pose p = Compose(rig, walk[k].pose, yaw_k, bend, bend_rel, alpha);
        p.root_position.y() -= drop;
        return HeadTopHeight(rig, p);
    };
    double lo = 0, hi = 1;
    if (head_top(1.0, 0) <= limit) {
        for (int it = 0; it < 30; ++it) {
            const double mid = 0.5 * (lo + hi);
            (head_top(mid, 0) <= limit ? hi : lo) = mid;
        }
    }
    const double alpha_max = hi;
    const double crouch = std::max(0.0, head_top(alpha_max, 0) - limit);
    // 4. Compose every frame, following the planner's head profile. Bent over, the head leads
    //    the hips by `lead`; the whole span from hips to head must be low enough, so each frame
    //    bends as deep as the planner asks anywhere in that span.
    Eigen::Matrix3Xd joints;
    PoseJointPositions(*rig.skeleton, Compose(rig, walk[k].pose, yaw_k, bend, bend_rel, alpha_max),
                       joints);
    const Eigen::Vector3d forward = YawRotation(yaw_k) * Eigen::Vector3d::UnitZ();
    const double lead =
        std::max(0.0, (joints.col(rig.parts[mocap::BodyPart::kHead]) - joints.col(0)).dot(forward) *
                          rig.unit_to_m);
    std::vector<double> depth(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
        const double s = req.s_from + i * step;
        const double drop = DropAhead(req.head_drop_m, s, lead);
        depth[static_cast<size_t>(i)] = deepest > 0 ? std::clamp(drop / deepest, 0.0, 1.0) : 0.0;
    }
    depth = SmoothAbove(depth);
    RaiseWhereTheHeadHits(rig, walk, path, req, bend, bend_rel, alpha_max, crouch, lead, deepest,
                          step, depth);
    for (int i = 0; i < n; ++i) {
        const double s = req.s_from + i * step;
        const double u = depth[static_cast<size_t>(i)];
        SynthFrame f = walk[static_cast<size_t>(i)];
        f.pose = Compose(rig, f.pose, path.At(s).yaw, bend, bend_rel, alpha_max * u);
        if (crouch * u > 0) {
            // The pelvis sinks and the knees bend: the feet stay where locomotion put them
            // (lowering the root alone would sink them into the floor).
            PoseJointPositions(*rig.skeleton, f.pose, joints);
            f.pose.root_position.y() -= crouch * u;
            for (int side = 0; side < 2; ++side)
                SolveLegIk(rig, f.pose, side, joints.col(rig.ankle[static_cast<size_t>(side)]),
                           1.0);
        }
        out.push_back(std::move(f));
    }
    report.clips[m.clip + (m.mirrored ? ":mirrored" : "")] += alpha_max;
    report.notes.push_back(fmt::format(
        "upper body from bend example {} frame {} (head drop {:.2f} m) at factor {:.2f}, "
        "pelvis lowered {:.3f} m, for a head limit of {:.2f} m; the head leads the hips "
        "by {:.2f} m",
        m.clip, peak, best->params.bend_depth_m, alpha_max, crouch * rig.unit_to_m,
        req.head_limit_m, lead));
}

}  // namespace mocapnav::synthesis
