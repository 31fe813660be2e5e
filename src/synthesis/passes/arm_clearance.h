#pragma once
// The arms kept out of the obstacles the body passes. The planner keeps the box model clear, and
// its box around the hands is as wide as the hips: in a turn past a box, a walking arm can swing
// a hand into it. Where an arm comes within a
// margin of an obstacle beside it, its shoulder turns it away, the turn eased in and out so the
// swing changes gently. Obstacles above or below (a slab, a beam, a wall jumped over) are left to
// the planner and the controllers: turning an arm away from them would push it into the floor.

#include <vector>

#include "scene/scene.h"
#include "synthesis/frames/synth_frame.h"

namespace mocapnav::synthesis {

struct ArmClearanceParams {
    double margin_m = 0.01;  // the clearance an arm's capsules keep from a side obstacle
    double ease_s = 0.3;     // how long a turn takes to come and go
};

struct ArmClearanceReport {
    int frames_turned = 0;        // frames where an arm's shoulder was turned
    double largest_turn_rad = 0;  // the largest turn of a shoulder
};

// Turns the shoulders of `frames` so that no arm capsule (BodyCapsules) comes within the margin
// of an obstacle's side.
ArmClearanceReport KeepArmsClear(const CharacterRig& rig, const scene::Scene& scene,
                                 std::vector<SynthFrame>& frames, double fps,
                                 const ArmClearanceParams& params = {});

}  // namespace mocapnav::synthesis
