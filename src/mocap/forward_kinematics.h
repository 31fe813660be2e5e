#pragma once
// Forward kinematics: one loop over joints (parents first) per frame.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mocap/clip.h"
#include "mocap/skeleton.h"

namespace mocapnav::mocap {

// Rotation of joint j relative to its parent, from one frame row (file axes). Rotation
// channels apply in file order: "Zrotation Yrotation Xrotation" gives Rz * Ry * Rx.
Eigen::Matrix3d LocalRotation(const Skeleton& skeleton, const double* row, int j);
// Translation of joint j relative to its parent (file units): the position channels where
// present (they replace the OFFSET), the OFFSET otherwise.
Eigen::Vector3d LocalTranslation(const Skeleton& skeleton, const double* row, int j);

// Positions of every joint in every frame, in scene metres with Z up.
class JointPositions {
  public:
    JointPositions() = default;
    JointPositions(int frames, int joints)
        : frames_(frames), joints_(joints), xyz_(3, frames * joints) {}

    int num_frames() const { return frames_; }
    int num_joints() const { return joints_; }
    Eigen::Vector3d At(int frame, int joint) const { return xyz_.col(frame * joints_ + joint); }
    double Height(int frame, int joint) const { return xyz_(2, frame * joints_ + joint); }
    // The 3 x joints block of one frame.
    auto Frame(int frame) { return xyz_.middleCols(frame * joints_, joints_); }
    auto Frame(int frame) const { return xyz_.middleCols(frame * joints_, joints_); }

  private:
    int frames_ = 0;
    int joints_ = 0;
    Eigen::Matrix3Xd xyz_;
};

// World positions of all joints for one frame row; `out` is 3 x num_joints.
void ComputeFramePositions(const Skeleton& skeleton, const double* row,
                           const Eigen::Affine3d& scene_from_file,
                           Eigen::Ref<Eigen::Matrix3Xd> out);
// Every joint's world rotation (scene axes) and position (scene metres) in one frame: what
// skinning needs beyond the positions.
struct JointTransforms {
    std::vector<Eigen::Quaterniond> rotation;
    Eigen::Matrix3Xd position;
};
void ComputeFrameTransforms(const Skeleton& skeleton, const double* row,
                            const Eigen::Affine3d& scene_from_file, JointTransforms& out);
// World positions of all joints for all frames of a clip.
JointPositions ComputeJointPositions(const Clip& clip);

}  // namespace mocapnav::mocap
