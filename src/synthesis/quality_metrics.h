#pragma once
// How good a synthesized motion is, measured: root deviation from the planned path, foot
// skating, penetration of obstacles by the body, and smoothness at transitions.

#include <array>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "planner/path_postprocess.h"
#include "scene/scene.h"
#include "synthesis/frames/synth_frame.h"

namespace mocapnav::synthesis {

// How deep the body may reach into an obstacle before the motion is wrong (capsules are
// approximate).
inline constexpr double kPenetrationToleranceM = 0.01;

struct QualityMetrics {
    double root_deviation_mean_m = 0, root_deviation_max_m = 0;  // horizontal distance to the path
    double foot_skating_mps = 0;   // Zhang et al. 2018, see FootSkating()
    int penetrating_frames = 0;    // frames with a capsule more than kPenetrationToleranceM inside
    double penetration_max_m = 0;  // an obstacle
    int penetration_max_frame = -1;
    // The penetrating frames as runs of consecutive ones, [first, last] each.
    std::vector<std::array<int, 2>> penetrating_runs;
    double transition_speed_jump_rps = 0;  // see LargestAngularSpeedJump()
    double pelvis_step_max_m = 0;          // see PelvisStep()
    int pelvis_step_frame = -1;
    // Per frame, the body's smallest clearance from the obstacles (FrameClearances, at most
    // kClearanceReachM); not in ToJson.
    std::vector<double> frame_clearance_m;
    nlohmann::json ToJson() const;
};

// Mean over frames and foot joints (ankles, toes) of the horizontal speed v of a joint while it
// is within H = 2.5 cm of its planted height h0, weighted by (2 - 2^((h - h0)/H)) (Zhang, Starke,
// Komura and Saito 2018, "Mode-adaptive neural networks for quadruped motion control").
double FootSkating(const CharacterRig& rig, const std::vector<SynthFrame>& frames, double fps);
// Per frame, the smallest distance between the body's capsules and the obstacles (negative:
// inside), at most `reach_m`.
inline constexpr double kClearanceReachM = 2.0;
std::vector<double> FrameClearances(const CharacterRig& rig, const std::vector<SynthFrame>& frames,
                                    const scene::Scene& scene, double reach_m);

// How a crawl rests on the floor over frames [first, last]: of the crawling frames (pelvis
// below 0.45 m, the head less than 0.2 m above it), those with a knee and those with a forearm or
// hand within 3 cm of the floor (capsule surfaces, above or below it), how fast a supporting knee
// or arm slides while it stays down (the mean of the points, and the worst point's), how far a
// knee or arm goes under the floor (the frames more than 1 cm), and the fastest an arm joint
// moves about the pelvis from one crawling frame to the next.
struct CrawlSupport {
    int frames = 0, knees_on_floor = 0, arms_on_floor = 0, under_floor_frames = 0;
    double knee_slide_mps = 0, arm_slide_mps = 0, under_floor_max_m = 0;
    double knee_slide_max_mps = 0, arm_slide_max_mps = 0;  // the worst single point's
    double arm_speed_max_mps = 0;  // the fastest an arm joint moves about the pelvis
    nlohmann::json ToJson() const;
};
CrawlSupport MeasureCrawlSupport(const CharacterRig& rig, const std::vector<SynthFrame>& frames,
                                 int first, int last, double fps);

QualityMetrics MeasureQuality(const CharacterRig& rig, const std::vector<SynthFrame>& frames,
                              double fps, const std::vector<planner::PathSample>& path,
                              const scene::Scene& scene, const std::vector<int>& boundaries);

}  // namespace mocapnav::synthesis
