#pragma once
// The source clips' own pelvis jolts, smoothed out of the assembled motion. A captured crouch
// drops the hips onto the knees in a frame or two (ACCAD's walk to crouch scores an 8.5 mm
// step at 30 fps, its crouch to lie 7.3 mm): real, but read on screen as a pop, and over the
// 5 mm the motion is held to. Flights keep their take-off and landing impacts (PelvisSteps
// leaves them out).

#include <vector>

#include "synthesis/controllers.h"

namespace mocapnav::synthesis {

// Averages the root's position over a Gaussian of one frame around each frame whose step
// (PelvisSteps) is over `max_step_m`, and repeats until none is (at most `max_passes`).
// Returns how many frames were changed. The feet's IK runs after it, so the few millimetres
// the root moves do not reach the plants.
int SmoothPelvisJolts(std::vector<SynthFrame>& frames, double unit_to_m, double max_step_m,
                      int max_passes = 12);

}  // namespace mocapnav::synthesis
