#pragma once
// Whole-body motion synthesis (paper Sec. 6.3, Algorithm 1): every classified segment of a
// planned path is given to its behaviour's controller, the pieces are joined by transitions,
// and planted feet are held by IK. The motion library is built once per character and then
// shared read-only.

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "mocap/bvh.h"
#include "mocap/clip_library.h"
#include "motiondb/behaviour.h"
#include "motiondb/motion_database.h"
#include "planner/box_model.h"
#include "scene/scene.h"
#include "segment/path_segmenter.h"
#include "synthesis/crawl/crawl_controller.h"
#include "synthesis/events/event_source.h"
#include "synthesis/frames/synth_frame.h"
#include "synthesis/locomotion/gait_cycles.h"
#include "synthesis/passes/arm_clearance.h"
#include "synthesis/passes/foot_clearance.h"
#include "synthesis/passes/self_clearance.h"
#include "synthesis/passes/transitions.h"
#include "synthesis/quality_metrics.h"

namespace mocapnav::synthesis {

// The locomotion clips the controller blends by default: the straight CMU walks and runs at
// several speeds plus the curved walk 16_11 (the basketball turns 06_10/06_11, uneven terrain
// 03_01 and mixed-direction 09_12 are left out).
std::vector<std::string> DefaultLocomotionClips();

struct MotionLibrary {
    CharacterRig rig;
    std::string character_clip;
    std::deque<SourceMotion> motions;  // owned; sources point into it
    std::unique_ptr<LocomotionBlender> locomotion;
    std::vector<EventSource> jumps, bends;
    CrawlSources crawl;  // complete when every clip of the crawl chain drives the character
    // A crawl on hands and knees (the SFU one, with the extra clips): used under an obstacle
    // that leaves room for it, the prone `crawl` under a lower one.
    CrawlSources crawl_on_hands;
    std::vector<std::string> skipped;  // clips that cannot drive the character, and why
    std::string ToString() const;
};

// Builds the library from the loaded clips: `character` is the clip whose skeleton is
// animated; locomotion cycles come from `locomotion_clips` (and their mirror images), jump
// and bend examples from the database's examples whose clips can drive the character, the
// crawl from the clips of `crawl_clips` (and `crawl_on_hands_clips`, when given, the crawl on
// hands and knees).
MotionLibrary BuildMotionLibrary(
    const mocap::Clip& character, const std::string& character_source,
    const std::vector<mocap::LibraryClip>& clips, const motiondb::MotionDatabase& db,
    const std::vector<std::string>& locomotion_clips = DefaultLocomotionClips(),
    const CrawlChainClips& crawl_clips = {},
    const std::optional<CrawlChainClips>& crawl_on_hands_clips = std::nullopt);

struct SynthesisParams {
    TransitionMode transition = TransitionMode::kInertialization;
    double transition_s = 0.4;
    bool foot_ik = true;
    double fps = 30;
    // The scene the motion passes through (not owned; may be null): with the IK, the arms are
    // then kept out of its obstacles' sides (KeepArmsClear).
    const scene::Scene* scene = nullptr;
    ArmClearanceParams arm_clearance;
};

// Two neighbouring events whose clips need more path than lies between their obstacles, even
// after the crawl ends early and the walk between them is cut to nothing (or an event whose
// landing needs more path than is left before the goal): no clip sequence keeps both clear.
struct EventConflict {
    int before = -1, after = -1;  // segment indices; `after` is -1 for the goal
    std::string before_label, after_label;
    double at_s_m = 0;     // arc length where the second one has to begin
    double missing_m = 0;  // how much more path the two would need
    std::string ToString() const;
};

struct SegmentSynthesis {
    std::string label;
    motiondb::Behaviour behaviour() const { return motiondb::BehaviourOf(label); }
    int first_frame = 0, last_frame = 0;
    double confidence = 0;
    ControllerReport report;
};

struct SynthesisResult {
    std::vector<SynthFrame> frames;
    std::vector<int> boundaries;  // first frame of every segment after the first
    std::vector<SegmentSynthesis> segments;
    double fps = 30;
    int pelvis_smoothed_frames = 0;  // frames whose root SmoothPelvisJolts moved
    int toe_tips_lifted_frames = 0;  // frames whose toes LiftToeTips bent up
    ArmClearanceReport arm_clearance;
    SelfClearanceReport self_clearance;  // the arms turned out of the legs and trunk
    FootClearanceReport foot_clearance;
    // Non-empty: the motion would drop an event or pass through an obstacle; a caller refuses
    // it (`no_motion`) rather than show it.
    std::vector<EventConflict> conflicts;
};

// Synthesizes the whole motion. `box_model` gives the obstacles' heights from the planned box
// heights (the feet box bottom over a wall, the head box top under a beam).
SynthesisResult Synthesize(const MotionLibrary& library,
                           const std::vector<planner::PathSample>& path,
                           const std::vector<segment::ClassifiedSegment>& segments,
                           const planner::BoxModelParams& box_model, const SynthesisParams& params);

// The motion as a BVH document of the character's skeleton.
mocap::BvhDocument ToBvh(const MotionLibrary& library, const SynthesisResult& result);
// motion.json: per segment its label, frames, confidence, clips and weights, and notes.
nlohmann::json MotionJson(const SynthesisResult& result,
                          const std::vector<segment::ClassifiedSegment>& classified);

}  // namespace mocapnav::synthesis
