#pragma once
// Two-bone inverse kinematics: a chain of two bones (hip, knee, ankle or shoulder, elbow, wrist)
// turned so that its end reaches a target, the middle joint bending in the chain's plane. The
// feet's plants, the crawl's knees and hands and the arms' clearance all use it.

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "anim/pose.h"
#include "anim/rig.h"

namespace mocapnav::anim {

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

}  // namespace mocapnav::anim
