#pragma once
// What a retargeted motion must keep, checked by forward kinematics of both clips in scene
// metres: the feet where the source's are (scaled) while they are planted, and the knees
// bending forwards wherever the source's do.

#include <nlohmann/json.hpp>

#include "mocap/clip.h"
#include "retarget/retargeter.h"

namespace mocapnav::retarget {

struct RetargetCheck {
    int frames = 0;
    int contact_frames = 0;           // frames with a source foot planted (per foot, summed)
    double foot_error_contact_m = 0;  // largest ankle distance from the scaled source's, planted
    double foot_error_max_m = 0;      // the same over every frame
    int flipped_knee_frames = 0;      // target knee bent backwards where the source's is not
    nlohmann::json ToJson() const;
};

// `target` is `retargeter.Retarget(source)`.
RetargetCheck CheckRetarget(const Retargeter& retargeter, const HumanoidSkeleton& source_skeleton,
                            const mocap::Clip& source, const mocap::Clip& target);

}  // namespace mocapnav::retarget
