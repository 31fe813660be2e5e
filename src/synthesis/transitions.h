#pragma once
// Transitions between the pieces of a synthesized motion. The paper interpolates between
// consecutive segments (a crossfade); inertialization (Bollo 2016) instead keeps the new
// piece's motion and decays the pose and velocity offset at the switch to zero, so nothing
// pops and no pose is held. Both are here so that they can be measured against each other.

#include <string_view>
#include <vector>

#include "synthesis/controllers.h"

namespace mocapnav::synthesis {

enum class TransitionMode { kCut, kCrossfade, kInertialization };
std::string_view TransitionModeName(TransitionMode mode);
bool ParseTransitionMode(std::string_view name, TransitionMode& mode);

// Smooths the switches at `boundaries` (the first frame of each new piece) over `blend_s`.
// The root's horizontal position is left alone: it follows the path in every piece.
void ApplyTransitions(std::vector<SynthFrame>& frames, const std::vector<int>& boundaries,
                      TransitionMode mode, double blend_s, double fps);

// The largest change of any joint's angular speed (rad/s) from the frame pair before a
// boundary to the pair across it.
double LargestAngularSpeedJump(const std::vector<SynthFrame>& frames,
                               const std::vector<int>& boundaries, double fps);

}  // namespace mocapnav::synthesis
