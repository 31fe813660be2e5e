#include "synthesis/crawl/crawl_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include <fmt/format.h>

#include "anim/sequence_smoothing.h"
#include "synthesis/crawl/crawl_bridge.h"
#include "synthesis/crawl/crawl_length.h"
#include "synthesis/crawl/crawl_support_planting.h"
#include "synthesis/locomotion/gait_cycles.h"
#include "synthesis/locomotion/locomotion_controller.h"

namespace mocapnav::synthesis {
namespace {

constexpr double kMarginM = 0.05;         // kept between the obstacle and anything above it
constexpr double kLyingS = 0.5;           // lying frames kept before and after the crawl
constexpr double kKeepToPathEaseS = 2.0;  // KeepToPath

double PelvisM(const CharacterRig& rig, const SourceMotion& m, int f) {
    return m.poses[static_cast<size_t>(f)].root_position.y() * rig.unit_to_m;
}

// The direction a stretch maps onto the path: where its root travels, or, for a stretch done
// on the spot (lying down, getting up), the body's axis from pelvis to head where it lies.
double StretchYaw(const CharacterRig& rig, const ClipStretch& s) {
    const SourceMotion& m = *s.motion;
    const Eigen::Vector3d travel = Flat(m.poses[static_cast<size_t>(s.last)].root_position -
                                        m.poses[static_cast<size_t>(s.first)].root_position);
    if (travel.norm() * rig.unit_to_m >= 0.3) return std::atan2(travel.x(), travel.z());
    Eigen::Vector3d best = Eigen::Vector3d::UnitZ();
    double longest = -1;
    Eigen::Matrix3Xd p;
    for (int f : {s.first, s.last}) {
        PoseJointPositions(*rig.skeleton, m.poses[static_cast<size_t>(f)], p);
        const Eigen::Vector3d axis = Flat(p.col(rig.parts[mocap::BodyPart::kHead]) - p.col(0));
        if (axis.norm() > longest) {
            longest = axis.norm();
            best = axis;
        }
    }
    return std::atan2(best.x(), best.z());
}

// How far ahead of (`ahead`) or behind the stretch's start any part of the body above
// `height_m` (below it, when not `above`) reaches over the stretches `group` (placed one after
// another from 0); -inf (ahead) or +inf (behind) when no part is that high (or low).
double HighReach(const CharacterRig& rig, const std::vector<PlacedStretch>& group, double height_m,
                 bool ahead, bool above = true) {
    double reach =
        ahead ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    double offset = 0;
    Eigen::Matrix3Xd p;
    const int head = rig.parts[mocap::BodyPart::kHead];
    // A pose of `m` at `f`, its root at `at` along the path.
    auto reach_of = [&](const SourceMotion& m, int f, double yaw, double at) {
        const Pose& pose = m.poses[static_cast<size_t>(f)];
        PoseJointPositions(*rig.skeleton, pose, p);
        const double head_top = HeadTopHeight(rig, pose) * rig.unit_to_m;
        for (Eigen::Index j = 0; j < p.cols(); ++j) {
            const double h = j == head ? head_top : p(1, j) * rig.unit_to_m;
            if (above ? h <= height_m : h >= height_m) continue;
            const double a = at + (p.col(j) - p.col(0)).dot(Dir(yaw)) * rig.unit_to_m;
            reach = ahead ? std::max(reach, a) : std::min(reach, a);
        }
    };
    for (const PlacedStretch& g : group) {
        const SourceMotion& m = *g.stretch.motion;
        if (g.bridge()) {
            // Either end's pose anywhere along the bridge's travel: its poses in between are
            // no higher than the higher end's.
            for (const double at : {offset, offset + g.length_m}) {
                reach_of(m, g.stretch.first, g.yaw, at);
                reach_of(*g.bridge_to.motion, g.bridge_to.first, g.bridge_yaw, at);
            }
        } else if (g.blended()) {
            // The frames the cycles were cut from, spread over the blend's travel.
            const double span = std::max(1, g.stretch.last - g.stretch.first);
            for (int f = g.stretch.first; f <= g.stretch.last; ++f)
                reach_of(m, f, g.yaw, offset + (f - g.stretch.first) / span * g.length_m);
        } else {
            for (int f = g.stretch.first; f <= g.stretch.last; ++f)
                reach_of(m, f, g.yaw, offset + AlongM(rig, m, g.stretch.first, f, g.yaw));
        }
        offset += g.length_m;
    }
    return reach;
}

double ZeroIfNone(double reach) { return std::isfinite(reach) ? reach : 0.0; }

// The first frame in [from, to) (stepping by `step`) where `pred` holds, else `to - step`.
template <class Pred>
int FirstWhere(int from, int to, int step, Pred pred) {
    for (int f = from; f != to; f += step)
        if (pred(f)) return f;
    return to - step;
}

}  // namespace

bool CrawlSources::complete() const {
    return walk_to_crouch.motion && (!lies || (crouch_to_lie.motion && lie_to_crouch.motion)) &&
           crawl.motion && crouch_to_walk.motion && crawl_to > crawl_from;
}

namespace {

double LowestPelvisM(const CharacterRig& rig, const SourceMotion& m, int a, int b) {
    double v = 1e9;
    for (int f = a; f <= b; ++f) v = std::min(v, PelvisM(rig, m, f));
    return v;
}

int Fps(const SourceMotion& m) { return static_cast<int>(std::lround(m.fps)); }

// Walk to crouch: 1.8 s of walking into the squat, ending 0.2 s after it is reached.
ClipStretch CutWalkToCrouch(const CharacterRig& rig, const SourceMotion* m) {
    const int n = m->num_frames(), fps = Fps(*m);
    const double low = LowestPelvisM(rig, *m, 0, n - 1);
    const int squat = FirstWhere(0, n, 1, [&](int f) { return PelvisM(rig, *m, f) <= low + 0.02; });
    return {m, std::max(0, squat + fps / 5 - 9 * fps / 5), std::min(n - 1, squat + fps / 5)};
}

// Crouch to lie: from its start until 0.3 s after the pelvis reaches the floor.
ClipStretch CutCrouchToLie(const CharacterRig& rig, const SourceMotion* m) {
    const int n = m->num_frames(), fps = Fps(*m);
    const double low = LowestPelvisM(rig, *m, 0, n - 1);
    const int down = FirstWhere(0, n, 1, [&](int f) { return PelvisM(rig, *m, f) <= low + 0.02; });
    return {m, 0, std::min(n - 1, down + 3 * fps / 10)};
}

// Lie to crouch: from 0.3 s before the push-up until 0.2 s after the crouch.
ClipStretch CutLieToCrouch(const CharacterRig& rig, const SourceMotion* m) {
    const int n = m->num_frames(), fps = Fps(*m);
    const double rest = PelvisM(rig, *m, 0);
    const int up = FirstWhere(0, n, 1, [&](int f) { return PelvisM(rig, *m, f) > rest + 0.03; });
    double high = 0;
    for (int f = up; f < n; ++f) high = std::max(high, PelvisM(rig, *m, f));
    const int crouch =
        FirstWhere(up, n, 1, [&](int f) { return PelvisM(rig, *m, f) >= high - 0.02; });
    return {m, std::max(0, up - 3 * fps / 10), std::min(n - 1, crouch + fps / 5)};
}

// Crouch to walk: from 0.3 s before standing up to 2.5 s later.
ClipStretch CutCrouchToWalk(const CharacterRig& rig, const SourceMotion* m) {
    const int n = m->num_frames(), fps = Fps(*m);
    const double squat = PelvisM(rig, *m, 0);
    const int up = FirstWhere(0, n, 1, [&](int f) { return PelvisM(rig, *m, f) > squat + 0.03; });
    const int first = std::max(0, up - 3 * fps / 10);
    return {m, first, std::min(n - 1, first + 5 * fps / 2)};
}

// The longest run of frames in [from, to] on all fours (both hands below the hips: the SFU
// crawler waves a hand at 11.3 s): its last frame and its length.
std::pair<int, int> LongestRunOnAllFours(const CharacterRig& rig, const SourceMotion& m,
                                         const std::vector<SupportChain>& chains, int from,
                                         int to) {
    std::vector<int> wrists;
    for (const SupportChain& chain : chains)
        if (chain.arm) wrists.push_back(chain.joints[2]);
    Eigen::Matrix3Xd q;
    int run = 0, best = 0, best_end = from;
    for (int f = from; f <= to; ++f) {
        PoseJointPositions(*rig.skeleton, m.poses[static_cast<size_t>(f)], q);
        const bool fours =
            std::all_of(wrists.begin(), wrists.end(), [&](int w) { return q(1, w) < q(1, 0); });
        run = fours ? run + 1 : 0;
        if (run > best) {
            best = run;
            best_end = f;
        }
    }
    return {best_end, best};
}

// The frame of [from, to] with the knees and hands lowest (all four down, not one mid-step).
int LowestSupports(const CharacterRig& rig, const SourceMotion& m,
                   const std::vector<SupportChain>& chains, int from, int to) {
    Eigen::Matrix3Xd q;
    int best_f = from;
    double lowest_sum = std::numeric_limits<double>::infinity();
    for (int f = from; f <= to; ++f) {
        PoseJointPositions(*rig.skeleton, m.poses[static_cast<size_t>(f)], q);
        double here = 0;
        for (const SupportChain& chain : chains) here += q(1, chain.support());
        if (here < lowest_sum) {
            lowest_sum = here;
            best_f = f;
        }
    }
    return best_f;
}

// On all fours from end to end, no lying either side: the longest run on all fours, 0.5 s in
// from either end. The ends are bridged from the crouch and back (PlacedStretch::bridge): each
// is the frame, 0.5-1.5 s inside the run, with the knees and hands lowest: all four down, not
// one mid-step.
void TrimToAllFours(const CharacterRig& rig, const SourceMotion& m, int lying, CrawlSources& c) {
    const int n = m.num_frames();
    const std::vector<SupportChain> chains = CrawlSupportChains(rig);
    const auto [best_end, best] = LongestRunOnAllFours(rig, m, chains, c.crawl_from, c.crawl_to);
    const int run_from = best_end - best + 1, span = 2 * lying;
    c.crawl_from = LowestSupports(rig, m, chains, std::min(n - 1, run_from + lying),
                                  std::min(n - 1, run_from + lying + span));
    c.crawl_to = LowestSupports(rig, m, chains, std::max(c.crawl_from, best_end - lying - span),
                                std::max(c.crawl_from, best_end - lying));
}

// Crawl: the frames with the pelvis off the floor (above the middle of its height lying and
// its median, mostly crawling), and lying frames either side; its top, and its cycles.
void CutCrawl(const CharacterRig& rig, const SourceMotion* m, bool lie, CrawlSources& c) {
    const int n = m->num_frames(), lying = static_cast<int>(std::lround(kLyingS * m->fps));
    std::vector<double> h(static_cast<size_t>(n));
    for (int f = 0; f < n; ++f) h[static_cast<size_t>(f)] = PelvisM(rig, *m, f);
    const double low = *std::min_element(h.begin(), h.end());
    std::nth_element(h.begin(), h.begin() + n / 2, h.end());
    const double off_floor = 0.5 * (low + h[static_cast<size_t>(n / 2)]);
    const auto above = [&](int f) { return PelvisM(rig, *m, f) > off_floor; };
    // After the crawler is first down (the ACCAD crawl starts lying, the SFU one standing).
    const int down = FirstWhere(0, n, 1, [&](int f) { return !above(f); });
    c.crawl_from = FirstWhere(down, n, 1, above);
    c.crawl_to = FirstWhere(n - 1, -1, -1, above);
    if (!lie) TrimToAllFours(rig, *m, lying, c);
    c.crawl =
        lie ? ClipStretch{m, std::max(0, c.crawl_from - lying), std::min(n - 1, c.crawl_to + lying)}
            : ClipStretch{m, c.crawl_from, c.crawl_to};
    Eigen::Matrix3Xd p;
    for (int f = c.crawl.first; f <= c.crawl.last; ++f) {
        const Pose& pose = m->poses[static_cast<size_t>(f)];
        PoseJointPositions(*rig.skeleton, pose, p);
        c.crawl_top_m = std::max({c.crawl_top_m, HeadTopHeight(rig, pose) * rig.unit_to_m,
                                  p.row(1).maxCoeff() * rig.unit_to_m});
    }
    // Its cycles, 0.5 s in from the lying ends, once per library.
    const int in = lie ? static_cast<int>(std::lround(m->fps / 2)) : 0;
    c.cycles = ExtractCrawlCycles(rig, *m, Mirror(rig, *m), c.crawl_from + in, c.crawl_to - in);
    if (!c.cycles.blender) MatchCrawlFrames(rig, c);
}

}  // namespace

CrawlSources MakeCrawlSources(const CharacterRig& rig,
                              const std::array<const SourceMotion*, 5>& motions, bool lie) {
    CrawlSources c;
    c.lies = lie;
    static const char* kSteps[5] = {"walk to crouch", "crouch to lie", "crawl", "lie to crouch",
                                    "crouch to walk"};
    for (size_t i = 0; i < motions.size(); ++i) {
        if (!lie && (i == 1 || i == 3)) continue;
        if (!motions[i]) c.missing += (c.missing.empty() ? "" : ", ") + std::string(kSteps[i]);
    }
    if (!c.missing.empty()) return c;
    c.walk_to_crouch = CutWalkToCrouch(rig, motions[0]);
    if (lie) c.crouch_to_lie = CutCrouchToLie(rig, motions[1]);
    CutCrawl(rig, motions[2], lie, c);
    if (lie) c.lie_to_crouch = CutLieToCrouch(rig, motions[3]);
    c.crouch_to_walk = CutCrouchToWalk(rig, motions[4]);
    return c;
}

namespace {

// The clip's own cycles that go on from its frame `s.first` and into its frame `s.last`: the
// blend starts as the one and ends as the other, so the clip's frames played before and after
// join it with no jump.
BlendEnds ClipCycleEnds(const LocomotionBlender& cycles, const ClipStretch& s) {
    BlendEnds ends;
    for (size_t i = 0; i < cycles.cycles().size(); ++i) {
        const GaitCycle& c = cycles.cycles()[i];
        if (c.mirrored || c.clip != s.motion->clip) continue;
        if (c.first_frame == s.first) ends.first_cycle = static_cast<int>(i);
        if (c.last_frame == s.last) ends.last_cycle = static_cast<int>(i);
    }
    return ends;
}

// The blended cycles' frames `frames` (of stretch `p`) moved sideways onto the path on
// average: each cycle sways about the line from its first frame to its last, and a crawler's
// pelvis may keep to one side of it. Eased in and out over 2 s at either end, where the clip's
// own frames join: a shorter ease makes the legs' planting jump at the cut, and centring every
// cycle on its own line instead makes the elbows slide.
void KeepToPath(const FilePath& path, const PlacedStretch& p, double fps,
                std::span<SynthFrame> frames) {
    const auto n = static_cast<int>(frames.size());
    if (n < 2) return;
    const double step = p.length_m / n;
    std::vector<Eigen::Vector3d> side(static_cast<size_t>(n));  // across the path, per frame
    double mean = 0;
    for (int i = 0; i < n; ++i) {
        const auto k = static_cast<size_t>(i);
        const PathPoint pt = path.At(p.s_m + i * step);
        side[k] = Side(pt.yaw);
        mean += (frames[k].pose.root_position - pt.position).dot(side[k]);
    }
    mean /= n;
    const double ease = std::max(1.0, kKeepToPathEaseS * fps);
    for (int i = 0; i < n; ++i) {
        const auto k = static_cast<size_t>(i);
        frames[k].pose.root_position -= SmoothStep(std::min(i, n - 1 - i) / ease) * mean * side[k];
    }
}

}  // namespace

namespace {

// Stretches one after another from 0.
std::vector<PlacedStretch> OneAfterAnother(std::vector<PlacedStretch> steps) {
    double s = 0;
    for (PlacedStretch& step : steps) {
        step.s_m = s;
        s += step.length_m;
    }
    return steps;
}

double TotalLengthM(const std::vector<PlacedStretch>& g) {
    double l = 0;
    for (const PlacedStretch& p : g) l += p.length_m;
    return l;
}

// Down to the crouch and lying (or a bridge onto all fours), and up again, each from 0.
std::pair<std::vector<PlacedStretch>, std::vector<PlacedStretch>> EntryAndExit(
    const CharacterRig& rig, const CrawlSources& c, double crawl_yaw) {
    auto placed = [&](const ClipStretch& step) {
        return Place(rig, step, StretchYaw(rig, step), 0);
    };
    if (c.lies) {
        return {OneAfterAnother({placed(c.walk_to_crouch), placed(c.crouch_to_lie)}),
                OneAfterAnother({placed(c.lie_to_crouch), placed(c.crouch_to_walk)})};
    }
    const PlacedStretch down = placed(c.walk_to_crouch), up = placed(c.crouch_to_walk);
    return {
        OneAfterAnother({down, Bridge(rig, c.walk_to_crouch, down.yaw, c.crawl, crawl_yaw, true)}),
        OneAfterAnother({Bridge(rig, c.crawl, crawl_yaw, c.crouch_to_walk, up.yaw, false), up})};
}

// Appends the stretches moved on by `at` metres; returns their length.
double AppendAt(const std::vector<PlacedStretch>& group, double at, CrawlPlan& plan) {
    for (PlacedStretch p : group) {
        p.s_m += at;
        plan.stretches.push_back(p);
    }
    return TotalLengthM(group);
}

}  // namespace

CrawlPlan PlanCrawl(const CharacterRig& rig, const CrawlSources& c, const CrawlRequest& req) {
    CrawlPlan plan;
    const double high = req.clearance_m - kMarginM;
    const ClipStretch crawling{c.crawl.motion, c.crawl_from, c.crawl_to};
    const double crawl_yaw = StretchYaw(rig, crawling);
    const auto [entry, exit] = EntryAndExit(rig, c, crawl_yaw);
    // Everything above the clearance stays before the obstacle on the way down, after it on
    // the way up.
    const double entry_s =
        req.under_from_m - kMarginM - ZeroIfNone(HighReach(rig, entry, high, true));
    const double crawl_s = entry_s + TotalLengthM(entry);
    const double exit_min =
        req.under_to_m + kMarginM - ZeroIfNone(HighReach(rig, exit, high, false));
    const std::vector<PlacedStretch> crawl =
        CrawlStretches(rig, c, crawl_yaw, std::max(0.3, exit_min - crawl_s), plan.notes);
    AppendAt(entry, entry_s, plan);
    plan.crawl_m = AppendAt(crawl, crawl_s, plan);
    const double exit_s = crawl_s + plan.crawl_m;
    plan.s_from = entry_s;
    plan.s_to = exit_s + AppendAt(exit, exit_s, plan);
    if (std::isfinite(HighReach(rig, crawl, req.clearance_m, true))) {
        plan.notes.push_back(fmt::format(
            "the crawl clip reaches above the {:.2f} m the planner kept free", req.clearance_m));
    }
    return plan;
}

void StartNoEarlierThan(const CharacterRig& rig, double s_m, CrawlPlan& plan) {
    if (plan.stretches.empty() || s_m <= plan.s_from) return;
    PlacedStretch& first = plan.stretches.front();
    const SourceMotion& m = *first.stretch.motion;
    // At most until 0.6 s before the stretch's end: the squat itself stays.
    const int latest = first.stretch.last - static_cast<int>(std::lround(0.6 * m.fps));
    int f = first.stretch.first;
    while (f < latest && first.s_m + AlongM(rig, m, first.stretch.first, f, first.yaw) < s_m) ++f;
    const double trimmed = AlongM(rig, m, first.stretch.first, f, first.yaw);
    first.stretch.first = f;
    first.s_m += trimmed;
    first.length_m -= trimmed;
    plan.s_from = first.s_m;
    if (plan.s_from < s_m - 1e-9) {
        const double shift = s_m - plan.s_from;
        for (PlacedStretch& p : plan.stretches) p.s_m += shift;
        plan.s_from += shift;
        plan.s_to += shift;
        plan.notes.push_back(fmt::format(
            "the piece before ends late: the crawl chain moved on by {:.2f} m, nearer the obstacle",
            shift));
    }
}

double RearmostReach(const CharacterRig& rig, const CrawlPlan& plan) {
    if (plan.stretches.size() < 2) return plan.s_from;
    const std::vector<PlacedStretch> entry = {plan.stretches[0], plan.stretches[1]};
    const double behind = HighReach(rig, entry, -std::numeric_limits<double>::infinity(), false);
    return plan.stretches[0].s_m + std::min(0.0, ZeroIfNone(behind));
}

double FrontmostReach(const CharacterRig& rig, const CrawlPlan& plan, double below_m) {
    const size_t n = plan.stretches.size();
    if (n < 2) return plan.s_to;
    const std::vector<PlacedStretch> up = {plan.stretches[n - 2]};
    const double ahead = HighReach(rig, up, below_m, true, false);
    return plan.stretches[n - 2].s_m + std::max(0.0, ZeroIfNone(ahead));
}

bool EndNoLaterThan(const CharacterRig& rig, double s_m, CrawlPlan& plan) {
    if (plan.stretches.empty() || s_m >= plan.s_to) return true;
    PlacedStretch& last = plan.stretches.back();
    const SourceMotion& m = *last.stretch.motion;
    // At least 0.6 s after the stretch's start: the rise itself stays, its walk is cut.
    const int earliest = last.stretch.first + static_cast<int>(std::lround(0.6 * m.fps));
    int f = last.stretch.last;
    while (f > earliest && last.s_m + AlongM(rig, m, last.stretch.first, f, last.yaw) > s_m) --f;
    const double cut = last.length_m - AlongM(rig, m, last.stretch.first, f, last.yaw);
    if (cut <= 1e-9) return s_m >= plan.s_to - 1e-9;
    last.stretch.last = f;
    last.length_m -= cut;
    plan.s_to -= cut;
    plan.notes.push_back(fmt::format(
        "the piece after needs the room: the walk out of the crouch cut by {:.2f} m", cut));
    return plan.s_to <= s_m + 1e-9;
}

std::optional<double> CrawlEntryPhase(const CrawlPlan& plan) {
    if (plan.stretches.empty()) return std::nullopt;
    const ClipStretch& first = plan.stretches.front().stretch;
    return GaitPhaseAt(*first.motion, first.first);
}

namespace {

// A bridge's frames count half to each end's clip: it goes from the one's pose to the other's.
void PlayBridge(const CharacterRig& rig, const PlacedStretch& p, const FilePath& path, double fps,
                std::vector<SynthFrame>& out, ControllerReport& report) {
    const size_t before = out.size();
    RunBridge(rig, p, path, fps, out);
    const double half = 0.5 * static_cast<double>(out.size() - before);
    report.clips[p.stretch.motion->clip] += half;
    report.clips[p.bridge_to.motion->clip] += half;
}

// Blended as the locomotion blends its gait cycles, from the cycles' first phase (the clip's
// frame just played) to the whole cycles' end (the frame played next).
void PlayBlended(const PlacedStretch& p, const FilePath& path, double fps,
                 std::vector<SynthFrame>& out, ControllerReport& report) {
    ControllerReport blend;
    double cycle_phase = 0;
    const int frames = RunLocomotion(*p.cycles, path, p.s_m, p.s_m + p.length_m, p.speed_mps, fps,
                                     cycle_phase, out, blend, ClipCycleEnds(*p.cycles, p.stretch));
    KeepToPath(path, p, fps, std::span(out).last(static_cast<size_t>(frames)));
    for (const auto& [clip, w] : blend.clips) report.clips[clip] += w * frames;
    for (const std::string& n : blend.notes) report.notes.push_back("crawl: " + n);
}

// The clip's own frames, resampled at `rate` and placed along the path. Sideways drift is
// kept inside the stretch but not across its ends; in a crawl, only the sway about the clip's
// track is. Returns the clip frame after the last one played.
double PlayClip(const CharacterRig& rig, const PlacedStretch& p, const FilePath& path, double fps,
                std::vector<SynthFrame>& out, ControllerReport& report) {
    const SourceMotion& m = *p.stretch.motion;
    const Eigen::Vector3d origin = m.poses[static_cast<size_t>(p.stretch.first)].root_position;
    const double span = std::max(1, p.stretch.last - p.stretch.first);
    const double end_side =
        Flat(m.poses[static_cast<size_t>(p.stretch.last)].root_position - origin).dot(Side(p.yaw));
    const double clip_frames_per_frame = m.fps * p.rate / fps;
    const int frames = std::max(1, static_cast<int>(std::floor((p.stretch.last - p.stretch.first) /
                                                               clip_frames_per_frame)));
    for (int t = 0; t < frames; ++t) {
        const double c = p.stretch.first + t * clip_frames_per_frame;
        const int i = std::min(static_cast<int>(c), m.num_frames() - 2);
        const Pose& a = m.poses[static_cast<size_t>(i)];
        SynthFrame f;
        f.pose = Interpolate(a, m.poses[static_cast<size_t>(i + 1)], c - i);
        const Eigen::Vector3d rel = Flat(f.pose.root_position - origin);
        double side = rel.dot(Side(p.yaw)) - end_side * (c - p.stretch.first) / span;
        if (p.sway) {
            const double w = p.sway->Weight(c);
            const auto& o = p.sway->offset;
            const double at = o[static_cast<size_t>(i)] +
                              (c - i) * (o[static_cast<size_t>(i) + 1] - o[static_cast<size_t>(i)]);
            side = (1 - w) * side + w * at;
        }
        const PathPoint pt = path.At(p.s_m + rel.dot(Dir(p.yaw)) * rig.unit_to_m);
        const double height = f.pose.root_position.y();
        f.pose.root_position = pt.position + side * Side(pt.yaw);
        f.pose.root_position.y() = height;
        f.pose.rotations[0] = YawRotation(pt.yaw - p.yaw) * f.pose.rotations[0];
        const auto& contact = m.contacts[static_cast<size_t>(std::lround(c))];
        f.contact = {contact[0] ? 1.0 : 0.0, contact[1] ? 1.0 : 0.0};
        out.push_back(std::move(f));
    }
    report.clips[m.clip] += static_cast<double>(frames);
    return p.stretch.first + frames * clip_frames_per_frame;
}

}  // namespace

void RunCrawl(const CharacterRig& rig, const CrawlPlan& plan, const FilePath& path, double fps,
              std::vector<SynthFrame>& out, std::vector<int>& cuts, ControllerReport& report,
              double& phase) {
    const size_t start = out.size();
    phase = 0;
    for (const PlacedStretch& p : plan.stretches) {
        if (out.size() > start) cuts.push_back(static_cast<int>(out.size()));
        if (p.bridge()) {
            PlayBridge(rig, p, path, fps, out, report);
        } else if (p.blended()) {
            PlayBlended(p, path, fps, out, report);
        } else {
            const double next = PlayClip(rig, p, path, fps, out, report);
            if (&p == &plan.stretches.back())
                phase = GaitPhaseAt(*p.stretch.motion, next).value_or(0.0);
        }
    }
    const double total = static_cast<double>(out.size() - start);
    for (auto& [clip, w] : report.clips) w /= std::max(1.0, total);
    for (const std::string& n : plan.notes) report.notes.push_back(n);
    const bool on_all_fours = std::any_of(plan.stretches.begin(), plan.stretches.end(),
                                          [](const PlacedStretch& p) { return p.bridge(); });
    report.notes.push_back(
        fmt::format("walk to crouch, {} {:.2f} m, {} and walk: {} stretches of {} frames",
                    on_all_fours ? "onto all fours (bridged), crawl" : "lie down, crawl",
                    plan.crawl_m, on_all_fours ? "back onto the feet (bridged)" : "get up",
                    plan.stretches.size(), out.size() - start));
}

}  // namespace mocapnav::synthesis
