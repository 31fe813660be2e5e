#pragma once
// What every controller writes: frames of the character (a pose and how planted each foot is)
// and a report of the clips it used. The synthesis rooms speak the animation basics' vocabulary
// (Pose, CharacterRig, SolveTwoBoneIk, ...) unqualified.

#include <array>
#include <map>
#include <string>
#include <vector>

#include "anim/pose.h"
#include "anim/rig.h"

namespace mocapnav::synthesis {

using namespace mocapnav::anim;  // NOLINT(google-build-using-namespace): see above

struct SynthFrame {
    Pose pose;
    std::array<double, 2> contact{};  // how planted each foot should be, 0..1
};

// What a controller used, for motion.json.
struct ControllerReport {
    std::map<std::string, double> clips;  // clip (":mirrored" when mirrored) -> mean weight
    std::vector<std::string> notes;
};

}  // namespace mocapnav::synthesis
