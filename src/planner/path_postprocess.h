#pragma once
// After the search (paper Sec. 6.1, Fig. 9): remove useless detours by recursive
// shortcutting, smooth the chain of cubic Beziers, then sample it at the animation's frame
// rate with the box heights along it.

#include <string>
#include <string_view>
#include <vector>

#include "planner/box_model.h"
#include "planner/curve_checker.h"
#include "planner/roadmap_query.h"

namespace mocapnav::planner {

class PlanningContext;

struct SmoothingStats {
    double seconds = 0;
    long shortcut_checks = 0, shortcuts = 0;
    long smoothing_checks = 0, smoothing_accepted = 0;
};

// Recursive shortcutting: waypoints i..j are replaced by one local path when it is valid,
// otherwise the range is split in half and each half is shortcut; repeated until stable.
std::vector<Waypoint> ShortcutPath(const CurveChecker& curves, const std::vector<Waypoint>& path,
                                   SmoothingStats& stats);
// Turns each interior waypoint's direction towards the chord of its neighbours (a
// Catmull-Rom tangent) where both adjacent local paths stay valid.
std::vector<Waypoint> SmoothPath(const CurveChecker& curves, const std::vector<Waypoint>& path,
                                 int passes, SmoothingStats& stats);
// Total arc length of the Bezier chain.
double PathLength(const std::vector<Waypoint>& path, const LocalPathLimits& limits);

// What the heights at a path sample suggest.
enum class HeightHint { kWalk, kJump, kBend, kCrawl };
std::string_view HeightHintName(HeightHint hint);

struct PathSample {
    double t_s = 0;  // time at the walking speed
    double s_m = 0;  // arc length from the start
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    double heading_rad = 0;  // direction of travel
    BoxHeights heights{};
    HeightHint hint = HeightHint::kWalk;
};

struct SampledPath {
    bool valid = false;
    std::string reason;
    std::vector<PathSample> samples;
};

// Heights are computed by Chainmail every `dense_check_m` along the whole path, widened by
// one frame spacing and limited in rate, then read at every frame. Every dense sample is
// re-checked with the heights interpolated between frames.
SampledPath SamplePath(const PlanningContext& context, const std::vector<Waypoint>& path);

// Re-checks a sampled path at `step_m` with heights interpolated linearly between samples;
// returns the arc length of the first collision, or a negative value when free.
double FirstCollision(const BoxModelChecker& checker, const std::vector<PathSample>& samples,
                      double step_m);

}  // namespace mocapnav::planner
