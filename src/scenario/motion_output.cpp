#include "scenario/motion_output.h"

#include "core/atomic_file.h"
#include "mocap/bvh.h"
#include "retarget/retargeter.h"

namespace mocapnav::scenario {

mocap::Clip RetargetMotion(const mocap::Clip& motion, const std::filesystem::path& skeleton_bvh,
                           nlohmann::json* check) {
    const retarget::HumanoidSkeleton source = retarget::SkeletonOfClip(motion, motion.name);
    const retarget::HumanoidSkeleton target = retarget::LoadHumanoidSkeleton(skeleton_bvh);
    const retarget::Retargeter r(source, target);
    mocap::Clip out = r.Retarget(motion);
    if (check) {
        *check = retarget::CheckRetarget(r, source, motion, out).ToJson();
        (*check)["skeleton"] = skeleton_bvh.string();
        (*check)["skeleton_mapping"] = target.parts.dialect;
        (*check)["scale"] = r.scale();
    }
    return out;
}

mocap::Clip WriteMotion(mocap::Clip motion, const std::filesystem::path& skeleton_bvh,
                        nlohmann::json motion_json, const std::filesystem::path& dir,
                        nlohmann::json* check_out) {
    if (!skeleton_bvh.empty()) {
        nlohmann::json check;
        mocap::Clip retargeted = RetargetMotion(motion, skeleton_bvh, &check);
        mocap::WriteBvhFile(dir / "motion_character.bvh", motion.ToDocument());
        motion_json["retarget"] = check;
        motion_json["character_bvh_unit_to_m"] = motion.unit_to_m;
        if (check_out) *check_out = check;
        motion = std::move(retargeted);
    }
    mocap::WriteBvhFile(dir / "motion.bvh", motion.ToDocument());
    motion_json["bvh_unit_to_m"] = motion.unit_to_m;  // BVH has no unit field
    motion_json["bvh_up_axis"] = motion.up_axis == 2 ? "z" : "y";
    core::WriteFileAtomic(dir / "motion.json", motion_json.dump(2) + "\n");
    return motion;
}

}  // namespace mocapnav::scenario
