#pragma once
// Humanoid BVH files in the conventions of other tools (joint names and hierarchies are facts
// about these formats; the bodies are the same generated one): for the structural mapping.

#include <string>
#include <vector>

namespace mocapnav::testing {

struct HumanoidConvention {
    std::string name;
    // Joint name per role ("pelvis", "spine0".."spine2", "neck", "head", "clavicle",
    // "upperarm", "forearm", "hand", "hip", "thigh", "shin", "foot", "toe"), with {S} for the
    // side ("Left"/"L"/"l"...) written as `left` and `right`; "" leaves the role out.
    std::vector<std::pair<std::string, std::string>> roles;
    std::string left, right;
    std::string floor_root;           // a root joint at the floor above the pelvis ("" none)
    bool thighs_under_spine = false;  // 3ds Max Biped: the thighs hang from the first spine joint
    bool leg_under_pelvis_child = false;  // iClone: Hip -> Pelvis -> thighs, Hip -> Waist -> spine
    bool twist_siblings = false;          // Unreal: twist joints beside the limb joints
    bool fingers = false;
    bool z_up = false;
    double unit_to_m = 0.01;  // file units
    double arm_down_deg = 0;  // 0: T-pose; 45: an A-pose (MakeHuman's)
    bool face = false;        // jaw and eye joints under the head
};

// The conventions the tests map.
std::vector<HumanoidConvention> HumanoidConventions();

// BVH text of the generated body in a convention (2 frames, zero rotations).
std::string HumanoidBvh(const HumanoidConvention& c);

// The joint name a convention gives a role on a side ('L', 'R' or 0).
std::string RoleName(const HumanoidConvention& c, const std::string& role, char side);

}  // namespace mocapnav::testing
