#pragma once
// Whole-body poses of the character in its skeleton's file frame (BVH axes, +Y up, file
// units): the root's position and every joint's local rotation (the root's is its world
// rotation). Synthesis works in this frame so the result writes back as BVH directly.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mocap/clip.h"
#include "mocap/skeleton.h"

namespace mocapnav::anim {

struct Pose {
    Eigen::Vector3d root_position = Eigen::Vector3d::Zero();
    std::vector<Eigen::Quaterniond> rotations;  // one per joint (End Sites: identity)
};

// The pose of one frame row of a clip of this skeleton.
Pose PoseFromChannels(const mocap::Skeleton& skeleton, const double* row);
// Channel values for a pose: the root's position channels, and each joint's rotation as Euler
// angles in its own channel order. `previous` (may be null) is the row written before: of the
// two Euler solutions, the one closer to it is kept, so channels do not jump by 360 degrees.
void PoseToChannels(const mocap::Skeleton& skeleton, const Pose& pose, const double* previous,
                    double* row);

// World positions of every joint (3 x joints) in the file frame.
void PoseJointPositions(const mocap::Skeleton& skeleton, const Pose& pose, Eigen::Matrix3Xd& out);
// World rotations of every joint in the file frame.
void PoseJointRotations(const mocap::Skeleton& skeleton, const Pose& pose,
                        std::vector<Eigen::Quaterniond>& out);

// Linear in the root position, spherical in every rotation.
Pose Interpolate(const Pose& a, const Pose& b, double t);
// Weighted blend of poses: root positions averaged, rotations averaged as quaternions
// (signs aligned to the first, normalised sum). Weights need not sum to one.
Pose Blend(const std::vector<const Pose*>& poses, const std::vector<double>& weights);

// How far apart two poses are: the angles (rad) between their joints' local rotations, summed,
// plus 10 rad a metre of difference in root height (`unit_to_m` metres a file unit). The root's
// rotation counts whole: take the heading out first where it should not count.
double PoseDistance(const Pose& a, const Pose& b, double unit_to_m);

// The yaw (about +Y, radians) of a rotation's facing direction: where it takes +Z.
double FacingYaw(const Eigen::Quaterniond& q);
Eigen::Quaterniond YawRotation(double yaw);
// The yaw of a rotation's twist about +Y (swing-twist): `yaw` for YawRotation(yaw) times any
// rotation about a horizontal axis, so it stays defined where the facing direction points
// down (a body lying prone), where FacingYaw does not.
double TwistYaw(const Eigen::Quaterniond& q);

}  // namespace mocapnav::anim
