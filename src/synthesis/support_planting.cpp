#include "synthesis/support_planting.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <span>

#include "synthesis/foot_ik.h"
#include "synthesis/quality_metrics.h"
#include "synthesis/rotation_vector.h"
#include "synthesis/sequence_smoothing.h"

namespace mocapnav::synthesis {
namespace {

// Targets (file frame) of one support point over frames, where `set`: kRest where it rests,
// kCarried where a rest's correction is carried or faded. A knee takes only x and z.
constexpr char kRest = 1, kCarried = 2;
struct PointTargets {
    std::vector<Eigen::Vector3d> at;
    std::vector<char> set;
    std::vector<double> lift_m;  // over the floor, stepping from one rest to the next
};

// `surface[f]`: the point's capsule surface height above its resting height (NaN where the
// frame is not crawling); `at[f]` its position. A rest holds the point at its mean x, z; its
// height stays the frame's (a wrist settling onto the floor; held at its lowest from the
// start, the wrist swept along the floor as it left and arrived: the arms' slide 0.010 ->
// 0.056 m/s).
// With `step` (a hand), a lift of a second or less goes from one spot to the next as a swing
// foot does, over the floor (`lift_m`), not along it: the performer's hands dragged along the
// floor between rests, and, carried with the clip, so did the character's (0.02 m/s).
// `place`, where given, moves a rest's spot (frames a..b, at the mean) where it must be.
using PlaceRest = std::function<Eigen::Vector3d(int a, int b, const Eigen::Vector3d& mean)>;
PointTargets PlanPoint(const std::vector<double>& surface, const std::vector<Eigen::Vector3d>& at,
                       int carry, int fade, bool step, const PlaceRest& place) {
    constexpr double kStepLiftM = 0.08;
    // A point rests within 3 cm of its resting height: a little above the 2.5 cm within which
    // foot skating counts it, so it is held through every frame the measure counts.
    constexpr double kDown = 0.03;  // m
    const int n = static_cast<int>(surface.size());
    PointTargets out{std::vector<Eigen::Vector3d>(surface.size(), Eigen::Vector3d::Zero()),
                     std::vector<char>(surface.size(), 0), std::vector<double>(surface.size(), 0)};
    std::vector<std::pair<int, int>> rests;
    for (int f = 0; f < n;) {
        if (!(surface[static_cast<size_t>(f)] < kDown)) {
            ++f;
            continue;
        }
        int e = f;
        while (e + 1 < n && surface[static_cast<size_t>(e + 1)] < kDown) ++e;
        if (e - f >= 2) rests.emplace_back(f, e);  // a touch of a frame or two is no rest
        f = e + 1;
    }
    for (const auto& [a, b] : rests) {
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (int k = a; k <= b; ++k) mean += at[static_cast<size_t>(k)];
        mean /= b - a + 1;
        if (place) mean = place(a, b, mean);
        for (int k = a; k <= b; ++k) {
            out.at[static_cast<size_t>(k)] = mean;
            out.at[static_cast<size_t>(k)].y() = at[static_cast<size_t>(k)].y();
            out.set[static_cast<size_t>(k)] = kRest;
        }
    }
    // Between rests: the correction carries across a lift, or fades out where the point stays
    // up longer (or the crawl ends).
    auto offset = [&](int k) -> Eigen::Vector3d {
        return out.at[static_cast<size_t>(k)] - at[static_cast<size_t>(k)];
    };
    for (size_t i = 0; i <= rests.size(); ++i) {
        const int from = i == 0 ? -1 : rests[i - 1].second;
        const int to = i == rests.size() ? n : rests[i].first;
        const Eigen::Vector3d o_out = from >= 0 ? offset(from) : Eigen::Vector3d::Zero();
        const Eigen::Vector3d o_in = to < n ? offset(to) : Eigen::Vector3d::Zero();
        const bool joined = from >= 0 && to < n && to - from <= carry;
        for (int k = from + 1; k < to; ++k) {
            const size_t j = static_cast<size_t>(k);
            out.set[j] = kCarried;
            if (step && joined) {
                const double u = static_cast<double>(k - from) / (to - from);
                const double along = u * u * u * (u * (6 * u - 15) + 10);  // no speed at either end
                out.at[j] =
                    out.at[static_cast<size_t>(from)] +
                    along * (out.at[static_cast<size_t>(to)] - out.at[static_cast<size_t>(from)]);
                out.at[j].y() = at[j].y();
                out.lift_m[j] = kStepLiftM * std::sin(std::numbers::pi * u);
                continue;
            }
            out.at[j] = at[j] + CarriedOffset(k, from, to, o_out, o_in, joined, fade);
        }
    }
    return out;
}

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

// Where one support point rests over the frames (`p`: joint positions, file units): empty
// when no frame is crawling (pelvis below `crawl_pelvis_m`).
PointTargets PlanSupport(const CharacterRig& rig, const std::vector<Eigen::Matrix3Xd>& p, int j,
                         bool arm, double radius_m, double fps, double crawl_pelvis_m,
                         const PlaceRest& place = {}) {
    const size_t n = p.size();
    const int carry = static_cast<int>(std::lround(1.0 * fps));  // a crawl's lift, at most
    const int fade = std::max(2, static_cast<int>(std::lround(0.2 * fps)));
    std::vector<double> surface(n);
    std::vector<Eigen::Vector3d> at(n);
    std::vector<double> sorted;
    for (size_t f = 0; f < n; ++f) {
        const bool crawling = p[f](1, 0) * rig.unit_to_m < crawl_pelvis_m;
        // A wrist or knee under the floor is lifted onto it (PlantWrist, PlantKnee), so rests
        // wherever it is under or on it.
        const double h = p[f](1, j) * rig.unit_to_m - radius_m;
        surface[f] = !crawling ? std::nan("") : std::max(0.0, h);
        at[f] = p[f].col(j);  // a wrist under the floor is put on it
        if (arm) at[f].y() = std::max(at[f].y(), radius_m / rig.unit_to_m);
        if (crawling) sorted.push_back(surface[f]);
    }
    if (sorted.size() < 3) return {};
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 20),
                     sorted.end());
    const double rest = sorted[sorted.size() / 20];
    if (rest > 0.03)
        return {std::vector<Eigen::Vector3d>(n), std::vector<char>(n, 0),
                std::vector<double>(n, 0)};
    for (double& h : surface) h -= rest;  // else never on the floor: nothing to hold
    // Nor does a point rest that sweeps past faster than this under or near the floor (a knee
    // drawn up while lying, the performer's knee under the character's floor), nor a hand
    // over a run of such frames that carries it on more than 5 cm (the performer dragged a
    // hand 0.5 m forward along the floor: held through it as one rest, it stayed 0.5 m behind
    // for 2.5 s, then let go in a frame). A hand's shorter flicks stay in its rest.
    constexpr double kRestMaxMps = 0.5, kHandMoveM = 0.05;
    auto fast = [&](size_t f) {
        const Eigen::Vector3d d = at[f + 1] - at[f];
        return std::hypot(d.x(), d.z()) * rig.unit_to_m * fps > kRestMaxMps;
    };
    for (size_t f = 0; f + 1 < n;) {
        if (!fast(f)) {
            ++f;
            continue;
        }
        size_t e = f;  // the run of fast steps f..e, and how far it carries the point
        double moved = 0;
        for (; e + 1 < n && fast(e); ++e) {
            const Eigen::Vector3d d = at[e + 1] - at[e];
            moved += std::hypot(d.x(), d.z()) * rig.unit_to_m;
        }
        if (!arm || moved > kHandMoveM) {
            for (size_t k = f; k <= e; ++k)
                if (!std::isnan(surface[k])) surface[k] = std::max(surface[k], 1.0);
        }
        f = e + 1;
    }
    return PlanPoint(surface, at, carry, fade, arm, place);
}

// A hand's rest spot moved out from under the shoulder, as little as lets the elbow stay on
// the floor through the rest: lying flat (the shoulder 16 cm up), the character's arm, longer
// than the performer's, cannot fold between the shoulder and a hand under it, and the elbow
// went 4 cm under the floor.
PlaceRest RoomToFoldTheArm(const CharacterRig& rig, const SupportChain& chain,
                           const std::vector<Eigen::Matrix3Xd>& p,
                           const std::vector<double>& radius) {
    const auto [shoulder, elbow, wrist] = chain.joints;
    const double upper = (p[0].col(elbow) - p[0].col(shoulder)).norm();
    const double fore = (p[0].col(wrist) - p[0].col(elbow)).norm();
    const double wrist_y = radius[static_cast<size_t>(wrist)] / rig.unit_to_m;
    const double elbow_y = radius[static_cast<size_t>(elbow)] / rig.unit_to_m;
    // Whether some elbow on the circle the two bones allow is over the floor, with room to
    // spare (else the swing onto the floor is half a turn).
    constexpr double kFoldMarginM = 0.03;
    auto folds = [&](const Eigen::Vector3d& s, const Eigen::Vector3d& w) {
        const Eigen::Vector3d sw = w - s;
        const double d = sw.norm();
        if (d >= upper + fore || d < 1e-9) return true;  // straight: the IK reaches as it can
        const Eigen::Vector3d a = sw / d;
        const double along = (d * d + upper * upper - fore * fore) / (2 * d);
        const double r = std::sqrt(std::max(0.0, upper * upper - along * along));
        return s.y() + a.y() * along + r * std::sqrt(std::max(0.0, 1 - a.y() * a.y())) >=
               elbow_y + kFoldMarginM / rig.unit_to_m;
    };
    return [=, &p](int a, int b, const Eigen::Vector3d& mean) {
        constexpr double kStepM = 0.01, kMostM = 0.25;
        Eigen::Vector3d spot = mean;
        for (double moved = 0; moved <= kMostM; moved += kStepM) {
            int stuck = -1;
            for (int k = a; k <= b && stuck < 0; ++k) {
                Eigen::Vector3d w = spot;
                w.y() = std::max(p[static_cast<size_t>(k)](1, wrist), wrist_y);
                if (!folds(p[static_cast<size_t>(k)].col(shoulder), w)) stuck = k;
            }
            if (stuck < 0) return spot;
            Eigen::Vector3d out = spot - p[static_cast<size_t>(stuck)].col(shoulder);
            out.y() = 0;
            if (out.norm() < 1e-9) return spot;
            spot += out.normalized() * (kStepM / rig.unit_to_m);
        }
        return spot;
    };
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

// How far above the floor a support point keeps while it sweeps along (as a swinging foot
// does, FootIk's swing clearance): 0 up to 0.25 m/s, 2.5 cm from 0.75 m/s, at the speed it
// moves once planted (`t`'s targets where set, else the clip's `p`: a point carried from one
// rest to the next moves faster than the clip's; at the clip's speed the knees slid 0.0068
// m/s on walk-crawl-walk, 0.0059 at this one). The performer drew the knee up under the
// character's floor while lying; on the floor it would drag.
double SweepClearance(const CharacterRig& rig, const std::vector<Eigen::Matrix3Xd>& p,
                      const PointTargets& t, int j, size_t f, double fps) {
    const size_t a = f > 0 ? f - 1 : f, b = std::min(p.size() - 1, f + 1);
    if (a == b) return 0;
    auto at = [&](size_t k) -> Eigen::Vector3d { return t.set[k] ? t.at[k] : p[k].col(j); };
    const Eigen::Vector3d d = at(b) - at(a);
    const double mps = std::hypot(d.x(), d.z()) * rig.unit_to_m * fps / static_cast<double>(b - a);
    return 0.025 * std::clamp((mps - 0.25) / 0.5, 0.0, 1.0);
}

// The hand turned up about the wrist, just enough that none of its joints (fingers, thumb) is
// under the floor, or within `clearance_m` of it; its new world orientation. Kept at the
// clip's orientation on this character's longer forearm, the fingertips went 5-8 cm into the
// floor.
Eigen::Quaterniond LiftFingersOntoFloor(const CharacterRig& rig, int wrist,
                                        const std::vector<double>& radius, double clearance_m,
                                        Pose& pose) {
    const mocap::Skeleton& s = *rig.skeleton;
    Eigen::Matrix3Xd q;
    std::vector<Eigen::Quaterniond> world;
    // Each turn puts the lowest joint exactly on the floor; another may then be lowest.
    for (int pass = 0; pass < 3; ++pass) {
        PoseJointPositions(s, pose, q);
        PoseJointRotations(s, pose, world);
        int lowest = -1;
        double depth = 1e-9;  // file units under the floor
        std::vector<int> stack = s.Children(wrist);
        while (!stack.empty()) {
            const int j = stack.back();
            stack.pop_back();
            for (int c : s.Children(j)) stack.push_back(c);
            const double d =
                (radius[static_cast<size_t>(j)] + clearance_m) / rig.unit_to_m - q(1, j);
            if (d > depth) {
                depth = d;
                lowest = j;
            }
        }
        if (lowest < 0) break;
        // The lowest joint on its circle about the wrist, in the vertical plane through it,
        // raised to the floor (or as far as the circle reaches).
        const Eigen::Vector3d from = q.col(lowest) - q.col(wrist);
        const Eigen::Vector3d across(from.x(), 0, from.z());
        const double length = from.norm(), y = std::min(from.y() + depth, length);
        if (across.norm() < 1e-9 * length) break;
        const Eigen::Vector3d to =
            across.normalized() * std::sqrt(length * length - y * y) + Eigen::Vector3d(0, y, 0);
        const Eigen::Quaterniond hand =
            (Eigen::Quaterniond::FromTwoVectors(from, to) * world[static_cast<size_t>(wrist)])
                .normalized();
        pose.rotations[static_cast<size_t>(wrist)] =
            (world[static_cast<size_t>(s.parent(wrist))].inverse() * hand).normalized();
    }
    PoseJointRotations(s, pose, world);
    return world[static_cast<size_t>(wrist)];
}

// The hand's world orientation over the frames. Through each rest it is held (the clip's hand
// turns on the floor, sweeping the fingers along it) at the clip's orientation on the rest's
// first frame, turned up so that the fingers lie on the floor with the wrist on its spot where
// it gets lowest (turned up on the first frame, the wrist still 15 cm up as the body went
// down, the fingers then sank 1-7 cm into the floor with it).
// Between rests the turn is carried across a lift or eased out and in over `fade` frames, as
// the spot's correction is (turned up only once the rest began, in one frame, the hand
// snapped by up to 60 degrees).
std::vector<Eigen::Quaterniond> PlanHandTurns(const CharacterRig& rig, const SupportChain& chain,
                                              const PointTargets& t,
                                              const std::vector<double>& radius,
                                              std::span<const SynthFrame> frames, int carry,
                                              int fade) {
    const mocap::Skeleton& s = *rig.skeleton;
    const int wrist = chain.joints[2];
    const int n = static_cast<int>(frames.size());
    std::vector<Eigen::Quaterniond> clip(frames.size()), world;
    for (size_t f = 0; f < frames.size(); ++f) {
        PoseJointRotations(s, frames[f].pose, world);
        clip[f] = world[static_cast<size_t>(wrist)];
    }
    std::vector<Eigen::Quaterniond> out = clip, held;
    std::vector<std::pair<int, int>> rests;
    for (int f = 0; f < n; ++f) {
        if (t.set[static_cast<size_t>(f)] != kRest) continue;
        int e = f;
        while (e + 1 < n && t.set[static_cast<size_t>(e + 1)] == kRest) ++e;
        rests.emplace_back(f, e);
        // Turned up where the wrist gets lowest: where the arm cannot yet reach the spot (the
        // body still going down), the held hand would sink with the wrist.
        Pose lowest;
        double lowest_y = 1e300;
        for (int k = f; k <= e; ++k) {
            Pose pose = frames[static_cast<size_t>(k)].pose;
            Eigen::Vector3d spot = t.at[static_cast<size_t>(k)];
            spot.y() = std::max(spot.y(), radius[static_cast<size_t>(wrist)] / rig.unit_to_m);
            SolveTwoBoneIk(s, pose, chain.joints, spot, 1.0, &clip[static_cast<size_t>(f)],
                           0.0);  // as PlantWrist
            Eigen::Matrix3Xd q;
            PoseJointPositions(s, pose, q);
            if (q(1, wrist) < lowest_y - 1e-9) {
                lowest_y = q(1, wrist);
                lowest = std::move(pose);
            }
        }
        held.push_back(LiftFingersOntoFloor(rig, wrist, radius, 0.0, lowest));
        for (int k = f; k <= e; ++k) out[static_cast<size_t>(k)] = held.back();
        f = e;
    }
    for (size_t i = 0; i <= rests.size(); ++i) {
        const int from = i == 0 ? -1 : rests[i - 1].second;
        const int to = i == rests.size() ? n : rests[i].first;
        const Eigen::Vector3d o_out =
            from >= 0 ? Log(held[i - 1] * clip[static_cast<size_t>(from)].inverse())
                      : Eigen::Vector3d::Zero();
        const Eigen::Vector3d o_in = to < n ? Log(held[i] * clip[static_cast<size_t>(to)].inverse())
                                            : Eigen::Vector3d::Zero();
        const bool joined = from >= 0 && to < n && to - from <= carry;
        for (int k = from + 1; k < to; ++k) {
            out[static_cast<size_t>(k)] =
                (Exp(CarriedOffset(k, from, to, o_out, o_in, joined, fade)) *
                 clip[static_cast<size_t>(k)])
                    .normalized();
        }
    }
    return out;
}

// The arm turned by `angle` about the line from the shoulder to the wrist, the wrist and hand
// staying where they are.
void SwivelArm(const mocap::Skeleton& s, const SupportChain& chain, double angle, Pose& pose) {
    const auto [shoulder, elbow, wrist] = chain.joints;
    if (std::abs(angle) < 1e-12) return;
    Eigen::Matrix3Xd q;
    PoseJointPositions(s, pose, q);
    const Eigen::Vector3d a = q.col(wrist) - q.col(shoulder);
    if (a.norm() < 1e-9) return;
    std::vector<Eigen::Quaterniond> world;
    PoseJointRotations(s, pose, world);
    const Eigen::Quaterniond hand = world[static_cast<size_t>(wrist)];
    const Eigen::Quaterniond turned = Eigen::Quaterniond(Eigen::AngleAxisd(angle, a.normalized())) *
                                      world[static_cast<size_t>(shoulder)];
    pose.rotations[static_cast<size_t>(shoulder)] =
        (world[static_cast<size_t>(s.parent(shoulder))].inverse() * turned).normalized();
    PoseJointRotations(s, pose, world);
    pose.rotations[static_cast<size_t>(wrist)] =
        (world[static_cast<size_t>(elbow)].inverse() * hand).normalized();
}

// The swing about the line from the shoulder to the wrist, the least that puts the elbow on
// the floor (or `clearance_m` over it), the wrist and hand staying where they are. Both ends
// low, the two-bone IK (and the clip) left the elbow up to 5 cm under the floor. Where that
// line is upright (lying flat, the hand under the shoulder) every swing leaves the elbow as
// low: 0.
double FloorSwing(const CharacterRig& rig, const SupportChain& chain,
                  const std::vector<double>& radius, double clearance_m, const Pose& pose) {
    const mocap::Skeleton& s = *rig.skeleton;
    const auto [shoulder, elbow, wrist] = chain.joints;
    Eigen::Matrix3Xd q;
    PoseJointPositions(s, pose, q);
    const double floor_y = (radius[static_cast<size_t>(elbow)] + clearance_m) / rig.unit_to_m;
    if (q(1, elbow) >= floor_y) return 0;
    const Eigen::Vector3d a = (q.col(wrist) - q.col(shoulder)).normalized();
    const Eigen::Vector3d e = q.col(elbow) - q.col(shoulder);
    const Eigen::Vector3d u = e - a * a.dot(e), v = a.cross(u);
    // The elbow's height over the swing: k + amp cos(angle - phase).
    const double k = q(1, shoulder) + a.y() * a.dot(e), amp = std::hypot(u.y(), v.y());
    if (amp < 1e-9) return 0;
    const double phase = std::atan2(v.y(), u.y());
    const double reach = std::acos(std::clamp((floor_y - k) / amp, -1.0, 1.0));
    auto wrap = [](double x) { return std::remainder(x, 2 * std::numbers::pi); };
    const double a1 = wrap(phase - reach), a2 = wrap(phase + reach);
    return std::abs(a1) < std::abs(a2) ? a1 : a2;
}

void SwivelElbowOffFloor(const CharacterRig& rig, const SupportChain& chain,
                         const std::vector<double>& radius, double clearance_m, Pose& pose) {
    // A swing of more than 45 degrees is given up gradually, none from 90: the line nearly
    // upright, a few millimetres of lift took the elbow half round the wrist, and back (at
    // 9 m/s). From 30 degrees, an elbow passing under a low shoulder went 3 cm under the floor.
    constexpr double kGiveUpFrom = std::numbers::pi / 4;
    const double angle = FloorSwing(rig, chain, radius, clearance_m, pose);
    const double give_up = std::clamp((std::abs(angle) - kGiveUpFrom) / kGiveUpFrom, 0.0, 1.0);
    SwivelArm(*rig.skeleton, chain, angle * (1 - SmoothStep(give_up)), pose);
}

// Where a wrist goes at frame f: its spot, or where the clip had it (`before`), never under
// the floor, and `clearance_m` over it where it does not rest (a hand moved on along the
// floor is lifted, as a sweeping knee is).
Eigen::Vector3d WristTarget(const CharacterRig& rig, const SupportChain& chain,
                            const PointTargets& t, size_t f, const std::vector<double>& radius,
                            const Eigen::Matrix3Xd& before, double clearance_m = 0) {
    const int end = chain.joints.back();
    Eigen::Vector3d target = t.set[f] ? t.at[f] : Eigen::Vector3d(before.col(end));
    const double above = t.set[f] == kRest ? 0.0 : std::max(clearance_m, t.lift_m[f]);
    target.y() = std::max(target.y(), (radius[static_cast<size_t>(end)] + above) / rig.unit_to_m);
    return target;
}

// The wrist on `target`, the hand turned to `hand_world`, by two-bone IK on the arm. No soft
// reach (a leg's, keeping the knee from popping straight): it bent a straight arm even where
// the target was the wrist's own place, then let go in one frame (8 rad/s at the crawl's end).
void ReachWrist(const mocap::Skeleton& s, const SupportChain& chain, const Eigen::Vector3d& target,
                const Eigen::Quaterniond& hand_world, Pose& pose) {
    const int end = chain.joints.back();
    std::vector<Eigen::Quaterniond> world;
    Eigen::Matrix3Xd q;
    PoseJointRotations(s, pose, world);
    PoseJointPositions(s, pose, q);
    if ((target - q.col(end)).norm() > 1e-9 ||
        hand_world.angularDistance(world[static_cast<size_t>(end)]) > 1e-9) {
        SolveTwoBoneIk(s, pose, chain.joints, target, 1.0, &hand_world, 0.0);
    }
}

// How a resting elbow is held on its spot: the shoulder girdle (the clavicle, the shoulder's
// parent) turned, a world rotation vector, and then the arm swung about the shoulder-to-wrist
// line. With the wrist held the elbow can only be on a circle about that line, and the trunk
// carries the shoulder along (the elbows slid 0.02-0.04 m/s, 0.13 m/s while down); the
// upper arm near upright, the girdle moves the shoulder the centimetre or two that puts the
// spot on the circle.
struct ElbowHold {
    Eigen::Vector3d girdle = Eigen::Vector3d::Zero();
    // From where the planted arm puts the elbow to where it goes (file units). Carried between
    // rests as an offset, not as a swing angle: the arm upright, the swing from one rest's
    // angle to the next took the elbow round the wrist at 9 m/s.
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    double clearance_m = 0;  // over the floor, sweeping along (SweepClearance)
    double swing = 0;        // out from under a low shoulder, begun early (PlanElbowHolds)
};

// The arm swung about the shoulder-to-wrist line to bring the elbow nearest `target`.
void SwingElbowToward(const mocap::Skeleton& s, const SupportChain& chain,
                      const Eigen::Vector3d& target, Pose& pose) {
    const auto [shoulder, elbow, end] = chain.joints;
    Eigen::Matrix3Xd q;
    PoseJointPositions(s, pose, q);
    const Eigen::Vector3d a = (q.col(end) - q.col(shoulder)).normalized();
    const Eigen::Vector3d e = q.col(elbow) - q.col(shoulder), t = target - q.col(shoulder);
    const Eigen::Vector3d u = e - a * a.dot(e), v = t - a * a.dot(t);
    if (u.norm() > 1e-9 && v.norm() > 1e-9)
        SwivelArm(s, chain, std::atan2(a.dot(u.cross(v)), u.dot(v)), pose);
}

// The clavicle turning the shoulder, or -1 where the arm hangs from the trunk itself.
int Girdle(const mocap::Skeleton& s, const SupportChain& chain) {
    const int g = s.parent(chain.joints[0]);
    return g > 0 && s.Children(g).size() == 1 ? g : -1;
}

void TurnGirdle(const mocap::Skeleton& s, int girdle, const Eigen::Vector3d& turn, Pose& pose) {
    if (girdle < 0 || turn.norm() < 1e-12) return;
    std::vector<Eigen::Quaterniond> world;
    PoseJointRotations(s, pose, world);
    pose.rotations[static_cast<size_t>(girdle)] =
        (world[static_cast<size_t>(s.parent(girdle))].inverse() * Exp(turn) *
         world[static_cast<size_t>(girdle)])
            .normalized();
}

// The hold that puts the elbow on `spot` with the wrist on `wrist` (`pose` the frame's, the
// wrist not yet planted). The girdle turns at most 15 degrees.
ElbowHold HoldElbow(const mocap::Skeleton& s, const SupportChain& chain, int girdle,
                    const Eigen::Vector3d& wrist, const Eigen::Quaterniond& hand_world,
                    Eigen::Vector3d spot, const Pose& pose) {
    constexpr double kMaxGirdleTurn = 15 * std::numbers::pi / 180;
    const auto [shoulder, elbow, end] = chain.joints;
    ElbowHold hold;
    Pose p = pose;
    ReachWrist(s, chain, wrist, hand_world, p);
    Eigen::Matrix3Xd q;
    PoseJointPositions(s, p, q);
    const double upper = (q.col(elbow) - q.col(shoulder)).norm();
    const double fore = (q.col(end) - q.col(elbow)).norm();
    // The spot where the forearm reaches it from the wrist.
    if ((spot - q.col(end)).norm() > 1e-9)
        spot = q.col(end) + (spot - q.col(end)).normalized() * fore;
    if (girdle >= 0) {
        // The shoulder on its sphere about the girdle, at the upper arm's length from the spot:
        // the nearest point of the two spheres' circle.
        const Eigen::Vector3d c = q.col(girdle), sh = q.col(shoulder);
        const double r = (sh - c).norm(), d = (spot - c).norm();
        if (r > 1e-9 && d > 1e-9) {
            const Eigen::Vector3d axis = (spot - c) / d;
            const double along = std::clamp((d * d + r * r - upper * upper) / (2 * d), -r, r);
            const Eigen::Vector3d centre = c + axis * along;
            Eigen::Vector3d out = (sh - c) - axis * axis.dot(sh - c);
            if (out.norm() < 1e-9) out = axis.unitOrthogonal();
            const Eigen::Vector3d to =
                centre + out.normalized() * std::sqrt(std::max(0.0, r * r - along * along));
            Eigen::AngleAxisd turn(Eigen::Quaterniond::FromTwoVectors(sh - c, to - c));
            turn.angle() = std::min(turn.angle(), kMaxGirdleTurn);
            hold.girdle = turn.axis() * turn.angle();
            p = pose;
            TurnGirdle(s, girdle, hold.girdle, p);
            ReachWrist(s, chain, wrist, hand_world, p);
            PoseJointPositions(s, p, q);
        }
    }
    hold.offset = spot - q.col(elbow);
    return hold;
}

// How far over the floor a hand keeps as it sweeps along (SweepClearance), while crawling
// only: rising out of the crawl (the hands nearing the floor as it falls away), the lift let
// go at the stand-up's cut in one frame (2.5 rad/s).
double WristClearance(const CharacterRig& rig, const std::vector<Eigen::Matrix3Xd>& p,
                      const PointTargets& t, const SupportChain& chain, size_t f, double fps,
                      double crawl_pelvis_m) {
    if (p[f](1, 0) * rig.unit_to_m >= crawl_pelvis_m) return 0;
    return SweepClearance(rig, p, t, chain.support(), f, fps);
}

// The elbow's holds over the frames: at each rest's frames, then carried across a lift or
// eased out and in over `fade` frames, as the spot's correction is.
std::vector<ElbowHold> PlanElbowHolds(const CharacterRig& rig, const SupportChain& chain,
                                      const PointTargets& wrists,
                                      const std::vector<Eigen::Quaterniond>& hand,
                                      const std::vector<double>& radius,
                                      const std::vector<Eigen::Matrix3Xd>& p,
                                      std::span<const SynthFrame> frames, double crawl_pelvis_m,
                                      double fps) {
    const mocap::Skeleton& s = *rig.skeleton;
    const int n = static_cast<int>(frames.size()), girdle = Girdle(s, chain);
    const int elbow = chain.joints[1];
    const int carry = static_cast<int>(std::lround(1.0 * fps));  // as PlanSupport's
    const int fade = std::max(2, static_cast<int>(std::lround(0.2 * fps)));
    std::vector<ElbowHold> out(frames.size());
    // The elbow rests where it is down once the wrist is planted (the clip's elbow is often
    // higher, or lower, than the planted arm puts it).
    std::vector<Eigen::Matrix3Xd> planted = p;
    for (size_t f = 0; f < frames.size(); ++f) {
        Pose pose = frames[f].pose;
        ReachWrist(s, chain, WristTarget(rig, chain, wrists, f, radius, p[f]), hand[f], pose);
        SwivelElbowOffFloor(rig, chain, radius, 0.0, pose);
        Eigen::Matrix3Xd q;
        PoseJointPositions(s, pose, q);
        planted[f].col(elbow) = q.col(elbow);
    }
    const PointTargets elbows = PlanSupport(
        rig, planted, elbow, true, radius[static_cast<size_t>(elbow)], fps, crawl_pelvis_m);
    if (elbows.at.empty()) return out;
    std::vector<std::pair<int, int>> rests;
    for (int f = 0; f < n; ++f) {
        if (elbows.set[static_cast<size_t>(f)] != kRest) continue;
        int e = f;
        while (e + 1 < n && elbows.set[static_cast<size_t>(e + 1)] == kRest) ++e;
        rests.emplace_back(f, e);
        for (int k = f; k <= e; ++k) {
            const size_t i = static_cast<size_t>(k);
            Eigen::Vector3d spot = elbows.at[i];
            spot.y() =
                std::max(spot.y(), radius[static_cast<size_t>(chain.joints[1])] / rig.unit_to_m);
            out[i] = HoldElbow(s, chain, girdle, WristTarget(rig, chain, wrists, i, radius, p[i]),
                               hand[i], spot, frames[i].pose);
        }
        f = e;
    }
    for (size_t i = 0; i <= rests.size(); ++i) {
        const int from = i == 0 ? -1 : rests[i - 1].second;
        const int to = i == rests.size() ? n : rests[i].first;
        const ElbowHold none, o_out = from >= 0 ? out[static_cast<size_t>(from)] : none,
                              o_in = to < n ? out[static_cast<size_t>(to)] : none;
        const bool joined = from >= 0 && to < n && to - from <= carry;
        for (int k = from + 1; k < to; ++k) {
            out[static_cast<size_t>(k)].girdle =
                CarriedOffset(k, from, to, o_out.girdle, o_in.girdle, joined, fade);
            out[static_cast<size_t>(k)].offset =
                CarriedOffset(k, from, to, o_out.offset, o_in.offset, joined, fade);
        }
    }
    // A moving elbow keeps clear of the floor, as a sweeping knee does (it swept along the
    // floor at up to 3 m/s where the arm reached forward low), at the speed the planted arm
    // moves it (a rest's spot is held at no speed; the stepped spots between rests start and
    // stop at none, where the elbow carried with the arm already moved at 0.8 m/s).
    const PointTargets unset{{}, std::vector<char>(frames.size(), 0), {}};
    for (size_t f = 0; f < frames.size(); ++f) {
        if (elbows.set[f] != kRest)
            out[f].clearance_m = SweepClearance(rig, planted, unset, elbow, f, fps);
    }
    // An elbow that must swing far out to pass under a low shoulder (the arm reaching forward
    // from lying flat: the character's arm is longer than the performer's) begins the swing
    // 0.2 s early and ends it as late, the most any frame that near needs: swung in the frame
    // that needs it, it went 4 m/s along the floor, or past 45 degrees flicked out at 5.6 m/s.
    std::vector<double> need(frames.size(), 0.0);
    for (size_t f = 0; f < frames.size(); ++f) {
        Pose pose = frames[f].pose;
        TurnGirdle(s, girdle, out[f].girdle, pose);
        ReachWrist(s, chain,
                   WristTarget(rig, chain, wrists, f, radius, p[f],
                               WristClearance(rig, p, wrists, chain, f, fps, crawl_pelvis_m)),
                   hand[f], pose);
        if (out[f].offset.norm() > 1e-9) {
            Eigen::Matrix3Xd q;
            PoseJointPositions(s, pose, q);
            SwingElbowToward(s, chain, q.col(elbow) + out[f].offset, pose);
        }
        // Not resting, 2.5 cm clear (as a hand sweeping at speed): swung out only to the
        // floor, the elbow went along it at 3 m/s as it passed under the shoulder.
        constexpr double kPassClearanceM = 0.025;
        need[f] =
            FloorSwing(rig, chain, radius, elbows.set[f] == kRest ? 0.0 : kPassClearanceM, pose);
    }
    const int early = std::max(2, static_cast<int>(std::lround(0.2 * fps)));
    std::vector<double> need_most(frames.size(), 0.0);
    for (int f = 0; f < n; ++f) {
        double most = 0;
        for (int g = std::max(0, f - early); g <= std::min(n - 1, f + early); ++g) {
            const double w = 1 - static_cast<double>(std::abs(g - f)) / (early + 1);
            const double x = need[static_cast<size_t>(g)] * SmoothStep(w);
            if (std::abs(x) > std::abs(most)) most = x;
        }
        need_most[static_cast<size_t>(f)] = most;
    }
    // Smoothed too (the most of a moving window turns sharply where another frame takes
    // over: 2.9 rad/s at a cut), but never below that most.
    const std::vector<double> swing = GaussianSmooth(need_most, early / 2, early / 4.0);
    for (size_t f = 0; f < frames.size(); ++f)
        out[f].swing = std::abs(swing[f]) > std::abs(need_most[f]) ? swing[f] : need_most[f];
    return out;
}

// A wrist put on its spot (or where the clip had it, `before`: the frame's joints before the
// hips' lift), never under the floor, the hand turned to `hand_world` and the elbow held by
// `hold`; a hand not resting keeps its fingers `clearance_m` over the floor as it sweeps along.
void PlantWrist(const CharacterRig& rig, const SupportChain& chain, const PointTargets& t, size_t f,
                const std::vector<double>& radius, const Eigen::Matrix3Xd& before,
                const Eigen::Quaterniond& hand_world, const ElbowHold& hold, double clearance_m,
                Pose& pose) {
    const mocap::Skeleton& s = *rig.skeleton;
    TurnGirdle(s, Girdle(s, chain), hold.girdle, pose);
    ReachWrist(s, chain, WristTarget(rig, chain, t, f, radius, before, clearance_m), hand_world,
               pose);
    if (hold.offset.norm() > 1e-9) {
        Eigen::Matrix3Xd q;
        PoseJointPositions(s, pose, q);
        SwingElbowToward(s, chain, q.col(chain.joints[1]) + hold.offset, pose);
    }
    SwivelArm(s, chain, hold.swing, pose);
    SwivelElbowOffFloor(rig, chain, radius, hold.clearance_m, pose);
    if (t.set[f] != kRest)
        LiftFingersOntoFloor(rig, chain.joints.back(), radius, clearance_m, pose);
}

// A knee: the hip turns it onto its spot, then the knee turns the shin back to where the
// ankle was (`before`: the frame's joints before any turn), the foot keeping its orientation.
void PlantKnee(const CharacterRig& rig, const SupportChain& chain, const PointTargets& t, size_t f,
               const std::vector<double>& radius, const Eigen::Matrix3Xd& before,
               double clearance_m, Pose& pose) {
    const mocap::Skeleton& s = *rig.skeleton;
    const int hip = chain.joints[0], knee = chain.joints[1], end = chain.joints[2];
    std::vector<Eigen::Quaterniond> world;
    Eigen::Matrix3Xd q;
    PoseJointRotations(s, pose, world);
    const Eigen::Quaterniond end_world = world[static_cast<size_t>(end)];
    PoseJointPositions(s, pose, q);
    // Resting, on the thigh's sphere about the hip above the spot: aimed at the spot at its
    // own height instead, the knee falls short of it or overshoots (its slide on
    // walk-crawl-walk: 0.0123 -> 0.0073 m/s). Not between rests: there the height change made
    // the largest switch jump 3.2 rad/s, and the knees slid more. Never under the floor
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
        aim.y() = std::abs(h.y() - down - aim.y()) < std::abs(h.y() + down - aim.y())
                      ? h.y() - down
                      : h.y() + down;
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
    // mannequin is slimmer, its hand 2.6 cm against 4.5).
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
    const int fade = std::max(2, static_cast<int>(std::lround(0.2 * fps)));
    const int carry = static_cast<int>(std::lround(1.0 * fps));  // as PlanSupport's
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
                PlantKnee(rig, chains[c], targets[c], f, radius, p[f], clearance, pose);
            }
        }
    }
}

}  // namespace mocapnav::synthesis
