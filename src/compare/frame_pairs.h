#pragma once
// The frame-by-frame part of a comparison (internal to compare/): frame files paired by name,
// or two videos decoded in step, each pair measured and judged against the tolerances.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "compare/comparison.h"

namespace mocapnav::compare {

using FramePairs = std::vector<std::pair<std::filesystem::path, std::filesystem::path>>;

// The frames of both sides, paired by file name; frames on one side only are bad input,
// listed.
FramePairs PairByName(const std::vector<std::filesystem::path>& baseline,
                      const std::vector<std::filesystem::path>& candidate,
                      const std::string& label);

// Compares frame files (in parallel). Difference maps of failing frames go to
// OUTPUT/diff/LABEL/ when `output` is not empty.
std::vector<FrameResult> CompareFrameFiles(const FramePairs& pairs, const Tolerances& t,
                                           const std::filesystem::path& output,
                                           const std::string& label);

// Compares two videos frame by frame (decoded through libav*, compared in parallel batches).
// Different frame counts or sizes are bad input. Failing frames are also saved as PNGs
// under OUTPUT/video_frames/LABEL/ so the triage page can show them.
std::vector<FrameResult> CompareVideos(const std::filesystem::path& baseline,
                                       const std::filesystem::path& candidate, const Tolerances& t,
                                       const std::filesystem::path& output,
                                       const std::string& label);

// What compare reads: frame files (by extension), videos, and scenario folders (a run's or
// a render's output: metrics.json, frames/, motion.bvh, render.json or video.mp4).
bool IsVideo(const std::filesystem::path& path);
bool IsImage(const std::filesystem::path& path);
bool IsScenario(const std::filesystem::path& dir);

}  // namespace mocapnav::compare
