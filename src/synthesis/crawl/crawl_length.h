#pragma once
// How far the crawl goes (beyond the paper; internal to the synthesis stage: PlanCrawl). The
// crawl clip's stretch, from lying to lying (or from one bridge to the other), covering the
// length the obstacle needs: its cycles blended for as many cycles as that takes
// (crawl_cycles.h), or, in a clip with too few cycles to blend, the clip lengthened by
// repeating, or shortened by skipping, the stretch between two of its best-matching frames.

#include <cmath>
#include <string>
#include <vector>

#include "synthesis/crawl/crawl_controller.h"

namespace mocapnav::synthesis {

inline Eigen::Vector3d Dir(double yaw) { return {std::sin(yaw), 0, std::cos(yaw)}; }
inline Eigen::Vector3d Side(double yaw) { return {std::cos(yaw), 0, -std::sin(yaw)}; }
inline Eigen::Vector3d Flat(Eigen::Vector3d v) {
    v.y() = 0;
    return v;
}

// How far the root of `m` goes along `yaw` from frame `from` to frame `f` (m).
double AlongM(const CharacterRig& rig, const SourceMotion& m, int from, int f, double yaw);
// Stretch `s` placed on the path with its root at arc length `s_m`, its travel along `yaw`.
PlacedStretch Place(const CharacterRig& rig, const ClipStretch& s, double yaw, double s_m);

// The pose distances between the crawl's frames where it may be cut to loop or shorten it
// (CrawlSources::match), for a crawl without cycles to blend.
void MatchCrawlFrames(const CharacterRig& rig, CrawlSources& c);

// The crawl's stretches covering at least `length_m` along `yaw`, placed one after another
// from 0; `notes` says how.
std::vector<PlacedStretch> CrawlStretches(const CharacterRig& rig, const CrawlSources& c,
                                          double yaw, double length_m,
                                          std::vector<std::string>& notes);

}  // namespace mocapnav::synthesis
