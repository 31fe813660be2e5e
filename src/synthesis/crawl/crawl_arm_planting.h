#pragma once
// The crawl's arms on the floor (PlantCrawlSupports): each wrist on its spot by two-bone IK,
// the hand turned up so the fingers lie on the floor, the elbow held where it rests (the
// shoulder girdle turned a little, the arm swung about the shoulder-to-wrist line), and no
// arm joint under the floor. Internal to the synthesis stage.

#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "synthesis/crawl/crawl_support_planting.h"
#include "synthesis/crawl/crawl_support_targets.h"

namespace mocapnav::synthesis {

// Moves a hand's rest spot out from under a shoulder too low for the arm to fold (PlanSupport's
// `place`); `p` the frames' joints, `radius` each joint's capsule radius (m).
PlaceRest RoomToFoldTheArm(const CharacterRig& rig, const SupportChain& chain,
                           const std::vector<Eigen::Matrix3Xd>& p,
                           const std::vector<double>& radius);

// The hand's world orientation over the frames: held through each rest, turned up so that the
// fingers lie on the floor, carried or eased between rests.
std::vector<Eigen::Quaterniond> PlanHandTurns(const CharacterRig& rig, const SupportChain& chain,
                                              const PointTargets& t,
                                              const std::vector<double>& radius,
                                              std::span<const SynthFrame> frames, int carry,
                                              int fade);

// How a resting elbow is held on its spot: the shoulder girdle (the clavicle, the shoulder's
// parent) turned, a world rotation vector, and then the arm swung about the shoulder-to-wrist
// line. With the wrist held the elbow can only be on a circle about that line, and the trunk
// carries the shoulder along (so the elbows slide, the more while down); the
// upper arm near upright, the girdle moves the shoulder the centimetre or two that puts the
// spot on the circle.
struct ElbowHold {
    Eigen::Vector3d girdle = Eigen::Vector3d::Zero();
    // From where the planted arm puts the elbow to where it goes (file units). Carried between
    // rests as an offset, not as a swing angle: the arm upright, a swing from one rest's angle
    // to the next would take the elbow round the wrist.
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    double clearance_m = 0;  // over the floor, sweeping along (SweepClearance)
    double swing = 0;        // out from under a low shoulder, begun early (PlanElbowHolds)
};

// How far over the floor a hand keeps at frame f as it sweeps along, while crawling only.
double WristClearance(const CharacterRig& rig, const std::vector<Eigen::Matrix3Xd>& p,
                      const PointTargets& t, const SupportChain& chain, size_t f, double fps,
                      double crawl_pelvis_m);

// The elbow's holds over the frames (`wrists`: the wrist's targets, `hand` its orientations).
std::vector<ElbowHold> PlanElbowHolds(const CharacterRig& rig, const SupportChain& chain,
                                      const PointTargets& wrists,
                                      const std::vector<Eigen::Quaterniond>& hand,
                                      const std::vector<double>& radius,
                                      const std::vector<Eigen::Matrix3Xd>& p,
                                      std::span<const SynthFrame> frames, double crawl_pelvis_m,
                                      double fps);

// Frame f's wrist on its spot (or where the clip had it, `before`), the hand turned to
// `hand_world`, the elbow held by `hold`, nothing under the floor.
void PlantWrist(const CharacterRig& rig, const SupportChain& chain, const PointTargets& t, size_t f,
                const std::vector<double>& radius, const Eigen::Matrix3Xd& before,
                const Eigen::Quaterniond& hand_world, const ElbowHold& hold, double clearance_m,
                Pose& pose);

}  // namespace mocapnav::synthesis
