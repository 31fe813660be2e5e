#pragma once
// Foot contacts kept after blending, by two-bone IK on the leg (hip-knee-ankle): during a
// contact the heel stays where the foot was flat while it is down, then the toe stays there
// and the foot rolls about it. The foot keeps its animated orientation (holding it and then
// letting go would turn the ankle in one frame); the correction fades in and out.

#include <array>
#include <vector>

#include "synthesis/controllers.h"
#include "synthesis/rig.h"

namespace mocapnav::synthesis {

// Moves the leg of `side` so its ankle reaches `target` (file frame) and the foot has the world
// orientation `foot_world` (its current one when null); `weight` in [0, 1] blends the solution
// with the original pose. Targets beyond (1 - softness) of the leg's reach are approached
// softly (the knee never pops straight), and out-of-reach ones as far as the leg goes.
void SolveLegIk(const CharacterRig& rig, Pose& pose, int side, const Eigen::Vector3d& target,
                double weight, const Eigen::Quaterniond* foot_world = nullptr,
                double softness = 0.03);

// The same for any chain of two bones: `chain` = {root, middle, end} (hip, knee, ankle or
// shoulder, elbow, wrist); `end_world` is the end joint's world orientation to take. The middle
// joint bends on the side it bends to in `pose`, or, given `bend_toward`, on that side of the
// root-to-end line (a knee bent past straight is bent forward).
void SolveTwoBoneIk(const mocap::Skeleton& skeleton, Pose& pose, const std::array<int, 3>& chain,
                    const Eigen::Vector3d& target, double weight,
                    const Eigen::Quaterniond* end_world = nullptr, double softness = 0.03,
                    const Eigen::Vector3d* bend_toward = nullptr);

// Plants every contact phase (contact weight above 0.5) of both feet: the heel where the foot
// is flat, then the toe while the foot rolls. Between plants a step's swing carries the
// correction from one plant into the next, and a foot comes down on its spot instead of gliding
// into it. Swinging feet that would scuff the floor (ankle or toe within 2.5 cm of its planted
// height) are lifted. `fade_frames`: how fast a flight lets go of a correction.
void PlantFeet(const CharacterRig& rig, std::vector<SynthFrame>& frames, double fps,
               int fade_frames = 4);

}  // namespace mocapnav::synthesis
