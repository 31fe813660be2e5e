// mocapnav render SCENE.yaml --motion motion.bvh -o OUTDIR: ray-traced frames, video, strobe.

#include <unistd.h>

#include <cstdio>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/render_options.h"
#include "core/atomic_file.h"
#include "mocap/bvh.h"
#include "scenario/motion_output.h"
#include "scenario/render_scenario.h"
#include "scene/scene.h"

namespace mocapnav::app {
namespace {

struct RenderCommandOptions {
    std::string scene, motion, output = "render_out", skeleton;
    bool video = false;
    int strobe = 0;
    double unit_to_m = 0;
    RenderCli render;
};

void RunRender(const RenderCommandOptions& o) {
    const scene::Scene scene = scene::LoadScene(o.scene);
    const scenario::RenderOptions options = o.render.Resolve(o.video, o.strobe);
    scenario::RenderInputs inputs = scenario::LoadRenderInputs(o.motion, o.unit_to_m);
    if (!o.skeleton.empty()) {
        // The motion on the user's skeleton: written, then drawn.
        nlohmann::json check;
        inputs.motion = scenario::RetargetMotion(inputs.motion, o.skeleton, &check);
        std::filesystem::create_directories(o.output);
        mocap::WriteBvhFile(std::filesystem::path(o.output) / "motion.bvh",
                            inputs.motion.ToDocument());
        core::WriteFileAtomic(std::filesystem::path(o.output) / "retarget.json",
                              check.dump(2) + "\n");
    }
    const bool tty = isatty(fileno(stderr));
    const auto report =
        scenario::RenderScenario(scene, inputs, options, o.output, [&](int done, int total) {
            if (tty) std::fprintf(stderr, "\rrender: %d of %d", done, total);
        });
    if (tty) std::fprintf(stderr, "\n");
    core::WriteFileAtomic(std::filesystem::path(o.output) / "render.json",
                          report.ToJson().dump(2) + "\n");
    std::printf(
        "%s: %d frames in %.1f s (%.0f ms a frame rendering, %.2f ms updating the character, "
        "%.1f Mrays/s)%s%s\n  outputs in %s\n",
        scene.name.c_str(), report.frames, report.wall_s,
        1e3 * report.render_s / std::max(1, report.frames),
        1e3 * report.update_s / std::max(1, report.frames),
        report.rays.seconds > 0 ? 1e-6 * report.rays.rays_per_second() : 0.0,
        report.video.empty() ? "" : ", video.mp4", report.strobe.empty() ? "" : ", strobe.png",
        o.output.c_str());
}

}  // namespace

void AddRenderCommand(CLI::App& app) {
    static RenderCommandOptions o;
    auto* cmd = app.add_subcommand("render", "ray-trace a synthesized motion in its scene");
    cmd->add_option("scene", o.scene, "scene file")->required()->check(CLI::ExistingFile);
    cmd->add_option("--motion", o.motion, "motion.bvh written by 'mocapnav run'")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("-o,--output", o.output, "output folder");
    cmd->add_flag("--video", o.video, "also encode video.mp4 (H.264)");
    cmd->add_option("--strobe", o.strobe, "also draw strobe.png with this many poses");
    cmd->add_option("--unit-to-m", o.unit_to_m,
                    "metres per BVH length unit (default: from motion.json beside the BVH)");
    cmd->add_option("--skeleton", o.skeleton,
                    "retarget the motion onto this BVH file's humanoid skeleton (written as "
                    "motion.bvh) and render that")
        ->check(CLI::ExistingFile);
    AddRenderOptions(*cmd, o.render);
    cmd->callback([] { RunRender(o); });
}

}  // namespace mocapnav::app
