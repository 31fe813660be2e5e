#pragma once
// Foot contacts kept after blending, by two-bone IK on the leg (hip-knee-ankle): during a
// contact the heel stays where the foot was flat while it is down, then the toe stays there
// and the foot rolls about it. The foot keeps its animated orientation (holding it and then
// letting go would turn the ankle in one frame); the correction fades in and out.

#include <array>
#include <vector>

#include "synthesis/frames/synth_frame.h"

namespace mocapnav::synthesis {

// Plants every contact phase (contact weight above 0.5) of both feet: the heel where the foot
// is flat, then the toe while the foot rolls. Between plants a step's swing carries the
// correction from one plant into the next, and a foot comes down on its spot instead of gliding
// into it. Swinging feet that would scuff the floor (ankle or toe within 2.5 cm of its planted
// height) are lifted. `fade_frames`: how fast a flight lets go of a correction.
void PlantFeet(const CharacterRig& rig, std::vector<SynthFrame>& frames, double fps,
               int fade_frames = 4);

}  // namespace mocapnav::synthesis
