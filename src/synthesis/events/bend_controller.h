#pragma once
// The bend controller (paper Sec. 6.3): the upper body from a bend example, as deep as the
// planner lowered the head box; the legs keep walking.

#include <utility>
#include <vector>

#include "synthesis/events/event_source.h"
#include "synthesis/frames/path_frame.h"
#include "synthesis/frames/synth_frame.h"
#include "synthesis/locomotion/gait_cycles.h"

namespace mocapnav::synthesis {

struct BendRequest {
    double s_from = 0, s_to = 0;
    // How far the planner lowered the head box, by arc length (sampled along the path).
    std::vector<std::pair<double, double>> head_drop_m;
    double head_limit_m = 0;  // the head top must stay below this where it is lowest
    double speed_mps = 1.2;
    bool crawl = false;
};
// The bend: root and legs from locomotion, spine, neck, head and arms from the bend example's
// deepest pose, blended per joint by how far the planner lowered the head; the bend's depth is
// found by bisection so the head clears, and the pelvis is lowered (a crouch) when even the full
// bend does not.
void RunBend(const CharacterRig& rig, const LocomotionBlender& blender,
             const std::vector<EventSource>& bends, const FilePath& path, const BendRequest& req,
             double fps, double& phase, std::vector<SynthFrame>& out, ControllerReport& report);

}  // namespace mocapnav::synthesis
