#pragma once
// The toe tips kept out of the floor. Captured toes roll under the floor at toe-off, where the
// clips' floors are not the character's, and the ball of the foot with them: a body drawn
// round them would stand in the floor. Where the ball goes under 12 mm (the body's thinnest sole,
// with room for its mesh's error), the ankle bends it up; where a tip goes under, its toe joint
// bends it up to the floor; each bend eased in and out over a few frames. The ankle stays where it
// is, so the plants and the skating measures barely change.

#include <vector>

#include "synthesis/frames/synth_frame.h"

namespace mocapnav::synthesis {

// Bends the feet of `frames` so no ball or toe tip is under the floor; returns the frames bent.
int LiftToeTips(const CharacterRig& rig, std::vector<SynthFrame>& frames, int ease_frames = 6);

}  // namespace mocapnav::synthesis
