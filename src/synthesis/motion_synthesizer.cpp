#include "synthesis/motion_synthesizer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/log.h"
#include "motiondb/behaviour.h"
#include "synthesis/crawl/crawl_support_planting.h"
#include "synthesis/events/bend_controller.h"
#include "synthesis/events/jump_controller.h"
#include "synthesis/frames/path_frame.h"
#include "synthesis/locomotion/locomotion_controller.h"
#include "synthesis/passes/foot_ik.h"
#include "synthesis/passes/pelvis_smoothing.h"
#include "synthesis/passes/self_clearance.h"
#include "synthesis/passes/toe_tips.h"

namespace mocapnav::synthesis {

using motiondb::Behaviour;

std::vector<std::string> DefaultLocomotionClips() {
    return {"02_01", "02_02", "07_01", "07_04", "07_05", "07_11", "07_12",
            "08_01", "08_04", "08_06", "08_11", "12_01", "05_01", "16_11",
            "02_03", "09_01", "09_02", "09_05", "09_11"};
}

std::string MotionLibrary::ToString() const {
    auto of = [](const CrawlSources& c) {
        return c.complete() ? fmt::format("from {} frames {}-{}", c.crawl.motion->clip,
                                          c.crawl.first, c.crawl.last)
                            : "missing " + c.missing;
    };
    return fmt::format(
        "MotionLibrary(character {}: {} gait cycles, {} jump and {} bend examples, crawl {}{}, {} "
        "clips skipped)",
        character_clip, locomotion ? locomotion->cycles().size() : 0, jumps.size(), bends.size(),
        of(crawl),
        crawl_on_hands.crawl.motion || !crawl_on_hands.missing.empty()
            ? ", on hands and knees " + of(crawl_on_hands)
            : "",
        skipped.size());
}

namespace {

// The library's clips retargeted onto the character, each once; a clip that cannot drive it
// is listed in `skipped`.
class MotionSources {
  public:
    MotionSources(MotionLibrary& lib, const std::vector<mocap::LibraryClip>& clips)
        : lib_(lib), clips_(clips) {}

    const SourceMotion* Of(const mocap::LibraryClip& c) {
        const std::string key = c.collection + "/" + c.clip.name;
        if (auto it = by_clip_.find(key); it != by_clip_.end()) return it->second;
        std::string why;
        if (!CanDrive(lib_.rig, *c.clip.skeleton, &why)) {
            lib_.skipped.push_back(fmt::format("{}: {}", c.clip.name, why));
            return by_clip_[key] = nullptr;
        }
        lib_.motions.push_back(Retarget(lib_.rig, c.clip, c.entry.label));
        return by_clip_[key] = &lib_.motions.back();
    }
    const SourceMotion* Named(const std::string& name) {
        const auto it =
            std::find_if(clips_.begin(), clips_.end(),
                         [&](const mocap::LibraryClip& c) { return c.clip.name == name; });
        return it == clips_.end() ? nullptr : Of(*it);
    }
    const std::vector<mocap::LibraryClip>& clips() const { return clips_; }

  private:
    MotionLibrary& lib_;
    const std::vector<mocap::LibraryClip>& clips_;
    std::map<std::string, const SourceMotion*> by_clip_;
};

// The gait cycles of the locomotion clips, each clip also mirrored.
std::vector<GaitCycle> LocomotionCycles(const CharacterRig& rig, MotionSources& sources,
                                        const std::vector<std::string>& locomotion_clips) {
    std::vector<GaitCycle> cycles;
    for (const mocap::LibraryClip& c : sources.clips()) {
        if (std::find(locomotion_clips.begin(), locomotion_clips.end(), c.clip.name) ==
            locomotion_clips.end())
            continue;
        const SourceMotion* m = sources.Of(c);
        if (!m) continue;
        for (auto& cycle : ExtractGaitCycles(rig, *m)) cycles.push_back(std::move(cycle));
        for (auto& cycle : ExtractGaitCycles(rig, Mirror(rig, *m)))
            cycles.push_back(std::move(cycle));
    }
    return cycles;
}

// The jump and bend examples of the database whose clips can drive the character. Examples
// of clips that cannot (the extra folder's SFU and Bandai skeletons) classify but never drive
// it: so the SFU vaults, jumps to the classifier, are no jump sources (a vault's hands need
// the obstacle under them, which nothing here places).
void AddEventSources(const motiondb::MotionDatabase& db, MotionSources& sources,
                     MotionLibrary& lib) {
    for (const motiondb::MotionExample& e : db.examples()) {
        const Behaviour behaviour = motiondb::BehaviourOf(e.label);
        if (!motiondb::IsPeakedEvent(behaviour)) continue;
        const auto& clips = sources.clips();
        const auto it = std::find_if(clips.begin(), clips.end(), [&](const mocap::LibraryClip& c) {
            return c.clip.name == e.clip && c.collection == e.collection;
        });
        if (it == clips.end()) continue;
        const SourceMotion* m = sources.Of(*it);
        if (!m) continue;
        (behaviour == Behaviour::kJump ? lib.jumps : lib.bends)
            .push_back({e.label, m, e.window, e.params});
    }
}

}  // namespace

MotionLibrary BuildMotionLibrary(const mocap::Clip& character, const std::string& character_source,
                                 const std::vector<mocap::LibraryClip>& clips,
                                 const motiondb::MotionDatabase& db,
                                 const std::vector<std::string>& locomotion_clips,
                                 const CrawlChainClips& crawl_clips,
                                 const std::optional<CrawlChainClips>& crawl_on_hands_clips) {
    MotionLibrary lib;
    lib.rig = MakeRig(character, character_source);
    lib.character_clip = character.name;
    MotionSources sources(lib, clips);
    lib.locomotion =
        std::make_unique<LocomotionBlender>(LocomotionCycles(lib.rig, sources, locomotion_clips));
    AddEventSources(db, sources, lib);
    auto crawl_of = [&](const CrawlChainClips& clips_of_chain) {
        std::array<const SourceMotion*, 5> chain{};
        const auto names = clips_of_chain.Names();
        for (size_t i = 0; i < names.size(); ++i)
            chain[i] = names[i].empty() ? nullptr : sources.Named(names[i]);
        return MakeCrawlSources(lib.rig, chain, clips_of_chain.lies());
    };
    lib.crawl = crawl_of(crawl_clips);
    if (crawl_on_hands_clips) lib.crawl_on_hands = crawl_of(*crawl_on_hands_clips);
    return lib;
}

namespace {

// Where each piece runs along the path. Events get their natural extent (a jump its clip's
// stride around the obstacle); walks fill the gaps; an event that would start before the
// previous one ended starts where it ended (the paper's "consecutive segments that overlap").
struct PieceExtent {
    double s_from = 0, s_to = 0;
    JumpPlan jump;
    JumpRequest jump_request;
    CrawlPlan crawl;
    CrawlRequest crawl_request;
    const CrawlSources* crawl_sources = nullptr;  // the crawl chain the plan is of
    std::vector<std::string> crawl_choice;        // why that chain (ChooseCrawl)
};

// The lowest underside of an obstacle over a point of the path (m above the floor), within
// 0.3 m of it (the body's half width); +inf where nothing is over it. Obstacles standing on
// the floor (walls, boxes) are no roof.
// An obstacle whose underside is this low stands on the floor.
constexpr double kOnFloorM = 0.05;

double FreeHeightAt(const scene::Scene& scene, const Eigen::Vector2d& position) {
    constexpr double kBeside = 0.3;
    double free = std::numeric_limits<double>::infinity();
    for (const scene::Obstacle& o : scene.obstacles) {
        Eigen::Vector3d lo, hi;
        Eigen::Vector2d at = position;
        if (o.kind == scene::Obstacle::Kind::kBox) {
            const double c = std::cos(o.yaw_rad), sn = std::sin(o.yaw_rad);
            const Eigen::Vector2d d = position - o.center.head<2>();
            at = {c * d.x() + sn * d.y(), -sn * d.x() + c * d.y()};
            lo = Eigen::Vector3d(0, 0, o.center.z()) - 0.5 * o.size;
            hi = Eigen::Vector3d(0, 0, o.center.z()) + 0.5 * o.size;
        } else {
            lo = o.mesh.Min();
            hi = o.mesh.Max();
        }
        if (lo.z() <= kOnFloorM || (at.array() < lo.head<2>().array() - kBeside).any() ||
            (at.array() > hi.head<2>().array() + kBeside).any())
            continue;
        free = std::min(free, lo.z());
    }
    return free;
}

// Where the planner lay the model down into the crawl posture along a segment, and the
// lowest height its head box kept free there. With the scene, the crawl also spans the part
// of the segment under any roof lower than the standing head: where the planner's boxes sink
// late under a high table's edge, or a beam stands next to the slab in a segment of both.
CrawlRequest CrawlRequestOf(const std::vector<planner::PathSample>& path,
                            const segment::ClassifiedSegment& seg,
                            const planner::BoxModelParams& box, const scene::Scene* scene) {
    CrawlRequest req;
    req.under_from_m = 1e300;
    req.under_to_m = -1e300;
    req.clearance_m = 1e300;
    const double lying =
        box.boxes[planner::kHead].crawl_m +
        0.5 * (box.boxes[planner::kHead].bend_lowest_m - box.boxes[planner::kHead].crawl_m);
    const double standing = box.Top(planner::kHead, box.boxes[planner::kHead].neutral_m);
    bool lies = false;
    for (int f = seg.range.first; f <= seg.range.last; ++f) {
        const planner::PathSample& p = path[static_cast<size_t>(f)];
        const bool down = p.heights[planner::kHead] <= lying;
        if (!down && !(scene && FreeHeightAt(*scene, p.position) < standing)) continue;
        lies = lies || down;
        req.under_from_m = std::min(req.under_from_m, p.s_m);
        req.under_to_m = std::max(req.under_to_m, p.s_m);
        if (down)
            req.clearance_m =
                std::min(req.clearance_m, box.Top(planner::kHead, p.heights[planner::kHead]));
    }
    if (!lies) req.under_to_m = -1e300;  // the planner never lay down: no crawl
    return req;
}

// The same, the lowest between arc lengths `from` and `to`.
double FreeHeightOver(const scene::Scene& scene, const std::vector<planner::PathSample>& path,
                      double from, double to) {
    double free = std::numeric_limits<double>::infinity();
    for (const planner::PathSample& p : path) {
        if (p.s_m >= from && p.s_m <= to) free = std::min(free, FreeHeightAt(scene, p.position));
    }
    return free;
}

// The part of a crawl request under a roof: the planner lays the boxes down before the
// obstacle and raises them after it at its limited rates, but the body need only be down
// under the obstacle itself. The request unchanged where no roof is found.
CrawlRequest UnderTheRoof(const scene::Scene& scene, const std::vector<planner::PathSample>& path,
                          CrawlRequest req) {
    double from = std::numeric_limits<double>::infinity(), to = -from;
    for (const planner::PathSample& p : path) {
        if (p.s_m < req.under_from_m || p.s_m > req.under_to_m ||
            !std::isfinite(FreeHeightAt(scene, p.position)))
            continue;
        from = std::min(from, p.s_m);
        to = std::max(to, p.s_m);
    }
    if (from <= to) {
        req.under_from_m = from;
        req.under_to_m = to;
    }
    return req;
}

// The crawl a segment uses: on hands and knees where the obstacle over it leaves room for
// that crawl's highest point and a margin, else prone (and prone without the scene).
const CrawlSources& ChooseCrawl(const MotionLibrary& lib, const scene::Scene* scene,
                                const std::vector<planner::PathSample>& path,
                                const CrawlRequest& req, std::vector<std::string>& notes) {
    constexpr double kMargin = 0.05;  // as the crawl keeps above the body
    if (!lib.crawl_on_hands.complete() || !scene) return lib.crawl;
    const double free = FreeHeightOver(*scene, path, req.under_from_m, req.under_to_m);
    const double top = lib.crawl_on_hands.crawl_top_m;
    const bool room = free >= top + kMargin;
    notes.push_back(fmt::format(
        "{}: the obstacle leaves {:.2f} m, the crawl on hands and knees ({}) reaches {:.2f} m",
        room ? "on hands and knees" : "prone", free, lib.crawl_on_hands.crawl.motion->clip, top));
    return room ? lib.crawl_on_hands : lib.crawl;
}

// How much of a jump's run-up (or a bend's way down) the piece before may take: its steps are
// squeezed, and the take-off foot still lands before the obstacle.
constexpr double kRunUpSqueezeM = 0.1;
// How far a crawl chain may be moved on towards its obstacle by the piece before it.
constexpr double kCrawlShiftM = 0.05;

// How far from `at` along the path the boxes standing on the floor reach, on lines beside the
// path as far out as the feet go, within 1 m of it, plus a foot's radius: a wall at an angle
// to the path is crossed earlier by one foot than by the other. 0 where no box is there.
double ReachAlongPath(const scene::Scene& scene, const Eigen::Vector2d& at,
                      const Eigen::Vector2d& along) {
    constexpr double kFeetOut = 0.35, kWithin = 1.0, kFootRadius = 0.05;
    const Eigen::Vector2d side(-along.y(), along.x());
    double reach = 0;
    for (const scene::Obstacle& o : scene.obstacles) {
        if (o.kind != scene::Obstacle::Kind::kBox || o.center.z() - 0.5 * o.size.z() > kOnFloorM)
            continue;
        const double c = std::cos(o.yaw_rad), sn = std::sin(o.yaw_rad);
        auto local = [&](const Eigen::Vector2d& v) {
            return Eigen::Vector2d(c * v.x() + sn * v.y(), -sn * v.x() + c * v.y());
        };
        const Eigen::Vector2d dir = local(along), half = 0.5 * o.size.head<2>();
        for (const double off : {-kFeetOut, 0.0, kFeetOut}) {
            const Eigen::Vector2d from = local(at + off * side - o.center.head<2>());
            double lo = -kWithin, hi = kWithin;  // the slab method, in the box's frame
            for (int k = 0; k < 2 && lo <= hi; ++k) {
                if (std::abs(dir[k]) < 1e-12) {
                    if (std::abs(from[k]) > half[k]) hi = lo - 1;
                    continue;
                }
                const double t1 = (-half[k] - from[k]) / dir[k], t2 = (half[k] - from[k]) / dir[k];
                lo = std::max(lo, std::min(t1, t2));
                hi = std::min(hi, std::max(t1, t2));
            }
            if (lo <= hi) reach = std::max({reach, std::abs(lo), std::abs(hi)});
        }
    }
    return reach > 0 ? reach + kFootRadius : 0.0;
}

// The jump over a segment's obstacle, at its natural extent: the run-up before the peak and
// the landing after.
void PlaceJump(const MotionLibrary& lib, const scene::Scene* scene,
               const std::vector<planner::PathSample>& path, const segment::ClassifiedSegment& seg,
               const planner::BoxModelParams& box, double lead_in_s, PieceExtent& e) {
    JumpRequest& req = e.jump_request;
    req.lead_in_s = lead_in_s;
    req.obstacle_s_m = seg.params.obstacle_s_m;
    req.speed_mps = seg.params.speed_mps;
    for (int f = seg.range.first; f <= seg.range.last; ++f)
        req.clearance_m = std::max(
            req.clearance_m,
            box.Bottom(planner::kFeet, path[static_cast<size_t>(f)].heights[planner::kFeet]));
    if (scene && seg.range.peak >= 0) {
        const planner::PathSample& at = path[static_cast<size_t>(seg.range.peak)];
        const Eigen::Vector2d along(std::cos(at.heading_rad), std::sin(at.heading_rad));
        req.reach_m = std::max(req.reach_m, ReachAlongPath(*scene, at.position, along));
    }
    e.jump = PlanJump(lib.rig, lib.jumps, req, 0.7);
    e.s_from = req.obstacle_s_m - e.jump.before_m;
    e.s_to = req.obstacle_s_m + e.jump.after_m;
}

// The crawl chain for `req`, starting no earlier than `cursor`; returns how far that moved
// the chain on towards the obstacle.
double PlaceCrawl(const MotionLibrary& lib, const scene::Scene* scene,
                  const std::vector<planner::PathSample>& path, const CrawlRequest& req,
                  double cursor, PieceExtent& e) {
    e.crawl_request = req;
    e.crawl_choice.clear();
    e.crawl_sources = &ChooseCrawl(lib, scene, path, req, e.crawl_choice);
    e.crawl = PlanCrawl(lib.rig, *e.crawl_sources, req);
    const double lying = e.crawl.stretches.back().s_m;
    StartNoEarlierThan(lib.rig, cursor, e.crawl);
    e.s_from = e.crawl.s_from;
    e.s_to = e.crawl.s_to;
    return e.crawl.stretches.back().s_m - lying;
}

// Ends a crawl at `s_m` or before, for the piece after it: the walk out of the crouch is cut,
// then, with the scene, the crawl ends under the obstacle itself rather than where the
// planner's boxes rose again. Returns where it now ends.
double EndCrawlBy(const MotionLibrary& lib, const scene::Scene* scene,
                  const std::vector<planner::PathSample>& path, double s_m, PieceExtent& e) {
    if (!EndNoLaterThan(lib.rig, s_m, e.crawl) && scene) {
        PieceExtent early = e;
        PlaceCrawl(lib, scene, path, UnderTheRoof(*scene, path, e.crawl_request), e.s_from, early);
        EndNoLaterThan(lib.rig, s_m, early.crawl);
        if (early.crawl.s_to < e.crawl.s_to) {
            early.crawl.notes.push_back(
                "ends under the obstacle's far edge: the piece after needs the room");
            e = std::move(early);
        }
    }
    e.s_to = e.crawl.s_to;
    return e.s_to;
}

struct PlacedEvents {
    std::vector<PieceExtent> ext;
    std::vector<bool> crawls;  // whether segment i crawls
    std::vector<EventConflict> conflicts;
};

// 1. Where each piece runs along the path. Events get their natural extent (a jump its clip's
// stride around the obstacle, a crawl its chain); walks fill the gaps. Where an event would
// start before the one before has ended, the two are planned together: a crawl before a jump
// or a bend ends early, a crawl after a crawl is one crawl under both, and what still
// overlaps is a conflict.
class EventPlacer {
  public:
    EventPlacer(const MotionLibrary& lib, const std::vector<planner::PathSample>& path,
                const std::vector<segment::ClassifiedSegment>& segments,
                const planner::BoxModelParams& box, double speed_mps, double min_walk_m,
                const scene::Scene* scene, const std::vector<double>& lead_in_s)
        : lib_(lib),
          path_(path),
          segments_(segments),
          box_(box),
          speed_mps_(speed_mps),
          min_walk_m_(min_walk_m),
          scene_(scene),
          lead_in_s_(lead_in_s) {}

    PlacedEvents Place() {
        out_.crawls.assign(segments_.size(), false);
        out_.ext.resize(segments_.size());
        cursor_ = path_.front().s_m;
        for (size_t i = 0; i < segments_.size(); ++i) {
            const segment::ClassifiedSegment& seg = segments_[i];
            PieceExtent& e = out_.ext[i];
            e.s_from = path_[static_cast<size_t>(seg.range.first)].s_m;
            e.s_to = i + 1 < segments_.size()
                         ? path_[static_cast<size_t>(segments_[i + 1].range.first)].s_m
                         : path_.back().s_m;
            CrawlRequest crawl;
            if (seg.behaviour() == Behaviour::kCrawl && lib_.crawl.complete()) {
                crawl = CrawlRequestOf(path_, seg, box_, scene_);
                out_.crawls[i] = crawl.under_to_m >= crawl.under_from_m;  // the planner lay down
            }
            if (seg.behaviour() == Behaviour::kJump && !lib_.jumps.empty()) {
                Jump(i);
            } else if (out_.crawls[i]) {
                if (!Crawl(i, crawl)) continue;
            } else if (seg.range.event) {
                Bend(i);
            }
            cursor_ = e.s_to;
            if (seg.range.event) last_ = static_cast<int>(i);
        }
        EndBeforeTheGoal();
        FillWalks();
        return std::move(out_);
    }

  private:
    PieceExtent& Ext(int i) { return out_.ext[static_cast<size_t>(i)]; }
    // The crawl just before segment being placed, if the event before is one.
    PieceExtent* CrawlBefore() {
        return last_ >= 0 && out_.crawls[static_cast<size_t>(last_)] ? &Ext(last_) : nullptr;
    }
    void Conflict(int a, int b, double at, double missing) {
        out_.conflicts.push_back({a, b, segments_[static_cast<size_t>(a)].label,
                                  b < 0 ? "goal" : segments_[static_cast<size_t>(b)].label, at,
                                  missing});
    }

    void Jump(size_t i) {
        PieceExtent& e = out_.ext[i];
        PlaceJump(lib_, scene_, path_, segments_[i], box_, lead_in_s_[i], e);
        double ahead = 0;
        if (PieceExtent* crawl = CrawlBefore()) {
            if (cursor_ > e.s_from) cursor_ = EndCrawlBy(lib_, scene_, path_, e.s_from, *crawl);
            // Getting up, the hands push off the floor ahead of the hips: not in the wall.
            ahead = FrontmostReach(lib_.rig, crawl->crawl, e.jump_request.clearance_m + 0.05) -
                    (e.jump_request.obstacle_s_m - e.jump_request.reach_m);
        }
        if (last_ >= 0 && (cursor_ > e.s_from + kRunUpSqueezeM || ahead > 0))
            Conflict(last_, static_cast<int>(i), e.s_from, std::max(cursor_ - e.s_from, ahead));
        e.s_from = std::max(cursor_, e.s_from);
        e.s_to = std::max(e.s_from + 0.2, e.s_to);
    }

    // False when the crawl became part of the crawl before it.
    bool Crawl(size_t i, const CrawlRequest& crawl) {
        PieceExtent& e = out_.ext[i];
        double shift = PlaceCrawl(lib_, scene_, path_, crawl, cursor_, e);
        if (PieceExtent* before = CrawlBefore(); before && shift > kCrawlShiftM) {
            // Both chains do not fit: one crawl, down under the first, up after the second.
            CrawlRequest both = before->crawl_request;
            both.under_to_m = crawl.under_to_m;
            both.clearance_m = std::min(both.clearance_m, crawl.clearance_m);
            PlaceCrawl(lib_, scene_, path_, both, before->s_from, *before);
            before->crawl.notes.push_back(fmt::format(
                "crawls on under the next obstacle too (segment {}): no room to stand up "
                "between them",
                i));
            out_.crawls[i] = false;
            e.s_from = e.s_to = cursor_ = before->s_to;
            return false;
        }
        // Lying down, the legs reach back: past a wall jumped just before, they would lie in
        // it. Then the chain lies down as late as the obstacle over it allows.
        const JumpRequest* jumped =
            last_ >= 0 && segments_[static_cast<size_t>(last_)].behaviour() == Behaviour::kJump
                ? &Ext(last_).jump_request
                : nullptr;
        auto behind = [&] {
            return jumped
                       ? jumped->obstacle_s_m + jumped->reach_m - RearmostReach(lib_.rig, e.crawl)
                       : 0.0;
        };
        double legs = behind();
        if (jumped && scene_ && (shift > kCrawlShiftM || legs > 0)) {
            shift =
                PlaceCrawl(lib_, scene_, path_, UnderTheRoof(*scene_, path_, crawl), cursor_, e);
            legs = behind();
        }
        if (last_ >= 0 && (shift > kCrawlShiftM || legs > 0))
            Conflict(last_, static_cast<int>(i), e.s_from, std::max(shift, legs));
        return true;
    }

    // A bend: a crawl before it gets up before the bend must start going down (with a lead-in,
    // that long a walk before: the switch from getting up is blended there, not under the
    // obstacle).
    void Bend(size_t i) {
        PieceExtent& e = out_.ext[i];
        const double by = e.s_from - lead_in_s_[i] * speed_mps_;
        if (PieceExtent* crawl = CrawlBefore(); crawl && cursor_ > by)
            cursor_ = EndCrawlBy(lib_, scene_, path_, by, *crawl);
        if (last_ >= 0 && cursor_ > e.s_from + kRunUpSqueezeM)
            Conflict(last_, static_cast<int>(i), e.s_from, cursor_ - e.s_from);
        e.s_from = std::max(cursor_, e.s_from);
        e.s_to = std::max(e.s_from + 0.2, e.s_to);
    }

    // The last event's getting up must end before the goal, and a landing leaves room for
    // the walk out of it (half a transition's; a crawl's chain ends walking).
    void EndBeforeTheGoal() {
        if (last_ < 0) return;
        PieceExtent& e = Ext(last_);
        double goal = path_.back().s_m;
        if (out_.crawls[static_cast<size_t>(last_)] && e.s_to > goal)
            EndCrawlBy(lib_, scene_, path_, goal, e);
        if (segments_[static_cast<size_t>(last_)].behaviour() == Behaviour::kJump)
            goal -= 0.5 * min_walk_m_;
        if (e.s_to > goal + 1e-6) Conflict(last_, -1, goal, e.s_to - goal);
    }

    // Walks end where the next piece starts; the last piece ends at the goal.
    void FillWalks() {
        std::vector<PieceExtent>& ext = out_.ext;
        for (size_t i = 0; i < segments_.size(); ++i) {
            // An event keeps its own start after an event that ended before it (a crawl ended
            // early): the gap is walked (WalkTheGap), not its run-up stretched.
            if (i > 0)
                ext[i].s_from = segments_[i].range.event && segments_[i - 1].range.event
                                    ? std::max(ext[i].s_from, ext[i - 1].s_to)
                                    : ext[i - 1].s_to;
            if (!segments_[i].range.event && i + 1 < segments_.size())
                ext[i].s_to = std::max(ext[i].s_from, ext[i + 1].s_from);
            if (i + 1 == segments_.size()) ext[i].s_to = std::max(ext[i].s_from, path_.back().s_m);
        }
        // A last walk shorter than half a transition is left out: the piece before reaches the
        // goal, or nearly (a walk of a frame or two turns faster than any transition may).
        if (ext.size() > 1 && !segments_.back().range.event &&
            ext.back().s_to - ext.back().s_from < 0.5 * min_walk_m_)
            ext.back().s_to = ext.back().s_from;
    }

    const MotionLibrary& lib_;
    const std::vector<planner::PathSample>& path_;
    const std::vector<segment::ClassifiedSegment>& segments_;
    const planner::BoxModelParams& box_;
    const double speed_mps_, min_walk_m_;
    const scene::Scene* scene_;
    const std::vector<double>& lead_in_s_;
    PlacedEvents out_;
    double cursor_ = 0;  // where the pieces placed so far end
    int last_ = -1;      // the event before
};

// A walk into a crawl ends at the phase of the walk into the crouch at the chain's start, so the
// clip steps on with the same foot: out of step, the switch would blend a planted foot into a
// swinging one, which skids along the floor. A `first` walk may start at any
// phase: `phase` becomes the one that ends there. A walk after another piece starts at the phase
// that piece left it: the chain moves back along the path instead, by the distance (less than a
// stride; the crawl gets longer by as much) that puts the clip's step where the walk's is, if the
// walk keeps a transition's length and the piece after the chain keeps its room. The phase
// advances by the same amount from any start (the blend's weights do not depend on it), so one
// scratch walk measures it. `pieces`: the walk, the chain and what follows (`event_after`: an
// event, which keeps its own start; the chain keeps the end it was cut to).
void StepIntoCrawl(const MotionLibrary& lib, const FilePath& path, double speed, double fps,
                   bool first, double min_walk_m, bool event_after, double& phase,
                   std::span<PieceExtent> pieces) {
    PieceExtent &walk = pieces[0], &chain = pieces[1];
    const std::optional<double> entry = CrawlEntryPhase(chain.crawl);
    if (!entry || (!first && pieces.size() < 3)) return;
    std::vector<SynthFrame> scratch;
    ControllerReport report;
    double end = first ? 0.0 : phase;
    RunLocomotion(*lib.locomotion, path, walk.s_from, walk.s_to, speed, fps, end, scratch, report);
    if (first) {
        phase = *entry - end - std::floor(*entry - end);
        return;
    }
    const double stride = lib.locomotion->Stride(lib.locomotion->Query(speed, 0));
    const double back = stride * (end - *entry - std::floor(end - *entry));
    if (back < 0.01 || walk.s_to - back - walk.s_from < min_walk_m) return;
    CrawlRequest req = chain.crawl_request;
    req.under_from_m -= back;
    CrawlPlan moved = PlanCrawl(lib.rig, *chain.crawl_sources, req);
    if (!EndNoLaterThan(lib.rig, chain.s_to, moved)) return;  // as early as it was cut to end
    // Trimmed as the chain was (StartNoEarlierThan), where it starts is moved back too; what
    // follows the chain must still fit.
    StartNoEarlierThan(lib.rig, chain.s_from - back, moved);
    if (std::abs(moved.s_from - (chain.s_from - back)) > 1e-6) return;
    if (pieces[2].s_to - moved.s_to < min_walk_m) return;
    moved.notes.push_back(
        fmt::format("moved back {:.2f} m so that the walk steps into the crouch in step", back));
    walk.s_to = moved.s_from;
    chain.s_from = moved.s_from;
    chain.s_to = moved.s_to;
    chain.crawl = std::move(moved);
    pieces[2].s_from = event_after ? std::max(pieces[2].s_from, chain.s_to) : chain.s_to;
}

// The bend over a segment: its extent, and how far the planner lowered the head box along it.
BendRequest BendRequestOf(const std::vector<planner::PathSample>& path,
                          const segment::ClassifiedSegment& seg, const PieceExtent& e,
                          const planner::BoxModelParams& box, double speed) {
    BendRequest req;
    req.s_from = e.s_from;
    req.s_to = e.s_to;
    req.speed_mps = speed;
    req.crawl = seg.behaviour() == Behaviour::kCrawl;
    req.head_limit_m = 1e300;
    for (int f = seg.range.first; f <= seg.range.last; ++f) {
        const planner::PathSample& p = path[static_cast<size_t>(f)];
        req.head_drop_m.emplace_back(
            p.s_m, std::max(0.0, box.boxes[planner::kHead].neutral_m - p.heights[planner::kHead]));
        req.head_limit_m =
            std::min(req.head_limit_m, box.Top(planner::kHead, p.heights[planner::kHead]));
    }
    return req;
}

// Where the event after starts further on than this one ended (this one ended early), the
// character walks there, in step, as part of this piece.
void WalkTheGap(const MotionLibrary& lib, const FilePath& path, double from, double to,
                const std::string& next, double speed, double fps, double& phase,
                SynthesisResult& r, ControllerReport& report) {
    if (to <= from + 1e-3) return;
    r.boundaries.push_back(static_cast<int>(r.frames.size()));
    RunLocomotion(*lib.locomotion, path, from, to, speed, fps, phase, r.frames, report);
    report.notes.push_back(fmt::format("then walks {:.2f} m to the {} after it", to - from, next));
}

// After the smoothing: the crawl's supports are held and eased on their own (smoothed at the
// crawl's cuts, a hand held on its spot would drift off it and sweep along the floor).
void HoldCrawlSupports(const MotionLibrary& lib, const SynthesisParams& params,
                       const std::vector<bool>& crawls, SynthesisResult& r) {
    for (size_t i = 0; i < r.segments.size(); ++i) {
        if (crawls[i])
            PlantCrawlSupports(lib.rig, r.frames, r.segments[i].first_frame,
                               r.segments[i].last_frame, params.fps);
    }
}

// 3. The pieces joined: transitions at the switches (a jump made again, `lead_in_s[i]` > 0,
// keeps its run-up's own progress), the pelvis's jolts smoothed, the feet planted, the crawl's
// supports held and the arms kept clear.
void FinishMotion(const MotionLibrary& lib, const SynthesisParams& params,
                  const std::vector<bool>& crawls, const std::vector<double>& lead_in_s,
                  SynthesisResult& r) {
    std::vector<int> on_path;
    for (size_t i = 0; i < r.segments.size(); ++i)
        if (lead_in_s[i] > 0) on_path.push_back(r.segments[i].first_frame);
    ApplyTransitions(r.frames, r.boundaries, params.transition, params.transition_s, params.fps,
                     on_path);
    // Under the 5 mm a pelvis step is held to, over captured walking's own jerk.
    r.pelvis_smoothed_frames = SmoothPelvisJolts(r.frames, lib.rig.unit_to_m, 0.004);
    if (!params.foot_ik) return;
    std::vector<Pose> before;
    before.reserve(r.frames.size());
    for (const SynthFrame& f : r.frames) before.push_back(f.pose);
    PlantFeet(lib.rig, r.frames, params.fps);
    // 0.15 s each side of a switch: long enough for the correction's speed to change gently,
    // short enough to keep most of the plants.
    SmoothCorrectionsAtBoundaries(before, r.frames, r.boundaries,
                                  std::max(2, static_cast<int>(std::lround(0.15 * params.fps))));
    HoldCrawlSupports(lib, params, crawls, r);
    r.self_clearance = KeepArmsOffTheBody(lib.rig, r.frames, params.fps);
    // Last, so that nothing moves the feet or the arms after; a turn is eased over its own 0.3 s.
    if (params.scene) {
        r.foot_clearance = KeepFeetClear(lib.rig, *params.scene, r.frames);
        r.arm_clearance =
            KeepArmsClear(lib.rig, *params.scene, r.frames, params.fps, params.arm_clearance);
    }
    r.toe_tips_lifted_frames = LiftToeTips(lib.rig, r.frames);
}

// Plays the pieces of path, segment by segment, each by its controller.
class PiecePlayer {
  public:
    PiecePlayer(const MotionLibrary& lib, const std::vector<planner::PathSample>& path,
                const std::vector<segment::ClassifiedSegment>& segments,
                const planner::BoxModelParams& box, const SynthesisParams& params,
                PlacedEvents& placed, double speed, double min_walk_m)
        : lib_(lib),
          path_(path),
          file_path_(lib.rig, path),
          segments_(segments),
          box_(box),
          params_(params),
          ext_(placed.ext),
          crawls_(placed.crawls),
          speed_(speed),
          min_walk_m_(min_walk_m) {}

    void Play(size_t i, SynthesisResult& r) {
        const segment::ClassifiedSegment& seg = segments_[i];
        SegmentSynthesis out;
        out.label = seg.label;
        out.confidence = seg.classification.confidence;
        out.first_frame = static_cast<int>(r.frames.size());
        if (ext_[i].s_to - ext_[i].s_from < 1e-3) {
            out.report.notes.push_back(
                "no room left on the path: the neighbouring pieces cover it");
            out.last_frame = out.first_frame - 1;
            r.segments.push_back(std::move(out));
            return;
        }
        if (!r.frames.empty()) r.boundaries.push_back(out.first_frame);
        RunController(i, r, out.report);
        if (i + 1 < segments_.size() && seg.range.event && segments_[i + 1].range.event)
            WalkTheGap(lib_, file_path_, ext_[i].s_to, ext_[i + 1].s_from, segments_[i + 1].label,
                       speed_, params_.fps, phase_, r, out.report);
        out.last_frame = static_cast<int>(r.frames.size()) - 1;
        r.segments.push_back(std::move(out));
    }

  private:
    // The jump, the crawl, the bend or locomotion (a walk, or what no example can drive).
    void RunController(size_t i, SynthesisResult& r, ControllerReport& report) {
        const segment::ClassifiedSegment& seg = segments_[i];
        const PieceExtent& e = ext_[i];
        const double fps = params_.fps;
        if (seg.behaviour() == Behaviour::kJump && !lib_.jumps.empty()) {
            RunJump(lib_.rig, e.jump, file_path_, e.jump_request, e.s_from, e.s_to, fps, r.frames,
                    report);
            phase_ = 0;  // the next walk starts from a left heel strike
        } else if (crawls_[i]) {
            report.notes = e.crawl_choice;
            RunCrawl(lib_.rig, e.crawl, file_path_, fps, r.frames, r.boundaries, report, phase_);
        } else if (motiondb::IsLowering(seg.behaviour()) && !lib_.bends.empty()) {
            RunBend(lib_.rig, *lib_.locomotion, lib_.bends, file_path_,
                    BendRequestOf(path_, seg, e, box_, speed_), fps, phase_, r.frames, report);
        } else {
            if (!motiondb::IsGait(seg.behaviour())) {
                report.notes.push_back(fmt::format(
                    "no {} example can drive the character: walked instead", seg.label));
            }
            if (i + 1 < segments_.size() && crawls_[i + 1])
                StepIntoCrawl(lib_, file_path_, speed_, fps, r.frames.empty(), min_walk_m_,
                              i + 2 < segments_.size() && segments_[i + 2].range.event, phase_,
                              std::span(ext_).subspan(i));
            RunLocomotion(*lib_.locomotion, file_path_, ext_[i].s_from, ext_[i].s_to, speed_, fps,
                          phase_, r.frames, report);
        }
    }

    const MotionLibrary& lib_;
    const std::vector<planner::PathSample>& path_;
    const FilePath file_path_;
    const std::vector<segment::ClassifiedSegment>& segments_;
    const planner::BoxModelParams& box_;
    const SynthesisParams& params_;
    std::vector<PieceExtent>& ext_;
    const std::vector<bool>& crawls_;
    const double speed_, min_walk_m_;
    double phase_ = 0;
};

// The motion with the event of segment i led into over `lead_in_s[i]` more: a jump's run-up
// lengthened, a crawl before a bend ended that much walking earlier.
SynthesisResult SynthesizeOnce(const MotionLibrary& lib,
                               const std::vector<planner::PathSample>& path,
                               const std::vector<segment::ClassifiedSegment>& segments,
                               const planner::BoxModelParams& box, const SynthesisParams& params,
                               const std::vector<double>& lead_in_s) {
    SynthesisResult r;
    r.fps = params.fps;
    const double speed =
        path.size() > 1 && path.back().t_s > 0 ? path.back().s_m / path.back().t_s : 1.2;
    const double min_walk_m = params.transition_s * speed;
    // 1. Where each event goes; 2. the pieces.
    PlacedEvents placed =
        EventPlacer(lib, path, segments, box, speed, min_walk_m, params.scene, lead_in_s).Place();
    r.conflicts = placed.conflicts;
    PiecePlayer player(lib, path, segments, box, params, placed, speed, min_walk_m);
    for (size_t i = 0; i < segments.size(); ++i) player.Play(i, r);
    FinishMotion(lib, params, placed.crawls, lead_in_s, r);
    return r;
}

// Per segment, the body's smallest clearance from the obstacles over the first 2 transitions'
// worth of frames of a jump (its run-up and take-off) or of a bend after a crawl (the switch
// from getting up); +inf for other segments.
std::vector<double> EntryClearances(const MotionLibrary& lib, const SynthesisResult& r,
                                    const std::vector<segment::ClassifiedSegment>& segments,
                                    const SynthesisParams& params) {
    std::vector<double> out(r.segments.size(), std::numeric_limits<double>::infinity());
    const int span = static_cast<int>(std::lround(2 * params.transition_s * params.fps));
    Behaviour event_before = Behaviour::kOther;
    for (size_t i = 0; i < r.segments.size(); ++i) {
        const SegmentSynthesis& s = r.segments[i];
        const bool entered =
            s.behaviour() == Behaviour::kJump ||
            (s.behaviour() == Behaviour::kBend && event_before == Behaviour::kCrawl);
        if (segments[i].range.event) event_before = s.behaviour();
        if (!entered || s.last_frame < s.first_frame) continue;
        const std::vector<SynthFrame> way_in(
            r.frames.begin() + s.first_frame,
            r.frames.begin() + std::min(s.last_frame, s.first_frame + span) + 1);
        const std::vector<double> clear = FrameClearances(lib.rig, way_in, *params.scene, 0.0);
        out[i] = *std::min_element(clear.begin(), clear.end());
    }
    return out;
}

}  // namespace

SynthesisResult Synthesize(const MotionLibrary& lib, const std::vector<planner::PathSample>& path,
                           const std::vector<segment::ClassifiedSegment>& segments,
                           const planner::BoxModelParams& box, const SynthesisParams& params) {
    std::vector<double> lead_in(segments.size(), 0.0);
    SynthesisResult r = SynthesizeOnce(lib, path, segments, box, params, lead_in);
    if (!params.scene) return r;
    // An event whose way in enters the obstacle is made again with a longer lead-in, so that
    // the transition into it settles first: a jump's run-up, the walk between a crawl and a
    // bend. Kept where that is clearer.
    const std::vector<double> before = EntryClearances(lib, r, segments, params);
    for (size_t i = 0; i < before.size(); ++i)
        if (before[i] < -kPenetrationToleranceM) lead_in[i] = params.transition_s;
    if (std::all_of(lead_in.begin(), lead_in.end(), [](double l) { return l == 0; })) return r;
    SynthesisResult longer = SynthesizeOnce(lib, path, segments, box, params, lead_in);
    const std::vector<double> after = EntryClearances(lib, longer, segments, params);
    if (*std::min_element(after.begin(), after.end()) <=
        *std::min_element(before.begin(), before.end()))
        return r;
    for (size_t i = 0; i < longer.segments.size(); ++i) {
        if (lead_in[i] == 0) continue;
        longer.segments[i].report.notes.push_back(
            segments[i].behaviour() == Behaviour::kJump
                ? fmt::format("run-up lengthened by {:.2f} s and kept on its own progress: the "
                              "transition into the jump had put the take-off foot in the obstacle",
                              lead_in[i])
                : fmt::format("the crawl before ends {:.2f} s of walking earlier: the transition "
                              "from getting up had put the head in the obstacle",
                              lead_in[i]));
    }
    return longer;
}

std::string EventConflict::ToString() const {
    if (after < 0) {
        return fmt::format(
            "the {} (segment {}) needs {:.3f} m more path than is left before the goal to end in a "
            "walk",
            before_label, before, missing_m);
    }
    return fmt::format(
        "the {} (segment {}) and the {} (segment {}) need {:.3f} m more path between their "
        "obstacles than there is (the {} must begin by {:.2f} m)",
        before_label, before, after_label, after, missing_m, after_label, at_s_m);
}

mocap::BvhDocument ToBvh(const MotionLibrary& lib, const SynthesisResult& result) {
    const mocap::Skeleton& s = *lib.rig.skeleton;
    mocap::BvhDocument doc;
    doc.source = "synthesized";
    doc.root = s.ToRaw();
    doc.num_channels = s.num_channels();
    doc.num_frames = static_cast<int>(result.frames.size());
    doc.frame_time_s = 1.0 / result.fps;
    doc.motion.resize(static_cast<size_t>(doc.num_frames) * static_cast<size_t>(doc.num_channels));
    for (int f = 0; f < doc.num_frames; ++f) {
        double* row =
            doc.motion.data() + static_cast<size_t>(f) * static_cast<size_t>(doc.num_channels);
        PoseToChannels(s, result.frames[static_cast<size_t>(f)].pose,
                       f > 0 ? row - doc.num_channels : nullptr, row);
    }
    return doc;
}

nlohmann::json MotionJson(const SynthesisResult& result,
                          const std::vector<segment::ClassifiedSegment>& classified) {
    nlohmann::json segs = nlohmann::json::array();
    for (size_t i = 0; i < result.segments.size(); ++i) {
        const SegmentSynthesis& s = result.segments[i];
        const segment::ClassifiedSegment& c = classified[i];
        nlohmann::json clips = nlohmann::json::array();
        for (const auto& [clip, w] : s.report.clips)
            clips.push_back({{"clip", clip}, {"weight", w}});
        segs.push_back({{"label", s.label},
                        {"frames", {s.first_frame, s.last_frame}},
                        {"path_frames", {c.range.first, c.range.last}},
                        {"event", c.range.event},
                        {"confidence", s.confidence},
                        {"distance", c.classification.distance},
                        {"beyond_reject_distance", c.beyond_reject},
                        {"unconstrained_label", c.unconstrained.label == "unknown"
                                                    ? c.unconstrained.nearest_label
                                                    : c.unconstrained.label},
                        {"unconstrained_distance", c.unconstrained.distance},
                        {"speed_mps", c.params.speed_mps},
                        {"turn_rate_dps", c.params.turn_rate_dps},
                        {"jump_height_m", c.params.jump_height_m},
                        {"bend_depth_m", c.params.bend_depth_m},
                        {"obstacle_s_m", c.params.obstacle_s_m},
                        {"clips", clips},
                        {"notes", s.report.notes}});
    }
    return {{"fps", result.fps}, {"frames", result.frames.size()}, {"segments", segs}};
}

}  // namespace mocapnav::synthesis
