#pragma once
// The body as capsules around its bones: what the clearance passes keep out of obstacles,
// the audit measures, and the mannequin draws.

#include <vector>

#include "anim/rig.h"

namespace mocapnav::anim {

// The body as capsules around its bones, for penetration checks and rendering.
struct BodyCapsule {
    int from = 0, to = 0;  // joints (a sphere when equal)
    double radius_m = 0.05;
};
std::vector<BodyCapsule> BodyCapsules(const CharacterRig& rig);

}  // namespace mocapnav::anim
