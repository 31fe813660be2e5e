#pragma once
// What a demo video shows beside the scene, each optional: a behaviour timeline bar along
// the bottom of the frame (the report's segment colours, a marker at the current frame), the
// scenario's name and the current behaviour's label. Drawn onto the linear frame after
// rendering, so the renderer and the stills are untouched.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "render/camera.h"
#include "render/image.h"

namespace mocapnav::render {

struct FrameAnnotations {
    bool timeline = false, name = false, label = false;
    std::string title;  // the scenario's name
    bool Any() const { return timeline || name || label; }
};

// From a list of "timeline", "name", "label", "all" or "none"; an unknown item is an
// InputError naming it and `where` (the option or the batch file's key).
FrameAnnotations ParseAnnotations(const std::vector<std::string>& items, const std::string& title,
                                  const std::string& where);

// The TrueType font the captions use: MOCAPNAV_FONT, else DejaVu Sans (Debian's
// fonts-dejavu-core). Throws InputError saying what to install when neither exists.
std::string CaptionFont();

// A name over a character: drawn centred above `at`, a point in the scene, in `color`.
struct NameTag {
    Eigen::Vector3f at = Eigen::Vector3f::Zero();
    std::string text;
    std::array<float, 3> color{0.95f, 0.95f, 0.95f};
};

// Draws each tag that `camera` sees onto `image`, a caption's size a little smaller than the
// name overlay's.
void TagFrame(Image& image, const Camera& camera, const std::vector<NameTag>& tags);

// Draws the annotations onto `image` for motion frame `frame` of `frame_labels.size()`.
void AnnotateFrame(Image& image, const FrameAnnotations& a, int frame,
                   const std::vector<std::string>& frame_labels);

}  // namespace mocapnav::render
