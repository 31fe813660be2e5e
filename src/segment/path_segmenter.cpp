#include "segment/path_segmenter.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace mocapnav::segment {
namespace {

double Deviation(const planner::BoxHeights& h, const planner::BoxHeights& neutral) {
    double d = 0;
    for (size_t b = 0; b < h.size(); ++b) d = std::max(d, std::abs(h[b] - neutral[b]));
    return d;
}

// +1 where the feet box is raised above neutral (a rise), -1 where the head box is sunk below
// it (a lowering), 0 at neutral.
int Kind(const planner::BoxHeights& h, const planner::BoxHeights& neutral, double tolerance) {
    if (h[planner::kFeet] - neutral[planner::kFeet] > tolerance) return 1;
    return neutral[planner::kHead] - h[planner::kHead] > tolerance ? -1 : 0;
}

// The event with its peak: the middle of the frames at (within 0.5% of) the largest deviation,
// as the boxes hold their height over the whole obstacle, which is under the plateau's middle.
PathSegment WithPeak(const std::vector<planner::PathSample>& path,
                     const planner::BoxHeights& neutral, PathSegment e) {
    double best = -1;
    for (int k = e.first; k <= e.last; ++k)
        best = std::max(best, Deviation(path[static_cast<size_t>(k)].heights, neutral));
    int a = -1, b = -1;
    for (int k = e.first; k <= e.last; ++k) {
        if (Deviation(path[static_cast<size_t>(k)].heights, neutral) >= 0.995 * best) {
            if (a < 0) a = k;
            b = k;
        }
    }
    e.peak = (a + b) / 2;
    return e;
}

}  // namespace

std::string SegmentationParams::ToString() const {
    return fmt::format("SegmentationParams(change rate {} m/s, margin {} s, tolerance {} m)",
                       change_rate_mps, margin_s, neutral_tolerance_m);
}

namespace {

// 1. Events: from a strong change, through frames that stay away from neutral, to the last
//    strong change (a rise, its plateau and its fall are one event).
std::vector<PathSegment> FindEvents(const std::vector<planner::PathSample>& path,
                                    const planner::BoxHeights& neutral, double fps,
                                    const SegmentationParams& params) {
    const int n = static_cast<int>(path.size());
    const double tolerance = params.neutral_tolerance_m;
    auto strong = [&](int i) {
        if (i <= 0) return false;
        double rate = 0;
        for (size_t b = 0; b < neutral.size(); ++b) {
            rate = std::max(rate, std::abs(path[static_cast<size_t>(i)].heights[b] -
                                           path[static_cast<size_t>(i - 1)].heights[b]));
        }
        return rate * fps > params.change_rate_mps;
    };
    std::vector<PathSegment> events;
    for (int i = 1; i < n; ++i) {
        if (!strong(i)) continue;
        int j = i;
        while (j + 1 < n && (strong(j + 1) || Deviation(path[static_cast<size_t>(j + 1)].heights,
                                                        neutral) > tolerance))
            ++j;
        // Where the boxes go from sunk straight to raised (or back) without resting at
        // neutral, the event is two: the lowering and the rise, cut where one ends.
        int from = i - 1, kind = 0, kind_at = -1;  // the last sunk or raised frame
        for (int k = i; k <= j; ++k) {
            const int here = Kind(path[static_cast<size_t>(k)].heights, neutral, tolerance);
            if (here == 0) continue;
            if (kind != 0 && here != kind) {
                const int cut = (kind_at + k) / 2;
                events.push_back(WithPeak(path, neutral, {from, cut, true, -1}));
                from = cut + 1;
            }
            kind = here;
            kind_at = k;
        }
        events.push_back(WithPeak(path, neutral, {from, j, true, -1}));
        i = j;
    }
    return events;
}

// 2. Margins. Where two events' margins meet, lowerings merge (the body stays down from one
//    obstacle to the next), while a rise stays an event of its own: a jump merged into a crawl
//    or another jump would be lost. Those two share the frames between them, halved. The path
//    ends walking: the last event's margin leaves a margin's frames for the walk after it (a
//    landing right before the goal still walks out of it), if its own frames do.
std::vector<PathSegment> WithMargins(const std::vector<planner::PathSample>& path,
                                     const planner::BoxHeights& neutral,
                                     const std::vector<PathSegment>& events, int margin,
                                     double tolerance) {
    const int n = static_cast<int>(path.size());
    auto raises = [&](const PathSegment& e) {
        for (int k = e.first; k <= e.last; ++k)
            if (Kind(path[static_cast<size_t>(k)].heights, neutral, tolerance) == 1) return true;
        return false;
    };
    std::vector<PathSegment> merged;
    int previous_last = -1;  // the last frame of the event before, without its margin
    bool previous_raises = false;
    for (PathSegment e : events) {
        const bool up = raises(e);
        const int first = e.first, last = e.last;
        e.first = std::max(0, e.first - margin);
        e.last = std::min(n - 1, e.last + margin);
        if (!merged.empty() && e.first <= merged.back().last + 1) {
            PathSegment& m = merged.back();
            if (up || previous_raises) {
                m.last = (previous_last + first) / 2;
                e.first = m.last + 1;
                merged.push_back(e);
            } else {
                if (Deviation(path[static_cast<size_t>(e.peak)].heights, neutral) >
                    Deviation(path[static_cast<size_t>(m.peak)].heights, neutral))
                    m.peak = e.peak;
                m.last = e.last;
            }
        } else {
            merged.push_back(e);
        }
        previous_last = last;
        previous_raises = up;
    }
    if (!merged.empty() && merged.back().last > n - 1 - margin)
        merged.back().last = std::max(previous_last, n - 1 - margin);
    return merged;
}

}  // namespace

std::vector<PathSegment> SegmentPath(const std::vector<planner::PathSample>& path,
                                     const planner::BoxHeights& neutral, double fps,
                                     const SegmentationParams& params) {
    const int n = static_cast<int>(path.size());
    std::vector<PathSegment> out;
    if (n == 0) return out;
    const int margin = static_cast<int>(std::lround(params.margin_s * fps));
    const std::vector<PathSegment> merged = WithMargins(
        path, neutral, FindEvents(path, neutral, fps, params), margin, params.neutral_tolerance_m);
    // 3. Locomotion fills the gaps. A gap of one frame is no piece (a piece is resampled into
    //    a height vector, which needs two frames): the event before takes it, or at the start
    //    the event after.
    constexpr int kMinPiece = 2;
    int next = 0;
    for (PathSegment e : merged) {
        if (e.first - next >= kMinPiece) {
            out.push_back({next, e.first - 1, false, -1});
        } else if (!out.empty()) {
            out.back().last = e.first - 1;
        } else {
            e.first = next;
        }
        out.push_back(e);
        next = e.last + 1;
    }
    if (n - next >= kMinPiece || out.empty()) {
        out.push_back({next, n - 1, false, -1});
    } else if (next < n) {
        out.back().last = n - 1;
    }
    return out;
}

Eigen::MatrixXd SegmentHeights(const std::vector<planner::PathSample>& path, const PathSegment& s) {
    Eigen::MatrixXd h(5, s.last - s.first + 1);
    for (int f = s.first; f <= s.last; ++f) {
        for (int b = 0; b < 5; ++b)
            h(b, f - s.first) = path[static_cast<size_t>(f)].heights[static_cast<size_t>(b)];
    }
    return h;
}

SegmentParams ComputeSegmentParams(const std::vector<planner::PathSample>& path,
                                   const PathSegment& s, const planner::BoxHeights& neutral) {
    SegmentParams p;
    const planner::PathSample& a = path[static_cast<size_t>(s.first)];
    const planner::PathSample& b = path[static_cast<size_t>(s.last)];
    p.duration_s = b.t_s - a.t_s;
    p.length_m = b.s_m - a.s_m;
    p.speed_mps = p.duration_s > 0 ? p.length_m / p.duration_s : 0;
    double turn = 0;
    for (int f = s.first + 1; f <= s.last; ++f) {
        turn += std::remainder(
            path[static_cast<size_t>(f)].heading_rad - path[static_cast<size_t>(f - 1)].heading_rad,
            2 * 3.14159265358979323846);
    }
    p.turn_rate_dps = p.duration_s > 0 ? turn * 180 / 3.14159265358979323846 / p.duration_s : 0;
    for (int f = s.first; f <= s.last; ++f) {
        const auto& h = path[static_cast<size_t>(f)].heights;
        p.jump_height_m = std::max(p.jump_height_m, h[planner::kFeet] - neutral[planner::kFeet]);
        p.bend_depth_m = std::max(p.bend_depth_m, neutral[planner::kHead] - h[planner::kHead]);
    }
    const int peak = s.peak >= 0 ? s.peak : (s.first + s.last) / 2;
    p.obstacle_s_m = path[static_cast<size_t>(peak)].s_m;
    p.obstacle_t_s = path[static_cast<size_t>(peak)].t_s;
    return p;
}

const std::vector<std::string>& AllowedLabels(const std::vector<planner::PathSample>& path,
                                              const PathSegment& segment) {
    static const std::vector<std::string> kJump = {"jump"}, kCrawl = {"crawl"},
                                          kLowered = {"bend", "crawl"},
                                          kLocomotion = {"walk", "run"};
    if (!segment.event) return kLocomotion;
    bool crawl = false;
    for (int f = segment.first; f <= segment.last; ++f) {
        const planner::HeightHint h = path[static_cast<size_t>(f)].hint;
        if (h == planner::HeightHint::kJump) return kJump;
        crawl = crawl || h == planner::HeightHint::kCrawl;
    }
    return crawl ? kCrawl : kLowered;
}

std::vector<ClassifiedSegment> ClassifySegments(const std::vector<planner::PathSample>& path,
                                                const std::vector<PathSegment>& segments,
                                                const motiondb::BehaviourClassifier& classifier,
                                                const planner::BoxHeights& neutral,
                                                const motiondb::HeightVectorParams& vector,
                                                double window_s) {
    const double fps =
        path.size() > 1 && path[1].t_s > path[0].t_s ? 1.0 / (path[1].t_s - path[0].t_s) : 30.0;
    const int window = std::max(2, static_cast<int>(std::lround(window_s * fps)));
    std::vector<ClassifiedSegment> out;
    for (const PathSegment& s : segments) {
        ClassifiedSegment c;
        c.range = s;
        c.params = ComputeSegmentParams(path, s, neutral);
        PathSegment query = s;
        if (s.event && window_s > 0 && s.peak >= 0 && s.last - s.first + 1 > window * 5 / 4) {
            query.first = std::max(s.first, s.peak - window / 2);
            query.last = std::min(s.last, query.first + window - 1);
            query.first = std::max(s.first, query.last - window + 1);
        }
        const Eigen::VectorXd hv =
            motiondb::MakeHeightVector(SegmentHeights(path, query), vector).values;
        c.unconstrained = classifier.Classify(hv);
        c.classification = classifier.ClassifyAmong(hv, AllowedLabels(path, s));
        c.beyond_reject = c.classification.label == "unknown";
        c.label = c.beyond_reject ? c.classification.nearest_label : c.classification.label;
        out.push_back(std::move(c));
    }
    return out;
}

}  // namespace mocapnav::segment
