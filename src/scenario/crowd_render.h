#pragma once
// A crowd rendered: every solved character in one sequence on the crowd's timeline, each in
// its colour, and a contact sheet around the frame where two came closest. The characters are
// the mannequin of capsules: a hundred skinned bodies would each be meshed and refit a frame.

#include <filesystem>

#include "render/sequence.h"
#include "scenario/crowd_scenario.h"
#include "scenario/render_scenario.h"

namespace mocapnav::scenario {

// Writes frames/, the videos and closest.png (the contact sheet) into `dir`; the camera frames
// the characters on the floor (their centroid, for the follow and demo cameras).
render::SequenceReport RenderCrowd(const SharedResources& shared, const scene::Scene& scene,
                                   const CrowdResult& crowd, const RenderOptions& options,
                                   const std::filesystem::path& dir,
                                   const render::ProgressFn& progress = {});

}  // namespace mocapnav::scenario
