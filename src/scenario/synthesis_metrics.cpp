#include "scenario/synthesis_metrics.h"

#include <algorithm>
#include <map>

#include "motiondb/behaviour.h"
#include "synthesis/passes/transitions.h"
#include "synthesis/quality_metrics.h"

namespace mocapnav::scenario {
namespace {

nlohmann::json Comparisons(const SharedResources& shared, const ScenarioResult& r,
                           const scene::Scene& scene, const ScenarioSettings& settings,
                           double skating_with) {
    // The same motion without IK, with each transition mode, measured the same way; the one in
    // the scenario's own mode is also the no-IK reference for foot skating. In the same scene:
    // without it a crawl under a slab with room for hands and knees went prone, and the
    // hands-and-knees crawl's IK was measured against the prone crawl's skating.
    const auto& lib = *shared.library;
    const double fps = settings.synthesis.fps;
    nlohmann::json modes = nlohmann::json::object();
    double skating_without = 0;
    for (synthesis::TransitionMode m :
         {synthesis::TransitionMode::kCut, synthesis::TransitionMode::kCrossfade,
          synthesis::TransitionMode::kInertialization}) {
        synthesis::SynthesisParams p = settings.synthesis;
        p.transition = m;
        p.foot_ik = false;  // the IK pass would blur what the transitions did
        p.scene = &scene;
        const auto motion =
            synthesis::Synthesize(lib, r.plan.samples, r.segments, shared.character.box_model, p);
        modes[std::string(synthesis::TransitionModeName(m))] =
            synthesis::LargestAngularSpeedJump(motion.frames, motion.boundaries, fps);
        if (m == settings.synthesis.transition)
            skating_without = synthesis::FootSkating(lib.rig, motion.frames, fps);
    }
    return {
        {"transition_speed_jump_rad_per_s_without_ik", modes},
        {"foot_skating_without_ik_mps", skating_without},
        {"foot_skating_reduction", skating_without > 0 ? 1 - skating_with / skating_without : 0.0}};
}

}  // namespace

nlohmann::json BehaviourMetrics(const anim::CharacterRig& rig, const ScenarioResult& r,
                                const std::vector<double>& clearance, double fps) {
    std::map<std::string, double> closest;
    nlohmann::json crawls = nlohmann::json::array();
    for (const synthesis::SegmentSynthesis& s : r.motion.segments) {
        if (s.last_frame < s.first_frame) continue;
        double& c = closest.emplace(s.label, synthesis::kClearanceReachM).first->second;
        for (int f = s.first_frame; f <= s.last_frame; ++f)
            c = std::min(c, clearance[static_cast<size_t>(f)]);
        if (motiondb::BehaviourOf(s.label) == motiondb::Behaviour::kCrawl)
            crawls.push_back(synthesis::MeasureCrawlSupport(rig, r.motion.frames, s.first_frame,
                                                            s.last_frame, fps)
                                 .ToJson());
    }
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [label, c] : closest) out[label] = {{"clearance_min_m", c}};
    if (!crawls.empty()) out["crawl"]["support"] = crawls;
    return out;
}

nlohmann::json SynthesisMetrics(const SharedResources& shared, const ScenarioResult& r,
                                const scene::Scene& scene, const ScenarioSettings& settings) {
    const auto quality =
        synthesis::MeasureQuality(shared.library->rig, r.motion.frames, settings.synthesis.fps,
                                  r.plan.samples, scene, r.motion.boundaries);
    nlohmann::json m = {
        {"scene", scene.name},
        {"data", shared.data_description},
        {"character", shared.character.source},
        {"motion_library", shared.library->ToString()},
        {"frames", r.motion.frames.size()},
        {"fps", settings.synthesis.fps},
        {"transition", std::string(synthesis::TransitionModeName(settings.synthesis.transition))},
        {"transition_s", settings.synthesis.transition_s},
        {"foot_ik", settings.synthesis.foot_ik},
        {"synthesis_s", r.times.Seconds(core::Stage::kSynthesis)},
        {"synthesis_ms_per_frame", 1e3 * r.times.Seconds(core::Stage::kSynthesis) /
                                       std::max<size_t>(1, r.motion.frames.size())},
        {"quality", quality.ToJson()},
        {"pelvis_smoothed_frames", r.motion.pelvis_smoothed_frames},
        {"toe_tips_lifted_frames", r.motion.toe_tips_lifted_frames},
        {"arm_clearance",
         {{"frames_turned", r.motion.arm_clearance.frames_turned},
          {"largest_turn_deg", r.motion.arm_clearance.largest_turn_rad * 180 / M_PI}}},
        {"foot_clearance",
         {{"frames_moved", r.motion.foot_clearance.frames_moved},
          {"largest_move_m", r.motion.foot_clearance.largest_move_m}}},
        {"labels", r.labels()},
        {"expected_labels", scene.expected_behaviours},
        {"targets",
         {{"root_deviation_max_m", 0.15},
          {"penetrating_frames", 0},
          {"foot_skating_reduction", 0.5},
          {"foot_skating_mps", 0.05},
          {"pelvis_step_max_m", 0.005},
          {"transition_speed_jump_rad_per_s", 3.0}}}};
    m["comparisons"] = Comparisons(shared, r, scene, settings, quality.foot_skating_mps);
    m["behaviours"] =
        BehaviourMetrics(shared.library->rig, r, quality.frame_clearance_m, settings.synthesis.fps);
    return m;
}

}  // namespace mocapnav::scenario
