#include "synthesis/motion_synthesizer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/log.h"
#include "synthesis/foot_ik.h"
#include "synthesis/path_frame.h"
#include "synthesis/pelvis_smoothing.h"
#include "synthesis/support_planting.h"

namespace mocapnav::synthesis {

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

MotionLibrary BuildMotionLibrary(const mocap::Clip& character, const std::string& character_source,
                                 const std::vector<mocap::LibraryClip>& clips,
                                 const motiondb::MotionDatabase& db,
                                 const std::vector<std::string>& locomotion_clips,
                                 const CrawlChainClips& crawl_clips,
                                 const std::optional<CrawlChainClips>& crawl_on_hands_clips) {
    MotionLibrary lib;
    lib.rig = MakeRig(character, character_source);
    lib.character_clip = character.name;
    std::map<std::string, const SourceMotion*> by_clip;
    auto source = [&](const mocap::LibraryClip& c) -> const SourceMotion* {
        const std::string key = c.collection + "/" + c.clip.name;
        if (auto it = by_clip.find(key); it != by_clip.end()) return it->second;
        std::string why;
        if (!CanDrive(lib.rig, *c.clip.skeleton, &why)) {
            lib.skipped.push_back(fmt::format("{}: {}", c.clip.name, why));
            return by_clip[key] = nullptr;
        }
        lib.motions.push_back(Retarget(lib.rig, c.clip, c.entry.label));
        return by_clip[key] = &lib.motions.back();
    };
    std::vector<GaitCycle> cycles;
    for (const mocap::LibraryClip& c : clips) {
        if (std::find(locomotion_clips.begin(), locomotion_clips.end(), c.clip.name) ==
            locomotion_clips.end())
            continue;
        const SourceMotion* m = source(c);
        if (!m) continue;
        for (auto& cycle : ExtractGaitCycles(lib.rig, *m)) cycles.push_back(std::move(cycle));
        for (auto& cycle : ExtractGaitCycles(lib.rig, Mirror(lib.rig, *m)))
            cycles.push_back(std::move(cycle));
    }
    lib.locomotion = std::make_unique<LocomotionBlender>(std::move(cycles));
    // Examples of clips that cannot drive the character (the extra folder's SFU and Bandai
    // skeletons) classify but never drive it: so the SFU vaults, jumps to the classifier, are no
    // jump sources (a vault's hands need the obstacle under them, which nothing here places).
    for (const motiondb::MotionExample& e : db.examples()) {
        if (e.label != "jump" && e.label != "bend") continue;
        const auto it = std::find_if(clips.begin(), clips.end(), [&](const mocap::LibraryClip& c) {
            return c.clip.name == e.clip && c.collection == e.collection;
        });
        if (it == clips.end()) continue;
        const SourceMotion* m = source(*it);
        if (!m) continue;
        (e.label == "jump" ? lib.jumps : lib.bends).push_back({e.label, m, e.window, e.params});
    }
    auto named = [&](const std::string& name) -> const SourceMotion* {
        const auto it = std::find_if(clips.begin(), clips.end(), [&](const mocap::LibraryClip& c) {
            return c.clip.name == name;
        });
        return it == clips.end() ? nullptr : source(*it);
    };
    auto crawl_of = [&](const CrawlChainClips& clips_of_chain) {
        std::array<const SourceMotion*, 5> chain{};
        const auto names = clips_of_chain.Names();
        for (size_t i = 0; i < names.size(); ++i)
            chain[i] = names[i].empty() ? nullptr : named(names[i]);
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

// Where the planner lay the model down into the crawl posture along a segment, and the
// lowest height its head box kept free there.
CrawlRequest CrawlRequestOf(const std::vector<planner::PathSample>& path,
                            const segment::ClassifiedSegment& seg,
                            const planner::BoxModelParams& box) {
    CrawlRequest req;
    req.under_from_m = 1e300;
    req.under_to_m = -1e300;
    req.clearance_m = 1e300;
    const double lying =
        box.boxes[4].crawl_m + 0.5 * (box.boxes[4].bend_lowest_m - box.boxes[4].crawl_m);
    for (int f = seg.range.first; f <= seg.range.last; ++f) {
        const planner::PathSample& p = path[static_cast<size_t>(f)];
        if (p.heights[4] > lying) continue;
        req.under_from_m = std::min(req.under_from_m, p.s_m);
        req.under_to_m = std::max(req.under_to_m, p.s_m);
        req.clearance_m = std::min(req.clearance_m, box.Top(4, p.heights[4]));
    }
    return req;
}

// The lowest underside of an obstacle over the path between arc lengths `from` and `to` (m
// above the floor), within 0.3 m of it (the body's half width); +inf where nothing is over it.
// Obstacles standing on the floor (walls, boxes) are no roof.
double FreeHeightOver(const scene::Scene& scene, const std::vector<planner::PathSample>& path,
                      double from, double to) {
    constexpr double kBeside = 0.3, kOnFloor = 0.05;
    double free = std::numeric_limits<double>::infinity();
    for (const planner::PathSample& p : path) {
        if (p.s_m < from || p.s_m > to) continue;
        for (const scene::Obstacle& o : scene.obstacles) {
            Eigen::Vector3d lo, hi;
            Eigen::Vector2d at = p.position;
            if (o.kind == scene::Obstacle::Kind::kBox) {
                const double c = std::cos(o.yaw_rad), sn = std::sin(o.yaw_rad);
                const Eigen::Vector2d d = p.position - o.center.head<2>();
                at = {c * d.x() + sn * d.y(), -sn * d.x() + c * d.y()};
                lo = Eigen::Vector3d(0, 0, o.center.z()) - 0.5 * o.size;
                hi = Eigen::Vector3d(0, 0, o.center.z()) + 0.5 * o.size;
            } else {
                lo = o.mesh.Min();
                hi = o.mesh.Max();
            }
            if (lo.z() <= kOnFloor || (at.array() < lo.head<2>().array() - kBeside).any() ||
                (at.array() > hi.head<2>().array() + kBeside).any())
                continue;
            free = std::min(free, lo.z());
        }
    }
    return free;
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

// 1. Where each piece runs along the path; `crawls[i]` says whether segment i crawls.
std::vector<PieceExtent> PlaceEvents(const MotionLibrary& lib,
                                     const std::vector<planner::PathSample>& path,
                                     const std::vector<segment::ClassifiedSegment>& segments,
                                     const planner::BoxModelParams& box, double min_walk_m,
                                     const scene::Scene* scene, std::vector<bool>& crawls) {
    auto nominal_end = [&](size_t i) {
        return i + 1 < segments.size() ? path[static_cast<size_t>(segments[i + 1].range.first)].s_m
                                       : path.back().s_m;
    };
    auto is_jump = [&](size_t i) { return segments[i].label == "jump" && !lib.jumps.empty(); };
    crawls.assign(segments.size(), false);
    std::vector<PieceExtent> ext(segments.size());
    double cursor = path.front().s_m;
    for (size_t i = 0; i < segments.size(); ++i) {
        const segment::ClassifiedSegment& seg = segments[i];
        ext[i].s_from = path[static_cast<size_t>(seg.range.first)].s_m;
        ext[i].s_to = nominal_end(i);
        CrawlRequest crawl;
        if (seg.label == "crawl" && lib.crawl.complete()) {
            crawl = CrawlRequestOf(path, seg, box);
            crawls[i] = crawl.under_to_m >= crawl.under_from_m;  // the planner lay down
        }
        if (is_jump(i)) {
            JumpRequest& req = ext[i].jump_request;
            req.obstacle_s_m = seg.params.obstacle_s_m;
            req.speed_mps = seg.params.speed_mps;
            for (int f = seg.range.first; f <= seg.range.last; ++f) {
                req.clearance_m = std::max(req.clearance_m,
                                           box.Bottom(0, path[static_cast<size_t>(f)].heights[0]));
            }
            ext[i].jump = PlanJump(lib.rig, lib.jumps, req, 0.7);
            ext[i].s_from = std::max(cursor, req.obstacle_s_m - ext[i].jump.before_m);
            ext[i].s_to = std::max(ext[i].s_from + 0.2, req.obstacle_s_m + ext[i].jump.after_m);
        } else if (crawls[i]) {
            // The chain is placed by the obstacle; a walk before it that is too short is
            // shortened to nothing.
            ext[i].crawl_request = crawl;
            ext[i].crawl_sources = &ChooseCrawl(lib, scene, path, crawl, ext[i].crawl_choice);
            ext[i].crawl = PlanCrawl(lib.rig, *ext[i].crawl_sources, crawl);
            StartNoEarlierThan(lib.rig, cursor, ext[i].crawl);
            ext[i].s_from = ext[i].crawl.s_from;
            ext[i].s_to = ext[i].crawl.s_to;
        } else if (seg.range.event) {
            ext[i].s_from = std::max(cursor, ext[i].s_from);
            ext[i].s_to = std::max(ext[i].s_from + 0.2, ext[i].s_to);
        }
        cursor = ext[i].s_to;
    }
    // Walks end where the next piece starts; the last piece ends at the goal.
    for (size_t i = 0; i < segments.size(); ++i) {
        if (i > 0) ext[i].s_from = ext[i - 1].s_to;
        if (!segments[i].range.event && i + 1 < segments.size())
            ext[i].s_to = std::max(ext[i].s_from, ext[i + 1].s_from);
        if (i + 1 == segments.size()) ext[i].s_to = std::max(ext[i].s_from, path.back().s_m);
    }
    // A last walk shorter than a transition is left out: the piece before reaches the goal,
    // or nearly (a crawl's walk out of the crouch ended 1 cm short of one, and the walk's one
    // frame jumped 30 rad/s).
    if (ext.size() > 1 && !segments.back().range.event &&
        ext.back().s_to - ext.back().s_from < min_walk_m)
        ext.back().s_to = ext.back().s_from;
    return ext;
}

// A walk into a crawl ends at the phase of the walk into the crouch at the chain's start, so the
// clip steps on with the same foot: out of step, the switch blended a planted foot into a
// swinging one, which skidded 20 cm a frame along the floor. A `first` walk may start at any
// phase: `phase` becomes the one that ends there. A walk after another piece starts at the phase
// that piece left it: the chain moves back along the path instead, by the distance (less than a
// stride; the crawl gets longer by as much) that puts the clip's step where the walk's is, if the
// walk keeps a transition's length and the piece after the chain keeps its room. The phase
// advances by the same amount from any start (the blend's weights do not depend on it), so one
// scratch walk measures it. `pieces`: the walk, the chain and what follows.
void StepIntoCrawl(const MotionLibrary& lib, const FilePath& path, double speed, double fps,
                   bool first, double min_walk_m, double& phase, std::span<PieceExtent> pieces) {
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
    pieces[2].s_from = chain.s_to;
}

}  // namespace

SynthesisResult Synthesize(const MotionLibrary& lib, const std::vector<planner::PathSample>& path,
                           const std::vector<segment::ClassifiedSegment>& segments,
                           const planner::BoxModelParams& box, const SynthesisParams& params) {
    SynthesisResult r;
    r.fps = params.fps;
    const FilePath file_path(lib.rig, path);
    const double speed =
        path.size() > 1 && path.back().t_s > 0 ? path.back().s_m / path.back().t_s : 1.2;
    std::vector<bool> crawls;
    const double min_walk_m = params.transition_s * speed;
    std::vector<PieceExtent> ext =
        PlaceEvents(lib, path, segments, box, min_walk_m, params.scene, crawls);
    auto is_jump = [&](size_t i) { return segments[i].label == "jump" && !lib.jumps.empty(); };
    // 2. Pieces.
    double phase = 0;
    for (size_t i = 0; i < segments.size(); ++i) {
        const segment::ClassifiedSegment& seg = segments[i];
        SegmentSynthesis out;
        out.label = seg.label;
        out.confidence = seg.classification.confidence;
        out.first_frame = static_cast<int>(r.frames.size());
        if (ext[i].s_to - ext[i].s_from < 1e-3) {
            out.report.notes.push_back(
                "no room left on the path: the neighbouring pieces cover it");
            out.last_frame = out.first_frame - 1;
            r.segments.push_back(std::move(out));
            continue;
        }
        if (!r.frames.empty()) r.boundaries.push_back(out.first_frame);
        if (is_jump(i)) {
            RunJump(lib.rig, ext[i].jump, file_path, ext[i].jump_request, ext[i].s_from,
                    ext[i].s_to, params.fps, r.frames, out.report);
            phase = 0;  // the next walk starts from a left heel strike
        } else if (crawls[i]) {
            out.report.notes = ext[i].crawl_choice;
            RunCrawl(lib.rig, ext[i].crawl, file_path, params.fps, r.frames, r.boundaries,
                     out.report, phase);
        } else if ((seg.label == "bend" || seg.label == "crawl") && !lib.bends.empty()) {
            BendRequest req;
            req.s_from = ext[i].s_from;
            req.s_to = ext[i].s_to;
            req.speed_mps = speed;
            req.crawl = seg.label == "crawl";
            req.head_limit_m = 1e300;
            for (int f = seg.range.first; f <= seg.range.last; ++f) {
                const planner::PathSample& p = path[static_cast<size_t>(f)];
                req.head_drop_m.emplace_back(p.s_m,
                                             std::max(0.0, box.boxes[4].neutral_m - p.heights[4]));
                req.head_limit_m = std::min(req.head_limit_m, box.Top(4, p.heights[4]));
            }
            RunBend(lib.rig, *lib.locomotion, lib.bends, file_path, req, params.fps, phase,
                    r.frames, out.report);
        } else {
            if (seg.label != "walk" && seg.label != "run") {
                out.report.notes.push_back(fmt::format(
                    "no {} example can drive the character: walked instead", seg.label));
            }
            if (i + 1 < segments.size() && crawls[i + 1])
                StepIntoCrawl(lib, file_path, speed, params.fps, r.frames.empty(), min_walk_m,
                              phase, std::span(ext).subspan(i));
            RunLocomotion(*lib.locomotion, file_path, ext[i].s_from, ext[i].s_to, speed, params.fps,
                          phase, r.frames, out.report);
        }
        out.last_frame = static_cast<int>(r.frames.size()) - 1;
        r.segments.push_back(std::move(out));
    }
    ApplyTransitions(r.frames, r.boundaries, params.transition, params.transition_s, params.fps);
    // 4 mm: under the 5 mm a step is held to, over captured walking's 2-4 mm jerk.
    r.pelvis_smoothed_frames = SmoothPelvisJolts(r.frames, lib.rig.unit_to_m, 0.004);
    if (params.foot_ik) {
        std::vector<Pose> before;
        before.reserve(r.frames.size());
        for (const SynthFrame& f : r.frames) before.push_back(f.pose);
        PlantFeet(lib.rig, r.frames, params.fps);
        // 0.15 s each side of a switch: long enough for the correction's speed to change
        // gently (the largest jump on the paper scenes fell from 14.7 to 1.2 rad/s), short
        // enough to keep most of the plants. The price: foot skating rose 2-6% there.
        SmoothCorrectionsAtBoundaries(
            before, r.frames, r.boundaries,
            std::max(2, static_cast<int>(std::lround(0.15 * params.fps))));
        // After the smoothing: the crawl's supports are held and eased on their own (smoothed
        // at the crawl's cuts, a hand held on its spot drifted off it and its lift to the next
        // flattened into a 4 m/s sweep along the floor: the hands slid 0.009-0.013 m/s, 0.005
        // planted after it).
        for (size_t i = 0; i < r.segments.size(); ++i) {
            if (crawls[i])
                PlantCrawlSupports(lib.rig, r.frames, r.segments[i].first_frame,
                                   r.segments[i].last_frame, params.fps);
        }
        // Last, so that nothing moves the arms after; a turn is eased over its own 0.3 s.
        if (params.scene)
            r.arm_clearance =
                KeepArmsClear(lib.rig, *params.scene, r.frames, params.fps, params.arm_clearance);
    }
    return r;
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
