#pragma once
// Transitions between the pieces of a synthesized motion. The paper interpolates between
// consecutive segments (a crossfade); inertialization (Bollo 2016) instead keeps the new
// piece's motion and decays the pose and velocity offset at the switch to zero, so nothing
// pops and no pose is held. Both are here so that they can be measured against each other.

#include <string_view>
#include <vector>

#include "synthesis/frames/synth_frame.h"

namespace mocapnav::synthesis {

enum class TransitionMode { kCut, kCrossfade, kInertialization };
std::string_view TransitionModeName(TransitionMode mode);
bool ParseTransitionMode(std::string_view name, TransitionMode& mode);

// Smooths the switches at `boundaries` (the first frame of each new piece) over `blend_s`.
// Inertialization carries the root's ground velocity across the switch and lets it decay to
// the new piece's, except at the boundaries in `on_path` (a jump whose take-off must stay
// before its obstacle: a walk's speed carried into the slower run-up put the take-off foot
// in the wall); the crossfade leaves the root's horizontal position on the path.
void ApplyTransitions(std::vector<SynthFrame>& frames, const std::vector<int>& boundaries,
                      TransitionMode mode, double blend_s, double fps,
                      const std::vector<int>& on_path = {});

// Smooths what a later pass (the feet's IK) changed in the motion near each boundary. The
// transitions leave the motion's angular speed continuous at a switch; the IK's correction
// there can still jump (a plant taken or let go as the new piece starts). Each joint's
// correction, from `before` to `frames`, is averaged over a Gaussian of 1.5 frames, blended in
// over `window` frames each side of the switch and out again, so the motion keeps the IK's
// effect with no kink at the boundary.
void SmoothCorrectionsAtBoundaries(const std::vector<Pose>& before, std::vector<SynthFrame>& frames,
                                   const std::vector<int>& boundaries, int window);

// The largest change of any joint's angular speed (rad/s) from the frame pair before a
// boundary to the pair across it.
double LargestAngularSpeedJump(const std::vector<SynthFrame>& frames,
                               const std::vector<int>& boundaries, double fps);

}  // namespace mocapnav::synthesis
