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

// The bend example closest in depth to `deepest`; its lowest-head frame is the pose to bend
// into, its pelvis's rotation taken relative to its heading.
struct BendPose {
    const EventSource* source = nullptr;
    int peak = 0;
    const Pose* pose = nullptr;
    Eigen::Quaterniond rel = Eigen::Quaterniond::Identity();
};
BendPose ClosestBend(const std::vector<EventSource>& bends, double deepest) {
    BendPose b;
    b.source = &bends.front();
    for (const EventSource& e : bends) {
        if (std::abs(e.params.bend_depth_m - deepest) <
            std::abs(b.source->params.bend_depth_m - deepest))
            b.source = &e;
    }
    const motiondb::ExampleWindow& w = b.source->window;
    b.peak = w.peak >= 0 ? w.peak : (w.first + w.last) / 2;
    b.pose = &b.source->motion->poses[static_cast<size_t>(b.peak)];
    b.rel = YawRotation(FacingYaw(b.pose->rotations[0])).inverse() * b.pose->rotations[0];
    return b;
}

// How far to bend (alpha_max, by bisection) for the head's top to reach `limit` (file units)
// in `walk` at heading `yaw`, and how far to lower the pelvis (a crouch) where even the full
// bend does not.
struct BendFactor {
    double alpha_max = 1, crouch = 0;
};
BendFactor FindBendFactor(const CharacterRig& rig, const Pose& walk, double yaw, const BendPose& b,
                          double limit) {
    auto head_top = [&](double alpha) {
        return HeadTopHeight(rig, Compose(rig, walk, yaw, *b.pose, b.rel, alpha));
    };
    double lo = 0, hi = 1;
    if (head_top(1.0) <= limit) {
        for (int it = 0; it < 30; ++it) {
            const double mid = 0.5 * (lo + hi);
            (head_top(mid) <= limit ? hi : lo) = mid;
        }
    }
    return {hi, std::max(0.0, head_top(hi) - limit)};
}

// How far the head leads the hips along the heading, bent over (metres).
double HeadLead(const CharacterRig& rig, const Pose& walk, double yaw, const BendPose& b,
                double alpha) {
    Eigen::Matrix3Xd joints;
    PoseJointPositions(*rig.skeleton, Compose(rig, walk, yaw, *b.pose, b.rel, alpha), joints);
    const Eigen::Vector3d forward = YawRotation(yaw) * Eigen::Vector3d::UnitZ();
    return std::max(0.0,
                    (joints.col(rig.parts[mocap::BodyPart::kHead]) - joints.col(0)).dot(forward) *
                        rig.unit_to_m);
}

// The walk's frames bent by `depth` of the full bend, the pelvis sunk by as much of the
// crouch. The knees bend for it: the feet stay where locomotion put them (lowering the root
// alone would sink them into the floor).
void AppendBentFrames(const CharacterRig& rig, const std::vector<SynthFrame>& walk,
                      const FilePath& path, double s_from, double step, const BendPose& b,
                      const BendFactor& factor, const std::vector<double>& depth,
                      std::vector<SynthFrame>& out) {
    Eigen::Matrix3Xd joints;
    for (size_t i = 0; i < walk.size(); ++i) {
        const double s = s_from + static_cast<int>(i) * step;
        const double u = depth[i];
        SynthFrame f = walk[i];
        f.pose = Compose(rig, f.pose, path.At(s).yaw, *b.pose, b.rel, factor.alpha_max * u);
        if (factor.crouch * u > 0) {
            PoseJointPositions(*rig.skeleton, f.pose, joints);
            f.pose.root_position.y() -= factor.crouch * u;
            for (int side = 0; side < 2; ++side)
                SolveLegIk(rig, f.pose, side, joints.col(rig.ankle[static_cast<size_t>(side)]),
                           1.0);
        }
        out.push_back(std::move(f));
    }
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
    // 1. The bend example closest in depth.
    const BendPose b = ClosestBend(bends, deepest);
    // 2. Walk through the piece; the legs and root come from locomotion.
    std::vector<SynthFrame> walk;
    ControllerReport walk_report;
    const int n = RunLocomotion(blender, path, req.s_from, req.s_to, req.speed_mps, fps, phase,
                                walk, walk_report);
    for (const auto& [clip, w] : walk_report.clips) report.clips[clip] += w;
    for (const std::string& note : walk_report.notes) report.notes.push_back(note);
    const double step = (req.s_to - req.s_from) / n;
    // 3. The bend factor for the head to clear the obstacle at the deepest frame.
    const size_t k = static_cast<size_t>(
        std::clamp(static_cast<int>(std::lround((deepest_s - req.s_from) / step)), 0, n - 1));
    const double limit = req.head_limit_m / rig.unit_to_m - 0.03 / rig.unit_to_m;
    const double yaw_k = path.At(req.s_from + k * step).yaw;
    const BendFactor factor = FindBendFactor(rig, walk[k].pose, yaw_k, b, limit);
    // 4. Compose every frame, following the planner's head profile. Bent over, the head leads
    //    the hips by `lead`; the whole span from hips to head must be low enough, so each frame
    //    bends as deep as the planner asks anywhere in that span.
    const double lead = HeadLead(rig, walk[k].pose, yaw_k, b, factor.alpha_max);
    std::vector<double> depth(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
        const double drop = DropAhead(req.head_drop_m, req.s_from + i * step, lead);
        depth[static_cast<size_t>(i)] = deepest > 0 ? std::clamp(drop / deepest, 0.0, 1.0) : 0.0;
    }
    depth = SmoothAbove(depth);
    RaiseWhereTheHeadHits(rig, walk, path, req, *b.pose, b.rel, factor.alpha_max, factor.crouch,
                          lead, deepest, step, depth);
    AppendBentFrames(rig, walk, path, req.s_from, step, b, factor, depth, out);
    const SourceMotion& m = *b.source->motion;
    report.clips[m.clip + (m.mirrored ? ":mirrored" : "")] += factor.alpha_max;
    report.notes.push_back(fmt::format(
        "upper body from bend example {} frame {} (head drop {:.2f} m) at factor {:.2f}, "
        "pelvis lowered {:.3f} m, for a head limit of {:.2f} m; the head leads the hips "
        "by {:.2f} m",
        m.clip, b.peak, b.source->params.bend_depth_m, factor.alpha_max,
        factor.crouch * rig.unit_to_m, req.head_limit_m, lead));
}

}  // namespace mocapnav::synthesis
