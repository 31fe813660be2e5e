#pragma once
// The jump controller (paper Sec. 6.3): a jump example of the database, trimmed around its flight
// and placed so the flight's peak is over the obstacle.

#include <vector>

#include "synthesis/events/event_source.h"
#include "synthesis/frames/path_frame.h"
#include "synthesis/frames/synth_frame.h"

namespace mocapnav::synthesis {

// A jump example prepared for one obstacle: trimmed to its flight and the steps around it,
// and how far along the path it reaches before and after its peak.
struct JumpPlan {
    const EventSource* source = nullptr;
    double first = 0, peak = 0, last = 0;  // clip frames
    double before_m = 0, after_m = 0;      // arc length covered before and after the peak
};

struct JumpRequest {
    double obstacle_s_m = 0;  // where the flight must be
    double speed_mps = 0;
    double clearance_m = 0;  // the obstacle's top: the feet must pass above it
    // How far along the path from the obstacle point a foot counts as over it: the obstacle's
    // half depth along the path where the feet cross it (a wall at an angle is deeper there).
    double reach_m = 0.15;
    // Seconds of the clip's run-up kept before its usual steps, for a transition into the
    // jump to settle in before the take-off (a walk's foot blended into the take-off step
    // planted it in the obstacle's face).
    double lead_in_s = 0;
};

// Chooses the example closest in speed and in how high it lifts the feet, trimmed to 0.45 s
// around its flight; its stride is kept, the flight covering at least `min_flight_m` so that it
// spans the obstacle.
JumpPlan PlanJump(const CharacterRig& rig, const std::vector<EventSource>& jumps,
                  const JumpRequest& req, double min_flight_m);
// The jump from arc length `s_from` to `s_to` with the flight's peak over the obstacle: the
// root advances with the clip's own steps and makes up distance in the air, and the flight is
// lifted when the feet over the obstacle would not clear it (the paper's first limitation).
void RunJump(const CharacterRig& rig, const JumpPlan& plan, const FilePath& path,
             const JumpRequest& req, double s_from, double s_to, double fps,
             std::vector<SynthFrame>& out, ControllerReport& report);

}  // namespace mocapnav::synthesis
