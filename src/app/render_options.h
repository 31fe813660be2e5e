#pragma once
// The render options 'mocapnav render' and 'mocapnav run' share.

#include <string>

#include <CLI/CLI.hpp>

#include "scenario/render_scenario.h"

namespace mocapnav::app {

struct RenderCli {
    std::string camera, size, frames, format = "png", color = "behaviour", embree_isa;
    int spp = 0, frame_step = 1;
    double sun_angle_deg = -1;  // unset: the default (soft)
    std::string render_mode;    // empty: the scene's or batch's, else cached
    std::string body;           // empty: the batch's, else skinned
    std::string cutaway;        // empty: by camera
    long seed = -1;
    std::vector<std::string> overlays;
    bool variance = false, denoise = false, show_roadmap = false, show_boxes = false,
         no_frames = false, no_contact_sheets = false;
    scenario::RenderOptions Resolve(bool video, int strobe) const;
};

void AddRenderOptions(CLI::App& cmd, RenderCli& options);

}  // namespace mocapnav::app
