#include "planner/path_clearance.h"

#include <algorithm>
#include <cmath>

namespace mocapnav::planner {
namespace {

// Whether box `b` grown by `margin` on every side is clear of the obstacles.
bool ClearBy(const BoxModelChecker& checker, int b, const PathSample& s, double margin,
             std::vector<Interval>& scratch) {
    const BoxParams& box = checker.params().boxes[static_cast<size_t>(b)];
    const Eigen::Vector2d forward(std::cos(s.heading_rad), std::sin(s.heading_rad));
    Footprint f = checker.BoxFootprint(b, s.position, forward);
    f.half_depth += margin;
    f.half_width += margin;
    scratch.clear();
    checker.world().Intervals(f, scratch);
    const double h = s.heights[static_cast<size_t>(b)];
    const double low = h - box.below_m - margin, high = h + box.above_m + margin;
    return std::none_of(scratch.begin(), scratch.end(),
                        [&](const Interval& i) { return i.low < high && i.high > low; });
}

}  // namespace

double PathClearance(const BoxModelChecker& checker, const std::vector<PathSample>& path,
                     double cap_m) {
    std::vector<Interval> scratch;
    double clearance = cap_m;
    for (const PathSample& s : path) {
        for (int b = 0; b < kNumBoxes; ++b) {
            // Only margins below the smallest so far can lower it.
            if (ClearBy(checker, b, s, clearance, scratch)) continue;
            double lo = 0, hi = clearance;
            if (!ClearBy(checker, b, s, 0, scratch)) return 0;
            while (hi - lo > 0.001) {
                const double mid = 0.5 * (lo + hi);
                (ClearBy(checker, b, s, mid, scratch) ? lo : hi) = mid;
            }
            clearance = lo;
        }
    }
    return clearance;
}

}  // namespace mocapnav::planner
