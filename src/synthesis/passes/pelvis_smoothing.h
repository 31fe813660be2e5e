#pragma once
// The source clips' own pelvis jolts, smoothed out of the assembled motion. A captured crouch
// drops the hips onto the knees in a frame or two: real, but read on screen as a pop, and over
// the step the motion is held to. Flights keep their take-off and landing impacts (PelvisSteps
// leaves them out).

#include <vector>

#include "synthesis/frames/synth_frame.h"

namespace mocapnav::synthesis {

// The largest one-frame step of the root (pelvis): over frames t, how far the root's motion
// from t to t+1 departs from the mean of the motions before and after it,
// |v_t - (v_{t-1} + v_{t+1}) / 2| with v_t = p_{t+1} - p_t. A smooth motion, however fast it
// accelerates, scores only its jerk (well under the 5 mm target); a pose that jumps in one
// frame, as where a gait cycle wraps onto a pose it does not match, scores the jump. Frames
// within 2 of a flight (no foot planted) are left out: take-off and landing are impacts.
struct PelvisStepResult {
    double max_m = 0;
    int frame = -1;  // t+1, the first frame after the step
};
PelvisStepResult PelvisStep(const CharacterRig& rig, const std::vector<SynthFrame>& frames);
// The step scored at each frame t+1 (0 within 2 frames of a flight), in metres for a root in
// file units of `unit_to_m` metres.
std::vector<double> PelvisSteps(const std::vector<SynthFrame>& frames, double unit_to_m);

// Averages the root's position over a Gaussian of one frame around each frame whose step
// (PelvisSteps) is over `max_step_m`, and repeats until none is (at most `max_passes`).
// Returns how many frames were changed. The feet's IK runs after it, so the few millimetres
// the root moves do not reach the plants.
int SmoothPelvisJolts(std::vector<SynthFrame>& frames, double unit_to_m, double max_step_m,
                      int max_passes = 12);

}  // namespace mocapnav::synthesis
