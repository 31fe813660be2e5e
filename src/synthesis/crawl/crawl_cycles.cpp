#include "synthesis/crawl/crawl_cycles.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mocapnav::synthesis {
namespace {

constexpr double kMinPeriodS = 0.6, kMaxPeriodS = 3.5;
constexpr double kWorstResidual = 2.0;  // kept: a loop residual at most this times the best
constexpr size_t kMinCycles = 3;        // to blend: fewer leave nothing to blend between

// Where and how the poses of frames [from, to] best repeat, sampled at 30 Hz with headings
// taken out: `lag` (frames) is the first local minimum, within 10% of the lowest, of the mean
// distance between frames that lag apart (a period's multiples repeat as well); `start`, the
// frame within a period of `from` that the frames 0.8-1.2 lags on match best, where a chain
// of cycles loops best. No lag (0) when the frames hold less than two of the shortest periods.
struct Repeat {
    int lag = 0, start = 0;
};

Repeat FindRepeat(const CharacterRig& rig, const SourceMotion& m, int from, int to) {
    const int dt = std::max(1, static_cast<int>(std::lround(m.fps / 30)));
    std::vector<Pose> poses;
    for (int f = from; f <= to; f += dt) poses.push_back(HeadingFree(m, f, TwistYaw));
    const auto n = static_cast<int>(poses.size());
    const int lo = static_cast<int>(std::ceil(kMinPeriodS * m.fps / dt));
    const int hi = std::min(static_cast<int>(kMaxPeriodS * m.fps / dt), n / 2);
    if (hi <= lo + 1) return {};
    auto dist = [&](int i, int j) {
        return PoseDistance(poses[static_cast<size_t>(i)], poses[static_cast<size_t>(j)],
                            rig.unit_to_m);
    };
    std::vector<double> score(static_cast<size_t>(hi + 1), 0.0);
    for (int lag = lo; lag <= hi; ++lag) {
        double sum = 0;
        for (int i = 0; i + lag < n; ++i) sum += dist(i, i + lag);
        score[static_cast<size_t>(lag)] = sum / (n - lag);
    }
    const double lowest = *std::min_element(score.begin() + lo, score.end());
    int lag = static_cast<int>(std::min_element(score.begin() + lo, score.end()) - score.begin());
    for (int l = lo + 1; l < hi; ++l) {
        const double here = score[static_cast<size_t>(l)];
        if (here <= 1.1 * lowest && here <= score[static_cast<size_t>(l - 1)] &&
            here <= score[static_cast<size_t>(l + 1)]) {
            lag = l;
            break;
        }
    }
    int start = 0;
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= lag; ++i) {
        const int last = std::min(n - 1, i + (6 * lag + 4) / 5);
        for (int e = i + (4 * lag) / 5; e <= last; ++e) {
            if (const double d = dist(i, e); d < best) {
                best = d;
                start = i;
            }
        }
    }
    return {lag * dt, from + start * dt};
}

struct Span {
    const SourceMotion* motion;
    int a, b;
};

// Spans of `m` from `a` on, each ending at the frame 0.8-1.2 periods on that best matches the
// reference frame `ref_frame` of `ref`, until `to`.
void CutSpans(const CharacterRig& rig, const SourceMotion& ref, int ref_frame,
              const SourceMotion& m, int a, int to, int period, std::vector<Span>& out) {
    while (true) {
        const int from = a + static_cast<int>(std::lround(0.8 * period));
        const int last = std::min(to, a + static_cast<int>(std::lround(1.2 * period)));
        if (from > last) return;
        const int b = BestMatchingFrame(ref, ref_frame, m, from, last, rig.unit_to_m, TwistYaw);
        if (b < 0) return;
        out.push_back({&m, a, b});
        a = b;
    }
}

// The speed (m/s) the cycles are blended at going straight: the middle of the speeds they
// blend to unclamped (LocomotionBlender::Query), else where a straight query at their median
// speed is answered. A crawl clip's speed and turning go together, so going straight leaves a
// narrow range of speeds, or none.
double StraightSpeed(const LocomotionBlender& cycles) {
    double lo = cycles.max_speed(), hi = cycles.min_speed();
    for (int i = 0; i <= 200; ++i) {
        const double v = cycles.min_speed() + i * (cycles.max_speed() - cycles.min_speed()) / 200;
        if (cycles.Query(v, 0).clamped) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    if (lo <= hi) return 0.5 * (lo + hi);
    std::vector<double> speeds;
    for (const GaitCycle& g : cycles.cycles()) speeds.push_back(g.speed_mps);
    std::nth_element(speeds.begin(), speeds.begin() + static_cast<long>(speeds.size() / 2),
                     speeds.end());
    return cycles.Query(speeds[speeds.size() / 2], 0).speed_mps;
}

}  // namespace

CrawlCycles ExtractCrawlCycles(const CharacterRig& rig, const SourceMotion& m,
                               const SourceMotion& mirrored, int from, int to) {
    CrawlCycles c;
    c.first = c.last = from;
    const auto [period, start] = FindRepeat(rig, m, from, to);
    if (period <= 0) return c;
    c.period_s = period / m.fps;
    std::vector<Span> spans;
    CutSpans(rig, m, start, m, start, to, period, spans);
    const size_t own = spans.size();
    if (own == 0) return c;
    // The mirror image's frame that best matches the reference, within a period of it.
    const int mirror_from = BestMatchingFrame(
        m, start, mirrored, from, std::min(to, start + period), rig.unit_to_m, TwistYaw);
    if (mirror_from >= 0) CutSpans(rig, m, start, mirrored, mirror_from, to, period, spans);
    // Spans that loop much worse than the best of the clip's own are left out (the crawler
    // still settling into the crawl, or turning away).
    std::vector<double> residual;
    for (const Span& s : spans)
        residual.push_back(PoseDistance(HeadingFree(*s.motion, s.a, TwistYaw),
                                        HeadingFree(*s.motion, s.b, TwistYaw), rig.unit_to_m));
    const double best =
        *std::min_element(residual.begin(), residual.begin() + static_cast<long>(own));
    c.first = to;
    for (size_t i = 0; i < spans.size(); ++i) {
        const Span& s = spans[i];
        if (residual[i] > kWorstResidual * best) continue;
        if (s.motion == &m) {
            c.first = std::min(c.first, s.a);
            c.last = std::max(c.last, s.b);
        }
        const SourceMotion& sm = *s.motion;
        const double turn =
            std::remainder(TwistYaw(sm.poses[static_cast<size_t>(s.b)].rotations[0]) -
                               TwistYaw(sm.poses[static_cast<size_t>(s.a)].rotations[0]),
                           2 * M_PI);
        // Sampled at 60 Hz: at a gait cycle's 64 phases a crawl cycle of seconds loses the
        // clip's detail, and the switches in and out of it jump.
        const int phases =
            std::max(kPhaseSamples, static_cast<int>(std::lround((s.b - s.a) / sm.fps * 60)));
        c.cycles.push_back(CutCycle(
            rig, sm, s.a, s.b, [&](double phase) { return s.a + phase * (s.b - s.a); }, turn,
            phases));
    }
    if (c.cycles.size() >= kMinCycles) {
        c.blender = std::make_shared<LocomotionBlender>(c.cycles);
        c.straight_speed_mps = StraightSpeed(*c.blender);
    }
    return c;
}

}  // namespace mocapnav::synthesis
