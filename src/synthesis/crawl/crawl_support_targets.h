#pragma once
// Where a crawl's support point (a knee, a wrist, an elbow) rests on the floor over the
// frames, what it is carried to between rests, and how far over the floor it keeps while it
// sweeps along. Internal to the synthesis stage (PlantCrawlSupports).

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "synthesis/frames/synth_frame.h"

namespace mocapnav::synthesis {

// Targets (file frame) of one support point over frames, where `set`: kRest where it rests,
// kCarried where a rest's correction is carried or faded. A knee takes only x and z.
constexpr char kRest = 1, kCarried = 2;
struct PointTargets {
    std::vector<Eigen::Vector3d> at;
    std::vector<char> set;
    std::vector<double> lift_m;  // over the floor, stepping from one rest to the next
};

// How far a correction carries between two rests (a crawl's lift, at most 1 s) and how long
// it eases out or in where they are further apart (0.2 s), in frames.
inline int CarryFrames(double fps) { return static_cast<int>(std::lround(1.0 * fps)); }
inline int FadeFrames(double fps) { return std::max(2, static_cast<int>(std::lround(0.2 * fps))); }

// The runs of frames [first, last] where `set` is kRest.
std::vector<std::pair<int, int>> RestRuns(const std::vector<char>& set);

// Calls gap(k, from, to, joined) for each frame k between two of `rests` (runs in [0, n)):
// from = -1 before the first, to = n after the last; joined where from and to are at most
// `carry` frames apart (a lift), else the correction eases out after from and in before to.
template <class Gap>
void ForEachGap(const std::vector<std::pair<int, int>>& rests, int n, int carry, Gap gap) {
    for (size_t i = 0; i <= rests.size(); ++i) {
        const int from = i == 0 ? -1 : rests[i - 1].second;
        const int to = i == rests.size() ? n : rests[i].first;
        const bool joined = from >= 0 && to < n && to - from <= carry;
        for (int k = from + 1; k < to; ++k) gap(k, from, to, joined);
    }
}

// Moves a rest's spot (frames a..b, the point at its mean there) where it must be.
using PlaceRest = std::function<Eigen::Vector3d(int a, int b, const Eigen::Vector3d& mean)>;

// Where joint j rests over the frames (`p`: joint positions, file units; `arm`: a wrist or
// elbow, else a knee; `radius_m` its capsule's): empty when no frame is crawling (pelvis below
// `crawl_pelvis_m`).
PointTargets PlanSupport(const CharacterRig& rig, const std::vector<Eigen::Matrix3Xd>& p, int j,
                         bool arm, double radius_m, double fps, double crawl_pelvis_m,
                         const PlaceRest& place = {});

// How far above the floor joint j keeps at frame f while it sweeps along (m), at the speed of
// `t`'s targets where set (`t` may be empty: then of `p`'s).
double SweepClearance(const CharacterRig& rig, const std::vector<Eigen::Matrix3Xd>& p,
                      const PointTargets& t, int j, size_t f, double fps);

}  // namespace mocapnav::synthesis
