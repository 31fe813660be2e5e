#pragma once
// Motion carried from one humanoid skeleton onto another. Each joint of the target is matched
// to a joint of the source through the body parts and chains (body_chains.h): the pelvis, the
// spine by its length between pelvis, chest and head, the legs part for part, the arms by
// clavicle, shoulder, elbow and wrist. A matched joint takes its source joint's world rotation
// times a rest-pose correction: the rotation that takes the target's rest bone frame (its
// direction to the next matched joint, and the body's left or forward) onto the source's, so
// a T-pose drives an A-pose and a rig facing +X one facing +Z. Other joints (fingers, face,
// roll joints) keep their rest pose relative to their parent. The pelvis goes where the
// source's goes, scaled by the ratio of leg lengths, and each ankle is put by the synthesis'
// two-bone leg IK where the source's (scaled) is, its height corrected by the difference in
// rest ankle heights so soles stay on the floor.

#include <vector>

#include "anim/pose.h"
#include "anim/rig.h"
#include "mocap/clip.h"
#include "retarget/body_chains.h"
#include "retarget/humanoid_skeleton.h"

namespace mocapnav::retarget {

class Retargeter {
  public:
    Retargeter(const HumanoidSkeleton& source, const HumanoidSkeleton& target);

    // One frame: the target's pose for the source's (both in their own file frames).
    void RetargetPose(const anim::Pose& source, anim::Pose& target) const;
    // A whole clip of the source skeleton onto the target (its unit, up axis and frame rate).
    mocap::Clip Retarget(const mocap::Clip& source) const;

    // The source joint each target joint follows, or -1 (rest pose relative to its parent).
    const std::vector<int>& source_joint() const { return source_joint_; }
    // Target length per source length, scene metres (the leg-length ratio).
    double scale() const { return scale_; }
    // Where the source's ankle at `source_ankle` (scene metres) puts the target's.
    Eigen::Vector3d TargetAnkle(const Eigen::Vector3d& source_ankle) const;
    const HumanoidSkeleton& target() const { return target_; }

  private:
    HumanoidSkeleton source_, target_;
    anim::CharacterRig target_rig_;              // for the leg IK
    Eigen::Matrix3d source_axes_, target_axes_;  // file axes -> scene axes
    std::vector<int> source_joint_;
    std::vector<Eigen::Quaterniond> correction_;  // per target joint, source file -> target file
    Eigen::Quaterniond target_from_source_;       // file axes
    double scale_ = 1;
    double ankle_lift_m_ = 0;  // target rest ankle height - scaled source rest ankle height
};

}  // namespace mocapnav::retarget
