#pragma once
// Figures of a synthesized motion for the report: foot and hand heights over time with the
// contact intervals marked, so a jump's take-off, a crouch and a crawl's start can be read
// without playing the video.

#include <filesystem>
#include <string>

#include "report/figure.h"
#include "synthesis/motion_synthesizer.h"

namespace mocapnav::scenario {

// fig_contacts.png: ankle and wrist heights (m) against time, planted feet (the synthesis'
// contact flags) and hands on the floor (within 3 cm) as bars below zero, and the segments'
// labels at their starts.
void DrawContactFigure(const anim::CharacterRig& rig, const synthesis::SynthesisResult& motion,
                       const std::string& title, const std::filesystem::path& png,
                       report::FigureMode figures = report::FigureMode::kDraw);

}  // namespace mocapnav::scenario
