#pragma once
// The feet kept out of the sides of the obstacles they step next to. The planner keeps the box
// model clear and the jump controller puts the take-off and landing feet beyond the obstacle,
// but the passes after (transitions, pelvis smoothing, foot planting) move the feet: next to
// a wall, a blend from one step's phase into a jump's can swing a toe into it. Where a foot comes
// within a margin of an obstacle's side, its ankle is moved out across that side by leg IK, the
// move eased in and out. A foot over or under an obstacle (a wall jumped, a table crawled under) is
// left to the controllers.

#include <vector>

#include "scene/scene.h"
#include "synthesis/frames/synth_frame.h"

namespace mocapnav::synthesis {

struct FootClearanceReport {
    int frames_moved = 0;       // frames where a foot was moved out of an obstacle
    double largest_move_m = 0;  // the longest move of an ankle
};

// Moves the feet of `frames` so that no foot capsule (BodyCapsules) comes within `margin_m` of
// an obstacle's side; each move eased in and out over `ease_frames` either side. A planted foot
// that needs a move keeps it over its whole plant, where the need is the same from frame to
// frame.
FootClearanceReport KeepFeetClear(const CharacterRig& rig, const scene::Scene& scene,
                                  std::vector<SynthFrame>& frames, int ease_frames = 4,
                                  double margin_m = 0.005);

}  // namespace mocapnav::synthesis
