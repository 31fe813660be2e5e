#pragma once
// The motion a scenario writes: motion.bvh with motion.json (unit, up axis, segments), on the
// character, or retargeted onto a skeleton of the user's (`--skeleton FILE.bvh`), the
// character's own motion then kept beside it as motion_character.bvh.

#include <filesystem>

#include <nlohmann/json.hpp>

#include "mocap/clip.h"
#include "retarget/retarget_check.h"

namespace mocapnav::scenario {

// The motion retargeted onto the skeleton in `skeleton_bvh`, and the checks of it (JSON).
mocap::Clip RetargetMotion(const mocap::Clip& motion, const std::filesystem::path& skeleton_bvh,
                           nlohmann::json* check);

// Writes `dir`/motion.bvh from `motion` (the character's), or from its retargeting onto
// `skeleton_bvh` when that is not empty (then also motion_character.bvh), and motion.json
// (`motion_json` with the unit, up axis and, when retargeted, the skeleton and its checks).
// Returns the clip written as motion.bvh (what the render draws); `check` (may be null)
// receives the retargeting's checks.
mocap::Clip WriteMotion(mocap::Clip motion, const std::filesystem::path& skeleton_bvh,
                        nlohmann::json motion_json, const std::filesystem::path& dir,
                        nlohmann::json* check = nullptr);

}  // namespace mocapnav::scenario
