#include "synthesis/crawl/crawl_arm_planting.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "anim/rotation_vector.h"
#include "anim/sequence_smoothing.h"
#include "anim/two_bone_ik.h"

namespace mocapnav::synthesis {

// A hand's rest spot moved out from under the shoulder, as little as lets the elbow stay on
// the floor through the rest: lying flat (the shoulder low), an arm longer than the
// performer's cannot fold between the shoulder and a hand under it without the elbow going
// under the floor.
PlaceRest RoomToFoldTheArm(const CharacterRig& rig, const SupportChain& chain,
                           const std::vector<Eigen::Matrix3Xd>& p,
                           const std::vector<double>& radius) {
    // Not a structured binding: a lambda below captures them (Clang 14 cannot).
    const int shoulder = chain.joints[0], elbow = chain.joints[1], wrist = chain.joints[2];
    const double upper = (p[0].col(elbow) - p[0].col(shoulder)).norm();
    const double fore = (p[0].col(wrist) - p[0].col(elbow)).norm();
    const double unit = rig.unit_to_m;
    const double wrist_y = radius[static_cast<size_t>(wrist)] / unit;
    // Whether some elbow on the circle the two bones allow is over the floor, with room to
    // spare (else the swing onto the floor is half a turn).
    constexpr double kFoldMarginM = 0.03;
    const double elbow_y = (radius[static_cast<size_t>(elbow)] + kFoldMarginM) / unit;
    // By value: the returned placement outlives this call.
    auto folds = [upper, fore, elbow_y](const Eigen::Vector3d& s, const Eigen::Vector3d& w) {
        const Eigen::Vector3d sw = w - s;
        const double d = sw.norm();
        if (d >= upper + fore || d < 1e-9) return true;  // straight: the IK reaches as it can
        const Eigen::Vector3d a = sw / d;
        const double along = (d * d + upper * upper - fore * fore) / (2 * d);
        const double r = std::sqrt(std::max(0.0, upper * upper - along * along));
        return s.y() + a.y() * along + r * std::sqrt(std::max(0.0, 1 - a.y() * a.y())) >= elbow_y;
    };
    // `p` by reference: the caller's joints, alive while the rests are planned.
    return [folds, shoulder, wrist, wrist_y, unit, &p](int a, int b, const Eigen::Vector3d& mean) {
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
            spot += out.normalized() * (kStepM / unit);
        }
        return spot;
    };
}

namespace {

// The hand turned up about the wrist, just enough that none of its joints (fingers, thumb) is
// under the floor, or within `clearance_m` of it; its new world orientation. Kept at the
// clip's orientation on a longer forearm than the performer's, the fingertips would go into
// the floor.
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
        Eigen::Vector3d across(from.x(), 0, from.z());
        const double length = from.norm(), y = std::min(from.y() + depth, length);
        // Pointing nearly straight down, the joint's own way across is noise (the fingers
        // would flick half round as the hands leave the floor): leaned toward the forearm's
        // way, as a hand put flat on the floor points.
        Eigen::Vector3d fore = q.col(wrist) - q.col(s.parent(wrist));
        fore.y() = 0;
        const double lean = std::clamp(1 - across.norm() / (0.5 * length), 0.0, 1.0);
        if (lean > 0 && fore.norm() > 1e-9) across += lean * 0.5 * length * fore.normalized();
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

}  // namespace

// The hand's world orientation over the frames. Through each rest it is held (the clip's hand
// turns on the floor, sweeping the fingers along it) at the clip's orientation on the rest's
// first frame, turned up so that the fingers lie on the floor with the wrist on its spot where
// it gets lowest (turned up on the first frame, with the wrist still high as the body goes
// down, the fingers would then sink into the floor with it).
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
    std::vector<Eigen::Quaterniond> out = clip;
    const std::vector<std::pair<int, int>> rests = RestRuns(t.set);
    for (const auto& [f, e] : rests) {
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
        const Eigen::Quaterniond held = LiftFingersOntoFloor(rig, wrist, radius, 0.0, lowest);
        for (int k = f; k <= e; ++k) out[static_cast<size_t>(k)] = held;
    }
    // The turn at a rest's end frame k, read before the gaps are written.
    auto turn = [&](int k) -> Eigen::Vector3d {
        if (k < 0 || k >= n) return Eigen::Vector3d::Zero();
        return Log(out[static_cast<size_t>(k)] * clip[static_cast<size_t>(k)].inverse());
    };
    ForEachGap(rests, n, carry, [&](int k, int from, int to, bool joined) {
        out[static_cast<size_t>(k)] =
            (Exp(CarriedOffset(k, from, to, turn(from), turn(to), joined, fade)) *
             clip[static_cast<size_t>(k)])
                .normalized();
    });
    return out;
}

namespace {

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

// The swing about the line from the shoulder to the wrist that puts the elbow on the floor (or
// `clearance_m` over it), the wrist and hand staying where they are: of the two ways round,
// the one nearer `prefer` (by default the smaller). Both ends low, the two-bone IK (and the
// clip) can leave the elbow under the floor. Where that line is upright (lying flat, the
// hand under the shoulder) every swing leaves the elbow as low: 0.
double FloorSwing(const CharacterRig& rig, const SupportChain& chain,
                  const std::vector<double>& radius, double clearance_m, const Pose& pose,
                  double prefer = 0) {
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
    return std::abs(a1 - prefer) < std::abs(a2 - prefer) ? a1 : a2;
}

void SwivelElbowOffFloor(const CharacterRig& rig, const SupportChain& chain,
                         const std::vector<double>& radius, double clearance_m, Pose& pose) {
    // A swing of more than 45 degrees is given up gradually, none from 90: the line nearly
    // upright, a few millimetres of lift would take the elbow half round the wrist and back;
    // given up from less, an elbow passing under a low shoulder goes under the floor.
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
// reach (a leg's, keeping the knee from popping straight): it would bend a straight arm even
// where the target is the wrist's own place, then let go in one frame.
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

// The arm at frame f before any swing off the floor: the girdle turned, the wrist on its
// target, the elbow toward its held place (PlantWrist; PlanElbowHolds looks ahead at it).
void PlaceArm(const CharacterRig& rig, const SupportChain& chain, const PointTargets& t, size_t f,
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
}

}  // namespace

// How far over the floor a hand keeps as it sweeps along (SweepClearance), while crawling
// only: rising out of the crawl (the hands nearing the floor as it falls away), a lift kept
// would be let go at the stand-up's cut in one frame.
double WristClearance(const CharacterRig& rig, const std::vector<Eigen::Matrix3Xd>& p,
                      const PointTargets& t, const SupportChain& chain, size_t f, double fps,
                      double crawl_pelvis_m) {
    if (p[f](1, 0) * rig.unit_to_m >= crawl_pelvis_m) return 0;
    return SweepClearance(rig, p, t, chain.support(), f, fps);
}

namespace {

// The joints with the elbow where it comes down once the wrist is planted (the clip's elbow is
// often higher, or lower, than the planted arm puts it).
std::vector<Eigen::Matrix3Xd> PlantedElbows(const CharacterRig& rig, const SupportChain& chain,
                                            const PointTargets& wrists,
                                            const std::vector<Eigen::Quaterniond>& hand,
                                            const std::vector<double>& radius,
                                            const std::vector<Eigen::Matrix3Xd>& p,
                                            std::span<const SynthFrame> frames) {
    const mocap::Skeleton& s = *rig.skeleton;
    const int elbow = chain.joints[1];
    std::vector<Eigen::Matrix3Xd> planted = p;
    Eigen::Matrix3Xd q;
    for (size_t f = 0; f < frames.size(); ++f) {
        Pose pose = frames[f].pose;
        ReachWrist(s, chain, WristTarget(rig, chain, wrists, f, radius, p[f]), hand[f], pose);
        SwivelElbowOffFloor(rig, chain, radius, 0.0, pose);
        PoseJointPositions(s, pose, q);
        planted[f].col(elbow) = q.col(elbow);
    }
    return planted;
}

// The swing about the shoulder-to-wrist line each frame needs for the elbow to pass over the
// floor (not resting: kPassClearanceM clear, as a hand sweeping at speed), taken the way the
// frame before's went so that it never switches sides.
std::vector<double> FloorSwingNeeds(const CharacterRig& rig, const SupportChain& chain,
                                    const PointTargets& wrists, const PointTargets& elbows,
                                    const std::vector<Eigen::Quaterniond>& hand,
                                    const std::vector<double>& radius,
                                    const std::vector<Eigen::Matrix3Xd>& p,
                                    std::span<const SynthFrame> frames,
                                    const std::vector<ElbowHold>& holds, double crawl_pelvis_m,
                                    double fps) {
    constexpr double kPassClearanceM = 0.025;
    std::vector<double> need(frames.size(), 0.0);
    for (size_t f = 0; f < frames.size(); ++f) {
        Pose pose = frames[f].pose;
        PlaceArm(rig, chain, wrists, f, radius, p[f], hand[f], holds[f],
                 WristClearance(rig, p, wrists, chain, f, fps, crawl_pelvis_m), pose);
        need[f] = FloorSwing(rig, chain, radius, elbows.set[f] == kRest ? 0.0 : kPassClearanceM,
                             pose, f > 0 ? need[f - 1] : 0.0);
    }
    return need;
}

// A swing held from `early` frames before the frame that needs it to as many after, the most
// any frame that near needs (eased by distance), then smoothed but never below that most: a
// swing made in the one frame that needs it flicks the elbow out.
std::vector<double> SpreadSwings(const std::vector<double>& need, int early) {
    const int n = static_cast<int>(need.size());
    std::vector<double> need_most(need.size(), 0.0);
    for (int f = 0; f < n; ++f) {
        double most = 0;
        for (int g = std::max(0, f - early); g <= std::min(n - 1, f + early); ++g) {
            const double w = 1 - static_cast<double>(std::abs(g - f)) / (early + 1);
            const double x = need[static_cast<size_t>(g)] * SmoothStep(w);
            if (std::abs(x) > std::abs(most)) most = x;
        }
        need_most[static_cast<size_t>(f)] = most;
    }
    const std::vector<double> swing = GaussianSmooth(need_most, early / 2, early / 4.0);
    std::vector<double> out(need.size());
    for (size_t f = 0; f < need.size(); ++f)
        out[f] = std::abs(swing[f]) > std::abs(need_most[f]) ? swing[f] : need_most[f];
    return out;
}

}  // namespace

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
    const int carry = CarryFrames(fps), fade = FadeFrames(fps);
    std::vector<ElbowHold> out(frames.size());
    const std::vector<Eigen::Matrix3Xd> planted =
        PlantedElbows(rig, chain, wrists, hand, radius, p, frames);
    const PointTargets elbows = PlanSupport(
        rig, planted, elbow, true, radius[static_cast<size_t>(elbow)], fps, crawl_pelvis_m);
    if (elbows.at.empty()) return out;
    const std::vector<std::pair<int, int>> rests = RestRuns(elbows.set);
    for (const auto& [f, e] : rests) {
        for (int k = f; k <= e; ++k) {
            const size_t i = static_cast<size_t>(k);
            Eigen::Vector3d spot = elbows.at[i];
            spot.y() =
                std::max(spot.y(), radius[static_cast<size_t>(chain.joints[1])] / rig.unit_to_m);
            out[i] = HoldElbow(s, chain, girdle, WristTarget(rig, chain, wrists, i, radius, p[i]),
                               hand[i], spot, frames[i].pose);
        }
    }
    auto at = [&](int k) { return k < 0 || k >= n ? ElbowHold() : out[static_cast<size_t>(k)]; };
    ForEachGap(rests, n, carry, [&](int k, int from, int to, bool joined) {
        ElbowHold& h = out[static_cast<size_t>(k)];
        h.girdle = CarriedOffset(k, from, to, at(from).girdle, at(to).girdle, joined, fade);
        h.offset = CarriedOffset(k, from, to, at(from).offset, at(to).offset, joined, fade);
    });
    // A moving elbow keeps clear of the floor, as a sweeping knee does, at the speed the
    // planted arm moves it (a rest's spot is held at no speed).
    for (size_t f = 0; f < frames.size(); ++f) {
        if (elbows.set[f] != kRest)
            out[f].clearance_m = SweepClearance(rig, planted, PointTargets(), elbow, f, fps);
    }
    // An elbow that must swing far out to pass under a low shoulder (the arm reaching forward
    // from lying flat) begins the swing 0.2 s early and ends it as late.
    const std::vector<double> need = FloorSwingNeeds(rig, chain, wrists, elbows, hand, radius, p,
                                                     frames, out, crawl_pelvis_m, fps);
    const std::vector<double> swing =
        SpreadSwings(need, std::max(2, static_cast<int>(std::lround(0.2 * fps))));
    for (size_t f = 0; f < frames.size(); ++f) out[f].swing = swing[f];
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
    PlaceArm(rig, chain, t, f, radius, before, hand_world, hold, clearance_m, pose);
    SwivelArm(s, chain, hold.swing, pose);
    SwivelElbowOffFloor(rig, chain, radius, hold.clearance_m, pose);
    if (t.set[f] != kRest)
        LiftFingersOntoFloor(rig, chain.joints.back(), radius, clearance_m, pose);
}

}  // namespace mocapnav::synthesis
