#pragma once
// The arms kept out of the body's own legs and trunk. Retargeted onto a character of other
// proportions, a crouch's arms can hang inside its thighs where the captured subject's were
// clear. Measured on the body
// that is drawn (body/body_pieces.h), where an arm comes within a margin of a part it does not
// join, its shoulder turns it out, the turn eased in and out as for obstacles.

#include <vector>

#include "synthesis/frames/synth_frame.h"

namespace mocapnav::synthesis {

struct SelfClearanceReport {
    int frames_turned = 0;        // frames where an arm's shoulder was turned
    double largest_turn_rad = 0;  // the largest turn of a shoulder
};

SelfClearanceReport KeepArmsOffTheBody(const CharacterRig& rig, std::vector<SynthFrame>& frames,
                                       double fps, double margin_m = 0.005);

}  // namespace mocapnav::synthesis
