#pragma once
// Turning an arm away from what it comes too close to, shared by the passes that keep the arms
// out of the obstacles (arm_clearance.h) and out of the body's own legs and trunk
// (self_clearance.h): per frame the shoulder turn that takes the arm to a margin, eased in and
// out so the swing changes gently.

#include <functional>
#include <vector>

#include "anim/body_capsules.h"
#include "synthesis/frames/synth_frame.h"

namespace mocapnav::synthesis {

// An arm: its shoulder and the capsules that move when the shoulder turns.
struct Arm {
    int shoulder = 0;
    std::vector<BodyCapsule> capsules;
};

// Each arm, and first its clavicle where the rig has one (the upper arm's parent, with no
// other child): the clavicle turns only for its own capsule.
std::vector<Arm> ArmsOf(const CharacterRig& rig);

// Where an arm comes closest to what it must keep clear of: the point on the arm's axis (file
// frame), its clearance (m, negative inside) and the direction away (scene frame). `side` is
// false when nothing is near or no turn of the shoulder can help.
struct Approach {
    bool side = false;
    double clearance_m = 1e300;
    Eigen::Vector3d point = Eigen::Vector3d::Zero(), away = Eigen::Vector3d::Zero();
};
// The approach of one arm in a pose, given its joints' positions (file frame).
using ClosestFn = std::function<Approach(const Eigen::Matrix3Xd& joints)>;

// The turns each frame needs to bring the arm to `margin`, eased over `ease` frames, applied
// in up to two passes. Returns the frames turned; `largest` keeps the largest turn.
int TurnArmsAway(const CharacterRig& rig, const Arm& arm, const ClosestFn& closest,
                 std::vector<SynthFrame>& frames, int ease, double margin, double& largest);

}  // namespace mocapnav::synthesis
