#pragma once
// The body as pieces: round cones (a sphere where both ends meet) around the bones of any
// humanoid skeleton mocapnav maps, sized by body part and scaled with the leg. Their smooth
// union is the body's surface (body_mesh.h); each piece is carried by one joint, which moves
// it rigidly, so posed pieces also measure how deep one part goes into another.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "mocap/body_parts.h"
#include "mocap/clip.h"
#include "mocap/forward_kinematics.h"
#include "mocap/skeleton.h"

namespace mocapnav::body {

enum class Region { kTorso, kHead, kUpperArm, kForearm, kHand, kThigh, kShin, kFoot };
enum class Side { kCentre, kLeft, kRight };
std::string RegionName(Region region);

struct BodyPiece {
    Eigen::Vector3d a, b;  // end centres in the bind pose (scene metres)
    double radius_a = 0, radius_b = 0;
    int joint = 0;         // the joint that carries it
    int from = 0, to = 0;  // the joints at its ends (equal for the head)
    Region region = Region::kTorso;
    Side side = Side::kCentre;
    bool is_limb() const { return region != Region::kTorso && region != Region::kHead; }
};

struct BodyPlan {
    std::vector<BodyPiece> pieces;
    mocap::JointTransforms bind;  // every joint's transform in the bind pose
    std::vector<int> parents;     // the skeleton's, -1 for the root
    double scale = 1;             // leg length / 0.85 m
};

// The pieces of a skeleton in a bind pose (its rest pose when that stands, as ComputeBindPose
// decides). Throws core::InputError when the map lacks a part the body needs.
// `standing` (optional, per joint): how high each joint stands above the floor when it is
// on it (StandingHeights); the feet are made no thicker, so their soles meet the floor.
BodyPlan PlanBody(const mocap::Skeleton& skeleton, const mocap::BodyPartMap& parts,
                  const mocap::JointTransforms& bind, const std::vector<double>& standing = {});

// Per joint, the lowest height (m) it reaches over the clip's frames.
std::vector<double> StandingHeights(const mocap::Clip& clip);

// The bind pose: the rest pose (every rotation zero) when its head is over its feet, else the
// first frame of `first_row` (rigs whose rest pose lies down or sits).
mocap::JointTransforms ComputeBindPose(const mocap::Skeleton& skeleton,
                                       const mocap::BodyPartMap& parts,
                                       const Eigen::Affine3d& scene_from_file,
                                       const double* first_row);

// Bones between joints a and b of a skeleton given by its parents (through their common
// ancestor).
int BoneDistance(const std::vector<int>& parents, int a, int b);

// Signed distance (m) from p to a round cone (negative inside).
double RoundConeDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b, double ra, double rb);

}  // namespace mocapnav::body
