#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "anim/sequence_smoothing.h"
#include "core/error.h"
#include "synthesis/events/event_source.h"
#include "synthesis/events/jump_controller.h"
#include "synthesis/frames/synth_frame.h"

namespace mocapnav::synthesis {
namespace {

constexpr double kAroundFlightS = 0.45;  // steps kept before take-off and after landing

Pose ClipPose(const SourceMotion& m, double frame) {
    const int n = m.num_frames();
    const double x = std::clamp(frame, 0.0, static_cast<double>(n - 1));
    const int i = std::min(static_cast<int>(x), n - 2);
    return Interpolate(m.poses[static_cast<size_t>(i)], m.poses[static_cast<size_t>(i + 1)], x - i);
}

bool Airborne(const SourceMotion& m, double frame) {
    const auto& c = m.contacts[static_cast<size_t>(
        std::clamp<long>(std::lround(frame), 0, m.num_frames() - 1))];
    return !c[0] && !c[1];
}

Eigen::Quaterniond Unface(const SourceMotion& m, int first, int last) {
    double sx = 0, sz = 0;
    for (int f = first; f <= last; ++f) {
        const double y = FacingYaw(m.poses[static_cast<size_t>(f)].rotations[0]);
        sx += std::sin(y);
        sz += std::cos(y);
    }
    return YawRotation(-std::atan2(sx, sz));
}

// The clip's forward step (m) from frame a to frame b, in its own facing.
double Forward(const CharacterRig& rig, const SourceMotion& m, const Eigen::Quaterniond& unface,
               double a, double b) {
    return std::max(0.0,
                    (unface * (ClipPose(m, b).root_position - ClipPose(m, a).root_position)).z() *
                        rig.unit_to_m);
}

// How far the feet on the ground at clip frame `f` reach along the clip's facing from the
// root (m): their foremost point when `front`, else their rearmost (negative: behind it).
double GroundFootReach(const CharacterRig& rig, const SourceMotion& m,
                       const Eigen::Quaterniond& unface, int f, bool front) {
    const Pose pose = ClipPose(m, f);
    Eigen::Matrix3Xd p;
    PoseJointPositions(*rig.skeleton, pose, p);
    const auto& c = m.contacts[static_cast<size_t>(std::clamp(f, 0, m.num_frames() - 1))];
    double reach = front ? -1e300 : 1e300;
    for (int side = 0; side < 2; ++side) {
        if ((c[0] || c[1]) && !c[static_cast<size_t>(side)]) continue;
        for (int j : rig.FootPoints(side)) {
            const double d = (unface * (p.col(j) - pose.root_position)).z() * rig.unit_to_m;
            reach = front ? std::max(reach, d) : std::min(reach, d);
        }
    }
    return reach;
}

// The lowest point of the feet over the obstacle (within `reach` of it along the path).
double LowestFootOver(const CharacterRig& rig, const Pose& pose, const PathPoint& obstacle,
                      double reach) {
    Eigen::Matrix3Xd p;
    PoseJointPositions(*rig.skeleton, pose, p);
    const Eigen::Vector3d along = YawRotation(obstacle.yaw) * Eigen::Vector3d::UnitZ();
    double lowest = std::numeric_limits<double>::infinity();
    auto consider = [&](int j) {
        if (std::abs((p.col(j) - obstacle.position).dot(along)) * rig.unit_to_m <= reach)
            lowest = std::min(lowest, p(1, j));
    };
    for (int side = 0; side < 2; ++side)
        for (int j : rig.FootPoints(side)) consider(j);
    return lowest;
}

// Smooths the speed of the progress `s` along the path (a Gaussian of 2 frames over its
// steps), keeping its ends and, by a bump that is flat at both ends and at the peak, the
// frame `peak` over the obstacle: the clip's ground steps and the flight's even spread
// differ at take-off and landing, and a speed that changes in one frame steps the pelvis.
void SmoothProgress(std::vector<double>& s, size_t peak, double peak_s) {
    const size_t n = s.size();
    if (n < 3 || peak == 0 || peak + 1 >= n) return;
    constexpr int kRadius = 5;
    constexpr double kSigma = 2.0;
    std::vector<double> steps(n - 1);
    for (size_t i = 1; i < n; ++i) steps[i - 1] = s[i] - s[i - 1];
    const std::vector<double> smooth = GaussianSmooth(steps, kRadius, kSigma);
    double total = 0;
    for (double d : smooth) total += d;
    const double scale = total > 0 ? (s[n - 1] - s[0]) / total : 1.0;
    for (size_t i = 1; i < n; ++i) s[i] = s[i - 1] + smooth[i - 1] * scale;
    const double shift = peak_s - s[peak];
    for (size_t i = 1; i + 1 < n; ++i) {
        const double u = i <= peak
                             ? static_cast<double>(i) / static_cast<double>(peak)
                             : static_cast<double>(n - 1 - i) / static_cast<double>(n - 1 - peak);
        s[i] += shift * std::sin(0.5 * M_PI * u) * std::sin(0.5 * M_PI * u);
    }
}

// The example closest in speed and in how high it lifts the feet over the obstacle.
const EventSource* ClosestJump(const std::vector<EventSource>& jumps, const JumpRequest& req) {
    const double needed_rise = req.clearance_m + 0.08;
    const EventSource* best = nullptr;
    double best_score = 1e300;
    for (const EventSource& e : jumps) {
        const double score = std::abs(e.params.speed_mps - req.speed_mps) / 0.5 +
                             std::abs(e.params.jump_height_feet_m - needed_rise) / 0.1;
        if (score < best_score) {
            best_score = score;
            best = &e;
        }
    }
    return best;
}

}  // namespace

JumpPlan PlanJump(const CharacterRig& rig, const std::vector<EventSource>& jumps,
                  const JumpRequest& req, double min_flight_m) {
    MOCAPNAV_CHECK(!jumps.empty(), "no jump example can drive the character");
    JumpPlan plan;
    plan.source = ClosestJump(jumps, req);
    const SourceMotion& m = *plan.source->motion;
    const motiondb::ExampleWindow& w = plan.source->window;
    int peak = w.peak >= 0 ? w.peak : (w.first + w.last) / 2;
    int a = peak, b = peak;
    while (a > w.first && Airborne(m, a - 1)) --a;
    while (b < w.last && Airborne(m, b + 1)) ++b;
    const int around = static_cast<int>(std::lround(kAroundFlightS * m.fps));
    const int lead_in = static_cast<int>(std::lround(req.lead_in_s * m.fps));
    plan.first = std::max(w.first, a - around - lead_in);
    plan.last = std::min(w.last, b + around);
    plan.peak = peak;
    const Eigen::Quaterniond unface = Unface(m, w.first, w.last);
    // Each half keeps its steps on the ground; its part of the flight spans at least half the
    // minimum, so the take-off is before the obstacle and the landing past it.
    auto half = [&](int from, int to, double min_air) {
        double ground = 0, air = 0;
        for (int f = from; f < to; ++f)
            (Airborne(m, f + 0.5) ? air : ground) += Forward(rig, m, unface, f, f + 1);
        return ground + std::max({air, 0.5 * min_flight_m, min_air});
    };
    // The take-off foot stays before the obstacle's near face and the landing foot comes down
    // past its far one: the flight then spans the obstacle whatever its depth and angle.
    auto flight_half = [&](int ground_frame, bool before) {
        const double foot = GroundFootReach(rig, m, unface, ground_frame, before);
        return req.reach_m + (before ? foot : -foot);
    };
    plan.before_m =
        half(static_cast<int>(plan.first), peak, a > w.first ? flight_half(a - 1, true) : 0.0);
    plan.after_m =
        half(peak, static_cast<int>(plan.last), b < w.last ? flight_half(b + 1, false) : 0.0);
    return plan;
}

namespace {

// Arc length at frames [a, b] from `from` to `to`: ground frames keep the clip's steps (shrunk
// if the half is shorter than them); the flight covers the rest, evenly.
void FillProgress(const SourceMotion& m, const std::vector<double>& clip_frame,
                  const std::vector<double>& step, size_t a, size_t b, double from, double to,
                  std::vector<double>& s) {
    double ground = 0;
    int air = 0;
    for (size_t i = a + 1; i <= b; ++i) {
        if (Airborne(m, clip_frame[i])) {
            ++air;
        } else {
            ground += step[i];
        }
    }
    const double total = to - from;
    const double in_air = air > 0 ? std::max(0.0, total - ground) : 0.0;
    const double ground_scale = ground > 0 ? std::min(1.0, (total - in_air) / ground) : 0.0;
    const double spread =
        air > 0 ? 0.0 : std::max(0.0, total - ground) / static_cast<double>(b - a);
    s[a] = from;
    for (size_t i = a + 1; i <= b; ++i) {
        const double d =
            Airborne(m, clip_frame[i]) ? in_air / air : step[i] * ground_scale + spread;
        s[i] = s[i - 1] + d;
    }
}

// The clip's poses at `clip_frame` placed along the path at arc lengths `s`, with its contacts.
std::vector<SynthFrame> PlaceJumpFrames(const SourceMotion& m, const FilePath& path,
                                        const Eigen::Quaterniond& unface,
                                        const std::vector<double>& clip_frame,
                                        const std::vector<double>& s) {
    std::vector<SynthFrame> frames(clip_frame.size());
    for (size_t i = 0; i < frames.size(); ++i) {
        const PathPoint p = path.At(s[i]);
        Pose pose = ClipPose(m, clip_frame[i]);
        pose.rotations[0] = YawRotation(p.yaw) * unface * pose.rotations[0];
        pose.root_position =
            Eigen::Vector3d(p.position.x(), pose.root_position.y(), p.position.z());
        frames[i].pose = std::move(pose);
        const auto& c = m.contacts[static_cast<size_t>(
            std::clamp<long>(std::lround(clip_frame[i]), 0, m.num_frames() - 1))];
        frames[i].contact = {c[0] ? 1.0 : 0.0, c[1] ? 1.0 : 0.0};
    }
    return frames;
}

// Lifts the flight (frames around `k`, the peak) when the feet over the obstacle would not
// clear it, spread over the flight and a little of the take-off and landing around it.
// Returns the lift (file units).
double LiftFlight(const CharacterRig& rig, const SourceMotion& m,
                  const std::vector<double>& clip_frame, size_t k, const FilePath& path,
                  const JumpRequest& req, std::vector<SynthFrame>& frames) {
    const double needed = (req.clearance_m + 0.05) / rig.unit_to_m;
    const PathPoint obstacle = path.At(req.obstacle_s_m);
    double deficit = 0;
    for (const SynthFrame& f : frames)
        deficit = std::max(deficit, needed - LowestFootOver(rig, f.pose, obstacle, req.reach_m));
    size_t a = k, b = k;
    while (a > 0 && Airborne(m, clip_frame[a - 1])) --a;
    while (b + 1 < frames.size() && Airborne(m, clip_frame[b + 1])) ++b;
    if (deficit <= 0) return deficit;
    const size_t lo = a > 2 ? a - 2 : 0, hi = std::min(frames.size() - 1, b + 2);
    for (size_t i = lo; i <= hi; ++i) {
        const double u = hi > lo ? static_cast<double>(i - lo) / static_cast<double>(hi - lo) : 0.5;
        frames[i].pose.root_position.y() += deficit * std::sin(M_PI * u) * std::sin(M_PI * u);
    }
    return deficit;
}

}  // namespace

void RunJump(const CharacterRig& rig, const JumpPlan& plan, const FilePath& path,
             const JumpRequest& req, double s_from, double s_to, double fps,
             std::vector<SynthFrame>& out, ControllerReport& report) {
    const SourceMotion& m = *plan.source->motion;
    const int n =
        std::max(3, static_cast<int>(std::lround((plan.last - plan.first) / m.fps * fps)) + 1);
    std::vector<double> clip_frame(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i)
        clip_frame[static_cast<size_t>(i)] = plan.first + (plan.last - plan.first) * i / (n - 1.0);
    const size_t k = static_cast<size_t>(std::clamp(
        static_cast<int>(std::lround((plan.peak - plan.first) / m.fps * fps)), 1, n - 2));
    const Eigen::Quaterniond unface =
        Unface(m, plan.source->window.first, plan.source->window.last);
    // Progress: each half advances with the clip's steps; what it lacks is added in the air.
    std::vector<double> step(static_cast<size_t>(n), 0.0);
    for (size_t i = 1; i < step.size(); ++i)
        step[i] = Forward(rig, m, unface, clip_frame[i - 1], clip_frame[i]);
    std::vector<double> s(static_cast<size_t>(n));
    FillProgress(m, clip_frame, step, 0, k, s_from, req.obstacle_s_m, s);
    FillProgress(m, clip_frame, step, k, static_cast<size_t>(n - 1), req.obstacle_s_m, s_to, s);
    SmoothProgress(s, k, req.obstacle_s_m);
    std::vector<SynthFrame> frames = PlaceJumpFrames(m, path, unface, clip_frame, s);
    const double deficit = LiftFlight(rig, m, clip_frame, k, path, req, frames);
    for (SynthFrame& f : frames) out.push_back(std::move(f));
    report.clips[m.clip + (m.mirrored ? ":mirrored" : "")] = 1.0;
    report.notes.push_back(fmt::format(
        "jump example {} frames {:.0f}-{:.0f} (feet rise {:.2f} m at {:.2f} m/s), covering "
        "{:.2f} m; flight lifted {:.3f} m to clear {:.2f} m",
        m.clip, plan.first, plan.last, plan.source->params.jump_height_feet_m,
        plan.source->params.speed_mps, s_to - s_from, deficit * rig.unit_to_m, req.clearance_m));
}

}  // namespace mocapnav::synthesis
