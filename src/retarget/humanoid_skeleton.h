#pragma once
// A mapped humanoid skeleton, either side of a retargeting: the one motion is retargeted onto
// (`--skeleton FILE.bvh`: any BVH whose rest pose stands upright, T-pose or A-pose, with +Y or
// +Z up; its motion, if any, is ignored) or a clip's own.

#include <filesystem>
#include <memory>
#include <string>

#include "mocap/body_parts.h"
#include "mocap/clip.h"
#include "mocap/skeleton.h"

namespace mocapnav::retarget {

struct HumanoidSkeleton {
    std::string source;  // the file, for messages and reports
    std::shared_ptr<const mocap::Skeleton> skeleton;
    mocap::BodyPartMap parts;
    double unit_to_m = 1;  // metres per file unit
    int up_axis = 1;       // 1: +Y up, 2: +Z up
    std::string ToString() const;
};

// Reads and maps a skeleton file. The unit is `unit_to_m` when > 0, else guessed from the rest
// pose's leg length; `joint_map` (may be empty) overrides body parts as for `clip info`.
// Throws core::InputError naming the file: unreadable, unmappable, lying down or upside down,
// or a root without position channels.
HumanoidSkeleton LoadHumanoidSkeleton(const std::filesystem::path& bvh, double unit_to_m = 0,
                                      const std::filesystem::path& joint_map = {});

// 1 (+Y) or 2 (+Z): the axis a mapped skeleton's rest pose stands along; 0 for any other.
int RestUpAxis(const mocap::Skeleton& skeleton, const mocap::BodyPartMap& parts);

// A clip's skeleton, mapped by MapBodyParts (its first frame serving bone-axis rigs).
HumanoidSkeleton SkeletonOfClip(const mocap::Clip& clip, const std::string& source);

}  // namespace mocapnav::retarget
