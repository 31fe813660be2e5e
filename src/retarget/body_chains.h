#pragma once
// The chains of a humanoid skeleton that retargeting matches joint for joint: the spine from
// the pelvis to the head, both legs (the body parts) and both arms. Arms are the two longest
// branches of the spine above the pelvis, one on each side; along an arm the shoulder, elbow
// and wrist end its two longest consecutive segments (roll joints of no length merged), the
// clavicle is the joint before the shoulder.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mocap/body_parts.h"
#include "mocap/skeleton.h"

namespace mocapnav::retarget {

struct ArmChain {
    int clavicle = -1, shoulder = -1, elbow = -1, wrist = -1;
    int hand_end = -1;  // the next joint after the wrist (the hand's direction), or -1
    bool found() const { return wrist >= 0; }
};

struct BodyChains {
    std::vector<int> spine;       // pelvis ... head, parents first
    int chest = 0;                // index in `spine` of the spine body part
    std::array<ArmChain, 2> arm;  // left, right (unfound when the skeleton has no arms)
    // Rest-pose body axes in scene axes (Z up): left (from the right hip to the left) and
    // forward (left x up).
    Eigen::Vector3d left = Eigen::Vector3d::UnitX(), forward = -Eigen::Vector3d::UnitY();
};

// The chains of a mapped skeleton; `scene_from_file` rotates its file axes into the scene's.
// Throws core::InputError naming `source` when the head is not above the pelvis in the tree.
BodyChains FindBodyChains(const mocap::Skeleton& skeleton, const mocap::BodyPartMap& parts,
                          const Eigen::Matrix3d& scene_from_file, const std::string& source);

}  // namespace mocapnav::retarget
