#include "synthesis/passes/foot_ik.h"

#include <algorithm>
#include <cmath>

#include "anim/sequence_smoothing.h"
#include "anim/two_bone_ik.h"

namespace mocapnav::synthesis {

namespace {

// One foot's contact phase: frames [first, last], the foot flat (ankle lowest) at `flat`.
struct ContactPhase {
    int first = 0, last = 0, flat = 0;
};

// Crawling (the pelvis low), a foot flagged down while it drags along the floor on its top,
// faster than a planted foot slides, is not planted there: held from where it lay flat, a foot
// drawn up with the knee would sweep it along.
bool DraggedOnItsTop(const CharacterRig& rig, const std::vector<Eigen::Matrix3Xd>& p, int ankle,
                     int k, double fps) {
    constexpr double kDragMps = 1.0;
    const int n = static_cast<int>(p.size());
    if (p[static_cast<size_t>(k)](1, 0) * rig.unit_to_m >= kCrawlingPelvisM) return false;
    const int a = std::max(0, k - 1), b = std::min(n - 1, k + 1);
    const Eigen::Vector3d d =
        p[static_cast<size_t>(b)].col(ankle) - p[static_cast<size_t>(a)].col(ankle);
    return std::hypot(d.x(), d.z()) * rig.unit_to_m * fps / std::max(1, b - a) > kDragMps;
}

// A phase's frames widened to when the foot is down. A contact flagged while the foot is still
// in the air (the blend's flags, after a transition) starts when it is down; the landing starts
// where the heel glides in within `land` of the floor, short of its spot (a blend of cycles that
// land a frame or two apart); the toe stays down a few frames after.
void WidenToTheFloor(const CharacterRig& rig, const std::vector<Eigen::Matrix3Xd>& p, int ankle,
                     int toe, int floor_before, ContactPhase& c) {
    const int n = static_cast<int>(p.size());
    const double near = 0.02 / rig.unit_to_m, land = 0.025 / rig.unit_to_m;
    constexpr double kMaxGlide = 0.12;  // m
    auto y = [&](int f, int joint) { return p[static_cast<size_t>(f)](1, joint); };
    auto gliding = [&](int k) {
        const Eigen::Vector3d d =
            p[static_cast<size_t>(k)].col(ankle) - p[static_cast<size_t>(c.flat)].col(ankle);
        return y(k, ankle) < y(c.flat, ankle) + land &&
               std::hypot(d.x(), d.z()) * rig.unit_to_m < kMaxGlide;
    };
    while (c.first < c.flat && y(c.first, ankle) > y(c.flat, ankle) + land) ++c.first;
    for (int k = 0; k < 8 && c.first > floor_before && gliding(c.first - 1); ++k) --c.first;
    for (int k = 0; k < 4 && c.last + 1 < n && y(c.last + 1, toe) < y(c.flat, toe) + near; ++k)
        ++c.last;
}

// The phases where the blend's contact weight is above 0.5, widened to when the heel is on the
// floor and while the toe is (`floor`: the ankle's lowest height over the frames): blended
// contact flags lag a foot that lands (or leaves) by a frame or two.
std::vector<ContactPhase> FindContactPhases(const CharacterRig& rig,
                                            const std::vector<SynthFrame>& frames,
                                            const std::vector<Eigen::Matrix3Xd>& p, int side,
                                            double floor, double fps) {
    const int n = static_cast<int>(frames.size());
    const int ankle = rig.ankle[static_cast<size_t>(side)],
              toe = rig.toe[static_cast<size_t>(side)];
    constexpr double kFlicker = 0.04;  // m: a flagged contact this far up is no plant
    auto y = [&](int f, int joint) { return p[static_cast<size_t>(f)](1, joint); };
    auto down = [&](int f) {
        return frames[static_cast<size_t>(f)].contact[static_cast<size_t>(side)] > 0.5;
    };
    std::vector<ContactPhase> out;
    for (int f = 0; f < n;) {
        if (!down(f)) {
            ++f;
            continue;
        }
        ContactPhase c{f, f, f};
        while (c.last + 1 < n && down(c.last + 1)) ++c.last;
        f = c.last + 1;
        while (c.first <= c.last && DraggedOnItsTop(rig, p, ankle, c.first, fps)) ++c.first;
        while (c.last >= c.first && DraggedOnItsTop(rig, p, ankle, c.last, fps)) --c.last;
        if (c.first > c.last) continue;
        c.flat = c.first;
        for (int k = c.first; k <= c.last; ++k) {
            if (y(k, ankle) < y(c.flat, ankle)) c.flat = k;
        }
        // A flicker of the blended flags (cycles that disagree for a frame or two) while the
        // foot is in the air is no plant.
        if (c.last - c.first < 3 && y(c.flat, ankle) > floor + kFlicker / rig.unit_to_m) continue;
        WidenToTheFloor(rig, p, ankle, toe, out.empty() ? 0 : out.back().last + 1, c);
        out.push_back(c);
    }
    return out;
}

// One leg's IK targets for the ankle (file frame), where `set` says a frame has one.
struct LegTargets {
    std::vector<Eigen::Vector3d> ankle;
    std::vector<char> set;
};

// Inside a contact the heel stays where the foot is flat while it is down, then the toe stays
// there and the foot rolls about it; before the flat frame the foot comes down on its spot.
void PlantContacts(const std::vector<Eigen::Matrix3Xd>& p, int ankle, int toe, double heel_band,
                   const std::vector<ContactPhase>& phases, LegTargets& out) {
    auto raw = [&](int f, int joint) -> Eigen::Vector3d {
        return p[static_cast<size_t>(f)].col(joint);
    };
    for (const ContactPhase& c : phases) {
        const Eigen::Vector3d ankle_plant = raw(c.flat, ankle), toe_plant = raw(c.flat, toe);
        for (int k = c.first; k <= c.last; ++k) {
            const bool heel_down = k <= c.flat || raw(k, ankle).y() <= ankle_plant.y() + heel_band;
            Eigen::Vector3d& t = out.ankle[static_cast<size_t>(k)];
            t = heel_down ? ankle_plant
                          : Eigen::Vector3d(toe_plant - (raw(k, toe) - raw(k, ankle)));
            if (k < c.flat) t.y() = std::max(t.y(), raw(k, ankle).y());
            out.set[static_cast<size_t>(k)] = 1;
        }
    }
}

// Between plants the foot carries the correction it left with and eases into the one it lands
// with. Spread over a step's swing, a foot the plant held back catches up at about stride /
// swing time, where a fade at the ends would make it whip ahead. The
// position is corrected, not the leg's rotations blended: those swing the ankle on an arc into
// the floor.
void CarryAcrossSwings(const CharacterRig& rig, const std::vector<Eigen::Matrix3Xd>& p, int ankle,
                       const std::vector<ContactPhase>& phases, int fade, int spread, double floor,
                       LegTargets& out) {
    constexpr double kLanding = 0.025, kLandingReach = 0.10, kStepLift = 0.25;  // m
    const int n = static_cast<int>(p.size());
    auto raw = [&](int f) -> Eigen::Vector3d { return p[static_cast<size_t>(f)].col(ankle); };
    auto offset = [&](int f) -> Eigen::Vector3d {
        return out.ankle[static_cast<size_t>(f)] - raw(f);
    };
    for (size_t i = 0; i <= phases.size(); ++i) {
        const int from = i == 0 ? -1 : phases[i - 1].last;
        const int to = i == phases.size() ? n : phases[i].first;
        if (to - from < 2) continue;
        // A flight (a jump: the foot rises higher than a step lifts it) lets go of the
        // correction and takes the next one late, or the feet would cross the obstacle where
        // the clip's feet did not.
        double peak = -1e300;
        for (int k = from + 1; k < to; ++k) peak = std::max(peak, raw(k).y());
        const bool flight = (peak - floor) * rig.unit_to_m > kStepLift;
        const bool joined = !flight && to - from <= spread;  // one step: out turns into in
        const int len = flight ? fade + 1 : std::min(to - from, spread);
        const Eigen::Vector3d o_out = from >= 0 ? offset(from) : Eigen::Vector3d::Zero();
        const Eigen::Vector3d o_in = to < n ? offset(to) : Eigen::Vector3d::Zero();
        for (int k = from + 1; k < to; ++k) {
            if (!joined && k - from >= len && k <= to - len) continue;  // neither reaches k
            Eigen::Vector3d o = CarriedOffset(k, from, to, o_out, o_in, joined, len);
            // Heights are corrected near the plants only: carried into the air, a landing lower
            // than the take-off would lower a jump's feet onto its obstacle.
            o.y() = (1 - SmoothStep(static_cast<double>(k - from) / (fade + 1))) * o_out.y() +
                    SmoothStep(static_cast<double>(k - (to - fade - 1)) / (fade + 1)) * o_in.y();
            Eigen::Vector3d& t = out.ankle[static_cast<size_t>(k)];
            t = raw(k) + o;
            out.set[static_cast<size_t>(k)] = 1;
            if (to < n) {
                // The blend's heel glides in low and fast (cycles landing a frame apart,
                // averaged); carried along the floor it would skid into its plant, so short of
                // its spot it stays kLanding up.
                const Eigen::Vector3d& plant = out.ankle[static_cast<size_t>(to)];
                const double d = std::hypot(t.x() - plant.x(), t.z() - plant.z()) * rig.unit_to_m;
                t.y() = std::max(
                    t.y(), plant.y() + kLanding / rig.unit_to_m * SmoothStep(d / kLandingReach));
            }
        }
    }
}

// Swing clearance: a swinging foot whose ankle or toe comes within 2.5 cm of the floor, more
// than `fade` frames from a plant, is lifted (blending averages swing peaks that are not quite in
// phase, so a blended foot can scuff the floor where no source foot did).
void LiftScuffingSwings(const CharacterRig& rig, const std::vector<Eigen::Matrix3Xd>& p, int ankle,
                        int toe, const std::vector<ContactPhase>& phases, int fade,
                        LegTargets& out) {
    const double clearance = 0.025 / rig.unit_to_m;
    const int n = static_cast<int>(p.size());
    double floor_ankle = 1e300, floor_toe = 1e300;
    for (const auto& q : p) {
        floor_ankle = std::min(floor_ankle, q(1, ankle));
        floor_toe = std::min(floor_toe, q(1, toe));
    }
    for (int f = 0; f < n; ++f) {
        const bool near_plant = std::any_of(
            phases.begin(), phases.end(),
            [&](const ContactPhase& c) { return f >= c.first - fade && f <= c.last + fade; });
        if (near_plant) continue;
        const Eigen::Vector3d a = p[static_cast<size_t>(f)].col(ankle);
        const double dy =
            out.set[static_cast<size_t>(f)] ? out.ankle[static_cast<size_t>(f)].y() - a.y() : 0.0;
        const double lift =
            std::max(floor_ankle + clearance - (a.y() + dy),
                     floor_toe + clearance - (p[static_cast<size_t>(f)](1, toe) + dy));
        if (lift <= 0) continue;
        if (!out.set[static_cast<size_t>(f)]) out.ankle[static_cast<size_t>(f)] = a;
        out.ankle[static_cast<size_t>(f)].y() += lift;
        out.set[static_cast<size_t>(f)] = 1;
    }
}

}  // namespace

void PlantFeet(const CharacterRig& rig, std::vector<SynthFrame>& frames, double fps, int fade) {
    const size_t n = frames.size();
    const double heel_band = 0.015 / rig.unit_to_m;  // the heel is down within 1.5 cm of its lowest
    // A step's swing carries its correction across; longer gaps (a flight, a crawl) let go of it
    // and take the next one over at most this long.
    const int spread = std::max(fade, static_cast<int>(std::lround(0.5 * fps)));
    // One leg's IK moves nothing of the other's, so both legs' targets come from one FK pass.
    std::vector<Eigen::Matrix3Xd> p(n);
    for (size_t f = 0; f < n; ++f) PoseJointPositions(*rig.skeleton, frames[f].pose, p[f]);
    std::vector<Eigen::Quaterniond> world;
    for (int side = 0; side < 2; ++side) {
        const int ankle = rig.ankle[static_cast<size_t>(side)],
                  toe = rig.toe[static_cast<size_t>(side)];
        double floor = 1e300;  // the ankle's lowest height, where its plants are measured from
        for (const auto& q : p) floor = std::min(floor, q(1, ankle));
        const std::vector<ContactPhase> phases =
            FindContactPhases(rig, frames, p, side, floor, fps);
        LegTargets targets{std::vector<Eigen::Vector3d>(n), std::vector<char>(n, 0)};
        PlantContacts(p, ankle, toe, heel_band, phases, targets);
        CarryAcrossSwings(rig, p, ankle, phases, fade, spread, floor, targets);
        LiftScuffingSwings(rig, p, ankle, toe, phases, fade, targets);
        for (size_t f = 0; f < n; ++f) {
            if (!targets.set[f]) continue;
            PoseJointRotations(*rig.skeleton, frames[f].pose, world);
            const Eigen::Quaterniond keep = world[static_cast<size_t>(ankle)];  // animated roll
            SolveLegIk(rig, frames[f].pose, side, targets.ankle[f], 1.0, &keep);
        }
    }
}

}  // namespace mocapnav::synthesis
