#include "synthesis/crawl/crawl_support_targets.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "anim/sequence_smoothing.h"

namespace mocapnav::synthesis {
namespace {

// `surface[f]`: the point's capsule surface height above its resting height (NaN where the
// frame is not crawling); `at[f]` its position. A rest holds the point at its mean x, z; its
// height stays the frame's (a wrist settling onto the floor: held at its lowest from the
// start, it would sweep along the floor as it left and arrived).
// With `step` (a hand), a lift of a second or less goes from one spot to the next as a swing
// foot does, over the floor (`lift_m`), not along it: a performer's hands may drag along the
// floor between rests, and carried with the clip, so would the character's.
// `place`, where given, moves a rest's spot (frames a..b, at the mean) where it must be.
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
    // The offsets at the rests' ends, read before the gaps are written.
    auto offset = [&](int k) -> Eigen::Vector3d {
        if (k < 0 || k >= n) return Eigen::Vector3d::Zero();
        return out.at[static_cast<size_t>(k)] - at[static_cast<size_t>(k)];
    };
    ForEachGap(rests, n, carry, [&](int k, int from, int to, bool joined) {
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
            return;
        }
        out.at[j] = at[j] + CarriedOffset(k, from, to, offset(from), offset(to), joined, fade);
    });
    return out;
}

}  // namespace

// Where one support point rests over the frames (`p`: joint positions, file units): empty
// when no frame is crawling (pelvis below `crawl_pelvis_m`).
PointTargets PlanSupport(const CharacterRig& rig, const std::vector<Eigen::Matrix3Xd>& p, int j,
                         bool arm, double radius_m, double fps, double crawl_pelvis_m,
                         const PlaceRest& place) {
    const size_t n = p.size();
    const int carry = CarryFrames(fps), fade = FadeFrames(fps);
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
    // over a run of such frames that carries it on more than kHandMoveM (a hand dragged
    // forward along the floor, held through it as one rest, would stay behind and then let go
    // in a frame). A hand's shorter flicks stay in its rest.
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
    auto at = [&](size_t k) -> Eigen::Vector3d {
        return !t.set.empty() && t.set[k] ? t.at[k] : p[k].col(j);
    };
    const Eigen::Vector3d d = at(b) - at(a);
    const double mps = std::hypot(d.x(), d.z()) * rig.unit_to_m * fps / static_cast<double>(b - a);
    return 0.025 * std::clamp((mps - 0.25) / 0.5, 0.0, 1.0);
}

std::vector<std::pair<int, int>> RestRuns(const std::vector<char>& set) {
    std::vector<std::pair<int, int>> runs;
    const int n = static_cast<int>(set.size());
    for (int f = 0; f < n; ++f) {
        if (set[static_cast<size_t>(f)] != kRest) continue;
        int e = f;
        while (e + 1 < n && set[static_cast<size_t>(e + 1)] == kRest) ++e;
        runs.emplace_back(f, e);
        f = e;
    }
    return runs;
}

}  // namespace mocapnav::synthesis
