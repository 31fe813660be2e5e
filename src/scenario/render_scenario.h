#pragma once
// Step 5 of a scenario: the synthesized motion rendered in its scene. The inputs come either
// straight from the earlier steps or from their files (motion.bvh, motion.json, path.csv,
// plan.json, roadmap.vtp), so 'mocapnav render' redraws any run's output.

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mocap/clip.h"
#include "planner/box_model.h"
#include "planner/path_postprocess.h"
#include "render/scene_world.h"
#include "render/sequence.h"
#include "scene/scene.h"

namespace mocapnav::scenario {

struct RenderInputs {
    mocap::Clip motion;                     // the character's motion (its unit set)
    std::vector<std::string> frame_labels;  // behaviour per motion frame
    std::vector<planner::PathSample> path;  // the planned path (may be empty)
    std::vector<std::string> path_labels;   // behaviour per path sample
    std::optional<std::array<planner::BoxParams, planner::kNumBoxes>> boxes;  // box extents
    std::vector<render::FloorPolyline> roadmap;
};

// Reads a run's outputs beside `motion_bvh`: motion.json (unit, segments), path.csv and
// plan.json (path, boxes) and roadmap.vtp, each when present. Without motion.json the unit
// must be given (`unit_to_m` > 0); an explicit unit always wins.
RenderInputs LoadRenderInputs(const std::filesystem::path& motion_bvh, double unit_to_m = 0);

// Render settings: the command line over the scene file's `render` section over defaults.
struct RenderOptions {
    std::optional<std::string> camera;
    std::optional<std::array<int, 2>> size;
    std::optional<int> spp;
    int first = 0, last = -1;
    int frame_step = 1;     // every N-th frame (a video then plays at fps / N)
    bool variance = false;  // frames/variance/*.exr for compare's noise-aware mode
    bool denoise = false;   // edge-aware denoising of the frames (not with variance)
    bool frames = true, video = true;
    std::string format = "png";
    int strobe = 8;
    bool contact_sheets = true;         // transitions/*.png: 8 frames around every transition
    std::vector<std::string> overlays;  // timeline, name, label (all, none) on frames and videos
    bool roadmap = false, boxes = false;
    std::string color = "behaviour";  // or "side"
    double sun_angle_deg = 1.5;       // angular radius of the sun: soft shadows, 0 hard ones
    std::optional<std::uint64_t> seed;
    std::string embree_isa;  // sse4.2, avx, avx2, avx512, auto; empty: MOCAPNAV_EMBREE_ISA
    std::string render_mode = "cached";  // or "full" (render::RenderMode)
    std::string body = "skinned";        // or "capsules" (the mannequin)
    std::string cutaway;  // auto, on or off; empty: auto for the demo camera, else off
};

// Parses "A:B" (either side may be empty) into first/last frames; throws InputError.
void ParseFrameRange(const std::string& text, int& first, int& last);
// Parses "WxH"; throws InputError.
std::array<int, 2> ParseImageSize(const std::string& text);

// The sequence settings of `scene`'s render section with `options` over them; throws
// InputError for bad ones.
render::SequenceSettings SequenceSettingsFor(const scene::Scene& scene,
                                             const RenderOptions& options);
// The process's Embree device for `isa`, made on first use (a device is thread-safe, and each
// one costs a start-up).
std::shared_ptr<const render::EmbreeDevice> SharedDevice(render::EmbreeIsa isa);

// Renders into `dir`: frames/, video.mp4, strobe.png and a contact sheet per transition
// (where the behaviour label changes) in transitions/. Throws InputError for bad settings.
render::SequenceReport RenderScenario(const scene::Scene& scene, const RenderInputs& inputs,
                                      const RenderOptions& options,
                                      const std::filesystem::path& dir,
                                      const render::ProgressFn& progress = {});

}  // namespace mocapnav::scenario
