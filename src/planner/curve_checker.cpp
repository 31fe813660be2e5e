#include "planner/curve_checker.h"

#include <algorithm>
#include <cmath>

#include "core/budget.h"
#include "core/error.h"

namespace mocapnav::planner {

void LimitHeightRates(std::vector<BoxHeights>& heights, const BoxHeights& neutral, double step_m,
                      const HeightRates& rates) {
    const size_t n = heights.size();
    if (n < 2) return;
    std::vector<double> up(n), down(n);
    for (int b = 0; b < kNumBoxes; ++b) {
        const auto k = static_cast<size_t>(b);
        for (size_t i = 0; i < n; ++i) {
            up[i] = std::max(0.0, heights[i][k] - neutral[k]);
            down[i] = std::max(0.0, neutral[k] - heights[i][k]);
        }
        const double du = rates.rise_per_m * step_m, dd = rates.sink_per_m * step_m;
        for (size_t i = 1; i < n; ++i) {
            up[i] = std::max(up[i], up[i - 1] - du);
            down[i] = std::max(down[i], down[i - 1] - dd);
        }
        for (size_t i = n - 1; i-- > 0;) {
            up[i] = std::max(up[i], up[i + 1] - du);
            down[i] = std::max(down[i], down[i + 1] - dd);
        }
        for (size_t i = 0; i < n; ++i) heights[i][k] = neutral[k] + up[i] - down[i];
    }
}

bool ChainConsistent(const BoxModelParams& p, const BoxHeights& h) {
    constexpr double kSlack = 1e-6;
    for (int i = 0; i < kNumBoxes; ++i) {
        const BoxParams& b = p.boxes[static_cast<size_t>(i)];
        if (h[static_cast<size_t>(i)] < b.lowest_m - kSlack ||
            h[static_cast<size_t>(i)] > b.highest_m + kSlack)
            return false;
    }
    for (int i = 0; i + 1 < kNumBoxes; ++i) {
        const LinkParams& l = p.links[static_cast<size_t>(i)];
        const double rest = p.boxes[static_cast<size_t>(i + 1)].neutral_m -
                            p.boxes[static_cast<size_t>(i)].neutral_m;
        const double gap = h[static_cast<size_t>(i + 1)] - h[static_cast<size_t>(i)];
        const double compress = p.MostCompression(i);
        if (gap < rest - compress - kSlack || gap > rest + l.stretch_m + kSlack) return false;
    }
    return true;
}

bool CurveChecker::Check(const BezierCurve& curve, const Eigen::Vector2d& dir_a,
                         const Eigen::Vector2d& dir_b, std::vector<BoxHeights>* heights_out) const {
    stats_.curves.fetch_add(1, std::memory_order_relaxed);
    if (!Admissible(curve, dir_a, dir_b, limits_)) return false;
    const ArcLengthTable table(curve);
    const int steps = std::max(1, static_cast<int>(std::ceil(table.length() / resolution_m_)));
    const double step = table.length() / steps;
    thread_local std::vector<PoseIntervals> intervals;
    thread_local std::vector<BoxHeights> heights;
    intervals.resize(static_cast<size_t>(steps + 1));
    heights.resize(static_cast<size_t>(steps + 1));
    bool any_moved = false;
    for (int i = 0; i <= steps; ++i) {
        // A long curve (a floor kilometres wide) stops with the planning's budget or an
        // interrupt; the planner then reports which.
        if (i % 64 == 63 && core::StopRequested()) return false;
        const double t = table.ParameterAt(i * step);
        checker_.Query(curve.Point(t), curve.Direction(t), intervals[static_cast<size_t>(i)]);
        const RepairResult r = checker_.Repair(intervals[static_cast<size_t>(i)], mode_);
        stats_.samples.fetch_add(1, std::memory_order_relaxed);
        if (!r.freed) return false;
        if (r.moved) stats_.repaired_samples.fetch_add(1, std::memory_order_relaxed);
        any_moved = any_moved || r.moved;
        heights[static_cast<size_t>(i)] = r.heights;
    }
    if (any_moved) {
        LimitHeightRates(heights, checker_.params().Neutral(), step, rates_);
        for (int i = 0; i <= steps; ++i) {
            const auto k = static_cast<size_t>(i);
            if (!ChainConsistent(checker_.params(), heights[k]) ||
                !checker_.IsFree(intervals[k], heights[k]))
                return false;
        }
    }
    if (heights_out) heights_out->assign(heights.begin(), heights.end());
    return true;
}

double CurveChecker::ValidFraction(const BezierCurve& curve) const {
    const ArcLengthTable table(curve);
    const int steps = std::max(1, static_cast<int>(std::ceil(table.length() / resolution_m_)));
    for (int i = 0; i <= steps; ++i) {
        const double t = table.ParameterAt(table.length() * i / steps);
        if (!checker_.Repair(curve.Point(t), curve.Direction(t), mode_).freed)
            return std::max(0.0, (i - 1.0) / steps);
    }
    return 1.0;
}

}  // namespace mocapnav::planner
