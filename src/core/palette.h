#pragma once
// One colour per behaviour label, shared by the figures and the renders so a reader matches a
// jump in a plot with the jump in a video.

#include <array>
#include <string>
#include <string_view>

namespace mocapnav::core {

// "#rrggbb" (sRGB) for a behaviour label ("walk", "run", "jump", "bend", "crawl", ...); labels
// without their own colour share one.
std::string_view LabelColorHex(std::string_view label);

// The same colour as linear RGB in [0, 1] (sRGB decoded), for shading.
std::array<float, 3> LabelColorLinear(std::string_view label);

// Parses "#rrggbb" into linear RGB; returns false when `hex` is not of that form.
bool ParseHexColor(std::string_view hex, std::array<float, 3>& linear);

}  // namespace mocapnav::core
