#pragma once
// Rendering a whole motion: per frame, the character's shapes are updated in the world, the
// frame is rendered (parallel inside) and handed to a writer thread that saves the image and
// feeds the video encoder, so writing overlaps the next frame's rendering. Also the strobe
// picture: the character at evenly spaced instants along the path, in one frame.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mocap/forward_kinematics.h"
#include "render/camera.h"
#include "render/character_view.h"
#include "render/frame_annotations.h"
#include "render/mannequin.h"
#include "render/renderer.h"
#include "render/video.h"

namespace mocapnav::render {

// Draws the character at a frame into `out`: in the behaviour's colour when one is given
// (left limbs darker so the sides still read), else coloured by side.
using CharacterPoseFn =
    std::function<void(int frame, const std::optional<Rgb>& behaviour, DynamicShapes& out)>;

// The mannequin of capsules as a CharacterPoseFn over `joints` (both must outlive it).
CharacterPoseFn MannequinPose(const Mannequin& mannequin, const mocap::JointPositions& joints);

struct CharacterMotion {
    CharacterPoseFn pose;
    const mocap::JointPositions* joints = nullptr;  // scene metres
    double fps = 30;
    std::vector<std::string> frame_labels;  // behaviour per frame (empty: colour by side)
    // Extra moving shapes of a frame (the reduced model's boxes), or empty.
    std::function<void(int frame, DynamicShapes& out)> overlays;
    // Names over the characters of a frame (a crowd's), drawn with the name overlay; or empty.
    std::function<std::vector<NameTag>(int frame)> tags;
};

struct SequenceSettings {
    RenderSettings image;
    CameraKind camera = CameraKind::kSide;
    Framing framing;           // its trajectory is filled from the motion when empty
    int first = 0, last = -1;  // frames [first, last]; last < 0: to the end
    int step = 1;              // every step-th frame of them (the video plays at fps / step)
    bool variance = false;     // also frames/variance/*.exr: each pixel's standard error
    bool write_frames = true;
    std::string frame_format = "png";  // or "exr"
    bool video = false;
    VideoSettings video_settings;
    int strobe = 0;  // poses in the strobe picture, 0 for none
    bool color_by_behaviour = true;
    // Cut obstacles away where they hide the character; unset: auto for the demo camera, off
    // for the others (the side camera keeps the paper's view).
    std::optional<CutawayMode> cutaway;
    FrameAnnotations annotations;  // timeline bar, name, label on the frames and videos
};

struct SequenceReport {
    int frames = 0;
    double static_build_s = 0;
    double update_s = 0, update_max_s = 0;  // per-frame character updates, total and worst
    double render_s = 0, write_s = 0, encode_s = 0, wall_s = 0;
    RenderStats rays;              // summed over frames
    std::string embree_isa;        // the kernels that traced the rays ("avx2", ...)
    std::string render_mode;       // cached or full
    std::string render_mode_note;  // why full where cached was asked for, else ""
    std::size_t cache_texels = 0;  // the static lighting cache's, where one was asked for
    std::filesystem::path video, strobe;
    std::filesystem::path webm, preview;  // video.webm (VP9), preview.webp (animated, small)
    std::vector<std::filesystem::path> contact_sheets;  // relative to the output folder
    std::vector<CharacterView> views;                   // per rendered frame
    std::vector<int> view_frames;                       // their frame numbers
    int cutaway_frames = 0;                             // frames drawn cut away
    nlohmann::json body;  // what the character is drawn as, and its checks (the caller's)
    nlohmann::json ToJson() const;
};

using ProgressFn = std::function<void(int done, int total)>;

// Renders frames into `dir`/frames/frame_NNNNN.<format>, the video into `dir`/video.mp4
// (H.264) and `dir`/video.webm (VP9) with a looping preview `dir`/preview.webp (256 pixels
// wide, about 10 frames a second), and the strobe into `dir`/strobe.png, each written
// atomically.
SequenceReport RenderSequence(RenderWorld& world, const CharacterMotion& motion,
                              const SequenceSettings& settings, const std::filesystem::path& dir,
                              const ProgressFn& progress = {});

// A contact sheet of the frames around `centre` (a transition): 8 frames from 0.6 s before to
// 0.8 s after it, a row from the side (follow camera) over a row from three-quarters behind
// (demo camera), each a quarter of the frame size (at least 64 pixels wide), so that a sheet
// costs about one frame; written to `png` atomically.
void RenderContactSheet(RenderWorld& world, const CharacterMotion& motion,
                        const SequenceSettings& settings, int centre,
                        const std::filesystem::path& png);

}  // namespace mocapnav::render
