#pragma once
// Body parts found by a skeleton's structure, for any humanoid BVH whatever its joint names:
// the pelvis is where the legs and the spine part; the legs are the two long chains that leave
// it towards the floor; the spine-to-head chain rises to the highest End Site and the arms
// branch from its upper part (the "spine" part is that branching joint); hip, knee and ankle
// are the ends of a leg's two longest segments, the toe the joint after the ankle. Left and
// right come from the rest pose (the side of each hip relative to the facing direction the
// toes give); names confirm or break ties (joint_names.h). Up is whichever axis the rest pose
// stands along, so Z-up files map too.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mocap/body_parts.h"
#include "mocap/skeleton.h"

namespace mocapnav::mocap {

// The mapping, or nullopt with `why` saying what could not be found. Rigs whose offsets are
// along each bone's own axes (Maya joint orients, as Bandai Namco's) do not stand in their
// zero-rotation rest pose: then `pose` (every joint's position in a motion frame, file units,
// e.g. frame 0) is used instead, when given.
std::optional<BodyPartMap> MapByStructure(const Skeleton& skeleton, std::string* why,
                                          const std::vector<Eigen::Vector3d>* pose = nullptr);

// Every joint's rest position (all rotations zero), file units and axes.
std::vector<Eigen::Vector3d> RestPositions(const Skeleton& skeleton);

// What the rest pose says about the body, in file units and axes.
struct RestGeometry {
    Eigen::Vector3d up = Eigen::Vector3d::UnitY();
    double leg_length = 0;  // hip to knee to ankle, the mean of both legs
    double stature = 0;     // lowest foot or toe point to the head (top, when known)
};
RestGeometry MeasureRestPose(const Skeleton& skeleton, const BodyPartMap& map);

// Metres per file unit from the rest pose's leg length: the unit among metres, decimetres
// (MakeHuman's), centimetres, millimetres, inches and CMU's (0.056444 m) that gives an adult leg
// (0.85 m hip to ankle).
double GuessUnitFromSkeleton(const Skeleton& skeleton, const BodyPartMap& map);

}  // namespace mocapnav::mocap
