#include "planner/path_postprocess.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/stage.h"
#include "planner/planning_context.h"

namespace mocapnav::planner {
namespace {

BezierCurve Segment(const Waypoint& a, const Waypoint& b, const LocalPathLimits& limits) {
    return DirectedCurve(a.position, a.direction, b.position, b.direction, limits);
}

bool Connects(const CurveChecker& curves, const Waypoint& a, const Waypoint& b) {
    return curves.Check(Segment(a, b, curves.limits()), a.direction, b.direction);
}

void ShortcutRange(const CurveChecker& curves, const std::vector<Waypoint>& path, size_t i,
                   size_t j, std::vector<Waypoint>& out, SmoothingStats& stats) {
    if (j - i > 1) {
        ++stats.shortcut_checks;
        if (Connects(curves, path[i], path[j])) {
            ++stats.shortcuts;
        } else {
            const size_t mid = (i + j) / 2;
            ShortcutRange(curves, path, i, mid, out, stats);
            ShortcutRange(curves, path, mid, j, out, stats);
            return;
        }
    }
    out.push_back(path[j]);
}

// Chain of curves with cumulative arc-length tables, for sampling by arc length.
struct Chain {
    std::vector<BezierCurve> curves;
    std::vector<ArcLengthTable> tables;
    std::vector<double> start;  // arc length at the start of each curve
    double length = 0;

    Chain(const std::vector<Waypoint>& path, const LocalPathLimits& limits) {
        for (size_t i = 0; i + 1 < path.size(); ++i) {
            curves.push_back(Segment(path[i], path[i + 1], limits));
            tables.emplace_back(curves.back());
            start.push_back(length);
            length += tables.back().length();
        }
    }
    void At(double s, Eigen::Vector2d& p, Eigen::Vector2d& dir) const {
        size_t k =
            static_cast<size_t>(std::upper_bound(start.begin(), start.end(), s) - start.begin());
        k = k == 0 ? 0 : k - 1;
        const double t = tables[k].ParameterAt(s - start[k]);
        p = curves[k].Point(t);
        dir = curves[k].Direction(t);
    }
};

// Max filter of the rise (up) and sink (down) of each box over +-`half` samples.
void WidenRequirements(std::vector<BoxHeights>& h, const BoxHeights& neutral, int half) {
    if (half <= 0) return;
    const std::vector<BoxHeights> src = h;
    const int n = static_cast<int>(h.size());
    for (int i = 0; i < n; ++i) {
        for (int b = 0; b < kNumBoxes; ++b) {
            const auto k = static_cast<size_t>(b);
            double up = 0, down = 0;
            for (int j = std::max(0, i - half); j <= std::min(n - 1, i + half); ++j) {
                up = std::max(up, src[static_cast<size_t>(j)][k] - neutral[k]);
                down = std::max(down, neutral[k] - src[static_cast<size_t>(j)][k]);
            }
            h[static_cast<size_t>(i)][k] = neutral[k] + up - down;
        }
    }
}

HeightHint Hint(const BoxModelParams& p, const BoxHeights& h) {
    constexpr double kTolerance = 0.02;
    double up = 0, down = 0;
    for (int i = 0; i < kNumBoxes; ++i) {
        const double d = h[static_cast<size_t>(i)] - p.boxes[static_cast<size_t>(i)].neutral_m;
        up = std::max(up, d);
        down = std::max(down, -d);
    }
    if (up < kTolerance && down < kTolerance) return HeightHint::kWalk;
    if (up >= down) return HeightHint::kJump;
    // Crawling: the head below 40% of the stature, deeper than any bend of the shared data
    // (02_06 takes the head down to 0.70 m, 45% of its subject's 1.57 m).
    return h[kNumBoxes - 1] < 0.4 * p.stature_m ? HeightHint::kCrawl : HeightHint::kBend;
}

}  // namespace

std::vector<Waypoint> ShortcutPath(const CurveChecker& curves, const std::vector<Waypoint>& path,
                                   SmoothingStats& stats) {
    std::vector<Waypoint> current = path;
    for (int pass = 0; pass < 8 && current.size() > 2; ++pass) {
        std::vector<Waypoint> out{current.front()};
        ShortcutRange(curves, current, 0, current.size() - 1, out, stats);
        const bool changed = out.size() != current.size();
        current = std::move(out);
        if (!changed) break;
    }
    return current;
}

std::vector<Waypoint> SmoothPath(const CurveChecker& curves, const std::vector<Waypoint>& path,
                                 int passes, SmoothingStats& stats) {
    std::vector<Waypoint> w = path;
    for (int pass = 0; pass < passes; ++pass) {
        bool changed = false;
        for (size_t i = 1; i + 1 < w.size(); ++i) {
            Eigen::Vector2d d = w[i + 1].position - w[i - 1].position;
            if (d.norm() < 1e-9) continue;
            d.normalize();
            if (d.dot(w[i].direction) <= 0 || (d - w[i].direction).norm() < 1e-4) continue;
            Waypoint candidate = w[i];
            candidate.direction = d;
            ++stats.smoothing_checks;
            if (Connects(curves, w[i - 1], candidate) && Connects(curves, candidate, w[i + 1])) {
                w[i] = candidate;
                ++stats.smoothing_accepted;
                changed = true;
            }
        }
        if (!changed) break;
    }
    return w;
}

double PathLength(const std::vector<Waypoint>& path, const LocalPathLimits& limits) {
    double s = 0;
    for (size_t i = 0; i + 1 < path.size(); ++i)
        s += Segment(path[i], path[i + 1], limits).Length();
    return s;
}

std::string_view HeightHintName(HeightHint hint) {
    switch (hint) {
        case HeightHint::kWalk:
            return "walk";
        case HeightHint::kJump:
            return "jump";
        case HeightHint::kBend:
            return "bend";
        case HeightHint::kCrawl:
            return "crawl";
    }
    return "?";
}

SampledPath SamplePath(const PlanningContext& context, const std::vector<Waypoint>& path) {
    SampledPath out;
    const PlannerSettings& s = context.settings();
    const BoxModelChecker& checker = context.checker();
    const Chain chain(path, s.limits);
    const double frame_step = s.walk_speed_mps / s.fps;
    const int dense = std::max(2, static_cast<int>(std::ceil(chain.length / s.dense_check_m)) + 1);
    const double step = chain.length / (dense - 1);
    std::vector<BoxHeights> h(static_cast<size_t>(dense));
    std::vector<PoseIntervals> iv(static_cast<size_t>(dense));
    for (int i = 0; i < dense; ++i) {
        Eigen::Vector2d p, dir;
        chain.At(i * step, p, dir);
        checker.Query(p, dir, iv[static_cast<size_t>(i)]);
        const RepairResult r = checker.Repair(iv[static_cast<size_t>(i)], context.mode());
        if (!r.freed) {
            out.reason = fmt::format("at {:.2f} m along the path ({:.2f}, {:.2f}): {}", i * step,
                                     p.x(), p.y(), r.why);
            return out;
        }
        h[static_cast<size_t>(i)] = r.heights;
    }
    const BoxHeights neutral = context.params().Neutral();
    WidenRequirements(h, neutral, static_cast<int>(std::ceil(frame_step / step)));
    LimitHeightRates(h, neutral, step, context.curves().rates());
    for (int i = 0; i < dense; ++i) {
        const auto k = static_cast<size_t>(i);
        if (!ChainConsistent(context.params(), h[k]) || !checker.IsFree(iv[k], h[k])) {
            out.reason = fmt::format(
                "the rate-limited heights collide {:.2f} m along the path (obstacles too close "
                "above and below one another)",
                i * step);
            return out;
        }
    }
    const int frames = std::max(2, static_cast<int>(std::ceil(chain.length / frame_step)) + 1);
    for (int f = 0; f < frames; ++f) {
        PathSample ps;
        ps.s_m = std::min(chain.length, f * frame_step);
        ps.t_s = ps.s_m / s.walk_speed_mps;
        Eigen::Vector2d dir;
        chain.At(ps.s_m, ps.position, dir);
        ps.heading_rad = std::atan2(dir.y(), dir.x());
        ps.heights = h[static_cast<size_t>(std::lround(ps.s_m / step))];
        ps.hint = Hint(context.params(), ps.heights);
        out.samples.push_back(ps);
    }
    const double hit = FirstCollision(checker, out.samples, s.dense_check_m);
    if (hit >= 0) {
        out.reason = fmt::format("dense re-check finds a collision {:.3f} m along the path", hit);
        return out;
    }
    out.valid = true;
    return out;
}

double FirstCollision(const BoxModelChecker& checker, const std::vector<PathSample>& samples,
                      double step_m) {
    for (size_t i = 0; i + 1 < samples.size(); ++i) {
        const PathSample& a = samples[i];
        const PathSample& b = samples[i + 1];
        const int n = std::max(1, static_cast<int>(std::ceil((b.s_m - a.s_m) / step_m)));
        for (int k = 0; k <= n; ++k) {
            const double f = static_cast<double>(k) / n;
            BoxHeights h;
            for (int j = 0; j < kNumBoxes; ++j) {
                h[static_cast<size_t>(j)] = (1 - f) * a.heights[static_cast<size_t>(j)] +
                                            f * b.heights[static_cast<size_t>(j)];
            }
            const double heading = a.heading_rad + f * std::remainder(b.heading_rad - a.heading_rad,
                                                                      2 * 3.14159265358979323846);
            const Eigen::Vector2d p = (1 - f) * a.position + f * b.position;
            if (!checker.IsFree(p, Eigen::Vector2d(std::cos(heading), std::sin(heading)), h))
                return a.s_m + f * (b.s_m - a.s_m);
        }
    }
    return -1;
}

}  // namespace mocapnav::planner
