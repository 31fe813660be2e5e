#include "synthesis/crawl/crawl_length.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "anim/sequence_smoothing.h"

namespace mocapnav::synthesis {

double AlongM(const CharacterRig& rig, const SourceMotion& m, int from, int f, double yaw) {
    return (m.poses[static_cast<size_t>(f)].root_position -
            m.poses[static_cast<size_t>(from)].root_position)
               .dot(Dir(yaw)) *
           rig.unit_to_m;
}

PlacedStretch Place(const CharacterRig& rig, const ClipStretch& s, double yaw, double s_m) {
    PlacedStretch p;
    p.stretch = s;
    p.yaw = yaw;
    p.s_m = s_m;
    p.length_m = AlongM(rig, *s.motion, s.first, s.last, yaw);
    return p;
}

void MatchCrawlFrames(const CharacterRig& rig, CrawlSources& c) {
    const SourceMotion& m = *c.crawl.motion;
    // Pose distances between crawling frames (every other one, 0.5 s in from either end),
    // once per library: where the crawl may be cut to loop or shorten it.
    const int fps = static_cast<int>(std::lround(m.fps));
    c.match_from = c.crawl_from + fps / 2;
    c.match_count = std::max(0, (c.crawl_to - fps / 2 - c.match_from) / 2 + 1);
    const auto k = static_cast<size_t>(c.match_count);
    c.match.assign(k * k, 0.0);
    for (size_t i = 0; i < k; ++i) {
        for (size_t j = i + 1; j < k; ++j) {
            const double d =
                PoseDistance(m.poses[static_cast<size_t>(c.MatchFrame(i))],
                             m.poses[static_cast<size_t>(c.MatchFrame(j))], rig.unit_to_m);
            c.match[i * k + j] = c.match[j * k + i] = d;
        }
    }
}

double CrawlSway::Weight(double c) const { return SmoothStep(std::min(c - in, out - c) / ramp); }

namespace {

// The crawl is played at its captured rate: played faster, its dragging toes slide.
constexpr double kCrawlRate = 1.0;

// The sway of the crawl clip's root across `yaw` about its track smoothed over 1.5 s (longer
// than a crawl cycle, 3 s with the sway's two sides).
std::shared_ptr<const CrawlSway> MakeSway(const SourceMotion& m, int in, int out, double yaw) {
    auto sway = std::make_shared<CrawlSway>();
    const Eigen::Vector3d side = Side(yaw);
    std::vector<double> across(m.poses.size());
    for (size_t f = 0; f < m.poses.size(); ++f)
        across[f] = Flat(m.poses[f].root_position).dot(side);
    const double sigma = 1.5 * m.fps;
    const std::vector<double> track =
        GaussianSmooth(across, static_cast<int>(std::ceil(3 * sigma)), sigma);
    sway->offset.resize(across.size());
    for (size_t f = 0; f < across.size(); ++f) sway->offset[f] = across[f] - track[f];
    sway->in = in;
    sway->out = out;
    sway->ramp = std::max(1, static_cast<int>(std::lround(m.fps)));
    return sway;
}

// The distance (m) the blend of `cycles` covers in one cycle at `speed_mps`, going straight.
double StrideAt(const LocomotionBlender& cycles, double speed_mps) {
    return cycles.Stride(cycles.Query(speed_mps, 0));
}

// The crawl covering at least `length_m`: the clip's frames from lying (or the bridge) to its
// first cycle, as many whole cycles blended as the rest needs (up to one more than exactly),
// and the clip's frames from its last cycle on.
std::vector<PlacedStretch> BlendedCrawl(const CharacterRig& rig, const CrawlSources& c, double yaw,
                                        double length_m, std::vector<std::string>& notes) {
    const SourceMotion& m = *c.crawl.motion;
    const int in = c.crawl.first, out = c.crawl.last;
    const std::shared_ptr<const CrawlSway> sway = MakeSway(m, in, out, yaw);
    std::vector<PlacedStretch> placed;
    auto play = [&](const ClipStretch& stretch) {
        if (stretch.last <= stretch.first) return;  // the bridge's end pose is the cycle's
        placed.push_back(Place(rig, stretch, yaw, 0));
        placed.back().rate = kCrawlRate;
        placed.back().sway = sway;
    };
    const CrawlCycles& cc = c.cycles;
    play({&m, in, cc.first});
    const double ends = AlongM(rig, m, in, cc.first, yaw) + AlongM(rig, m, cc.last, out, yaw);
    const double rest = length_m - ends;
    const LocomotionBlender& blender = *cc.blender;
    const double speed = cc.straight_speed_mps;
    const double stride = StrideAt(blender, speed);
    const int count = rest > 0 ? static_cast<int>(std::ceil(rest / stride)) : 0;
    if (count > 0) {
        PlacedStretch cycles;
        cycles.stretch = {&m, cc.first, cc.last};
        cycles.yaw = yaw;
        cycles.cycles = cc.blender;
        cycles.speed_mps = speed;
        cycles.length_m = count * stride;
        placed.push_back(cycles);
        notes.push_back(fmt::format(
            "crawl {} cycles blended from {} ({} and mirrored, {:.2f}-{:.2f} m/s, turning up "
            "to {:.1f} deg/s) at {:.2f} m/s over {:.2f} m",
            count, blender.cycles().size(), m.clip, blender.min_speed(), blender.max_speed(),
            blender.max_turn_rate() * 180 / M_PI, cycles.speed_mps, cycles.length_m));
    }
    play({&m, cc.last, out});
    double s = 0;
    for (PlacedStretch& p : placed) {
        p.s_m = s;
        s += p.length_m;
    }
    return placed;
}

// The crawl covering at least `length_m`: its stretch from lying to lying, with the part
// between two well-matching crawling frames skipped (shorter) or repeated (longer).
std::vector<PlacedStretch> LoopedCrawl(const CharacterRig& rig, const CrawlSources& c, double yaw,
                                       double length_m, std::vector<std::string>& notes) {
    const SourceMotion& m = *c.crawl.motion;
    const int in = c.crawl.first, out = c.crawl.last;
    const int fps = static_cast<int>(std::lround(m.fps));
    auto d = [&](int f) { return AlongM(rig, m, in, f, yaw); };
    const double available = d(out);
    int best_x = -1, best_y = -1;
    double best = std::numeric_limits<double>::infinity(), step_m = 0, best_pose = 0;
    const bool shorter = length_m < available;
    const auto k = static_cast<size_t>(c.match_count);
    if (!shorter || available - length_m >= 0.1) {
        for (size_t i = 0; i < k; ++i) {
            for (size_t j = 0; j < k; ++j) {
                const int x = c.MatchFrame(i), y = c.MatchFrame(j);
                const double gap = d(y) - d(x);  // skipped (> 0) or repeated (< 0) distance
                if (shorter ? (y <= x || gap > available - length_m) : (x - y < fps || gap > -0.25))
                    continue;
                const double pose = c.match[i * k + j];
                const double cost = pose + (shorter ? 4 * (available - length_m - gap) : 0.0);
                if (cost < best) {
                    best = cost;
                    best_x = x;
                    best_y = y;
                    step_m = gap;
                    best_pose = pose;
                }
            }
        }
        if (best_x < 0)
            notes.push_back("no pair of crawl frames to cut at: the whole crawl is played");
    }
    std::vector<ClipStretch> parts = {c.crawl};
    if (best_x >= 0) {
        parts = {{&m, in, best_x}};
        const int repeats =
            shorter ? 0 : static_cast<int>(std::ceil((length_m - available) / -step_m)) - 1;
        for (int r = 0; r < repeats; ++r) parts.push_back({&m, best_y, best_x});
        parts.push_back({&m, best_y, out});
        notes.push_back(fmt::format(
            "crawl clip {} frames {}-{}, {} {:.2f} m between frames {} and {} (pose distance "
            "{:.2f} rad){}",
            m.clip, in, out, shorter ? "skipping" : "repeating", std::abs(step_m), best_x, best_y,
            best_pose, repeats > 0 ? fmt::format(", {} times", repeats + 1) : ""));
    }
    std::vector<PlacedStretch> placed;
    double s = 0;
    for (const ClipStretch& p : parts) {
        placed.push_back(Place(rig, p, yaw, s));
        s += placed.back().length_m;
    }
    const std::shared_ptr<const CrawlSway> sway = MakeSway(m, in, out, yaw);
    for (PlacedStretch& p : placed) {
        p.rate = kCrawlRate;
        p.sway = sway;
    }
    return placed;
}

}  // namespace

std::vector<PlacedStretch> CrawlStretches(const CharacterRig& rig, const CrawlSources& c,
                                          double yaw, double length_m,
                                          std::vector<std::string>& notes) {
    if (c.cycles.blender) return BlendedCrawl(rig, c, yaw, length_m, notes);
    const size_t n = c.cycles.cycles.size();
    notes.push_back(fmt::format(
        "{} cycle{} of {} loop{} well enough to blend, fewer than 3: looped, not blended", n,
        n == 1 ? "" : "s", c.crawl.motion->clip, n == 1 ? "s" : ""));
    return LoopedCrawl(rig, c, yaw, length_m, notes);
}

}  // namespace mocapnav::synthesis
