// mocapnav clip retarget IN.bvh --skeleton TARGET.bvh -o OUT.bvh: any humanoid clip onto
// another humanoid skeleton, with the forward-kinematics checks of the result.

#include <cstdio>

#include <fmt/format.h>

#include "app/commands.h"
#include "mocap/bvh.h"
#include "mocap/clip_library.h"
#include "retarget/retarget_check.h"
#include "retarget/retargeter.h"

namespace mocapnav::app {
namespace {

struct RetargetOptions {
    std::string input, skeleton, output, joint_map;
    double unit_to_m = 0, skeleton_unit_to_m = 0;
    bool json = false;
};

void RunRetarget(const RetargetOptions& o) {
    mocap::Clip clip = mocap::LoadClipAnywhere(o.input, o.unit_to_m);
    retarget::HumanoidSkeleton source = retarget::SkeletonOfClip(clip, o.input);
    if (retarget::RestUpAxis(*clip.skeleton, source.parts) == 2) clip.up_axis = source.up_axis = 2;
    const retarget::HumanoidSkeleton target =
        retarget::LoadHumanoidSkeleton(o.skeleton, o.skeleton_unit_to_m, o.joint_map);
    const retarget::Retargeter r(source, target);
    const mocap::Clip out = r.Retarget(clip);
    mocap::BvhDocument doc = out.ToDocument();
    doc.source = o.output;
    mocap::WriteBvhFile(o.output, doc);
    const retarget::RetargetCheck check = retarget::CheckRetarget(r, source, clip, out);
    nlohmann::json j = check.ToJson();
    j["output"] = o.output;
    j["skeleton"] = target.ToString();
    j["scale"] = r.scale();
    if (o.json) {
        std::printf("%s\n", j.dump(2).c_str());
        return;
    }
    std::printf(
        "%s -> %s on %s\n  %d frames, root motion scaled by %.3f; planted feet within "
        "%.1f mm of the source's (%d foot-frames), %.1f mm at most anywhere; %d frames "
        "with a knee bent backwards\n",
        o.input.c_str(), o.output.c_str(), target.ToString().c_str(), check.frames, r.scale(),
        1e3 * check.foot_error_contact_m, check.contact_frames, 1e3 * check.foot_error_max_m,
        check.flipped_knee_frames);
}

}  // namespace

void AddClipRetargetCommand(CLI::App& clip) {
    static RetargetOptions o;
    auto* cmd = clip.add_subcommand("retarget", "a humanoid clip onto another humanoid skeleton");
    cmd->add_option("input", o.input, "BVH clip")->required()->check(CLI::ExistingFile);
    cmd->add_option("--skeleton", o.skeleton, "BVH file of the skeleton to retarget onto")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("-o,--output", o.output, "BVH file to write")->required();
    cmd->add_option("--unit-to-m", o.unit_to_m, "metres per unit of the clip");
    cmd->add_option("--skeleton-unit-to-m", o.skeleton_unit_to_m,
                    "metres per unit of the skeleton (default: from its leg length)");
    cmd->add_option("--joint-map", o.joint_map,
                    "YAML {body part: joint name} overriding the skeleton's mapping")
        ->check(CLI::ExistingFile);
    cmd->add_flag("--json", o.json, "print the checks as JSON");
    cmd->callback([] { RunRetarget(o); });
}

}  // namespace mocapnav::app
