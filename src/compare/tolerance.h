#pragma once
// Tolerances of a comparison: warn and fail levels of every measure, defaults and overrides
// per scenario, and regions to leave out. Read from a strict YAML file (unknown keys are
// errors naming the file, line and key); without a file, defaults that pass renders of the
// same scene under any Embree ISA and fail a moved obstacle or a changed colour.

#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "compare/frame_metrics.h"

namespace mocapnav::compare {

// A measure's levels. For "higher is better" measures (PSNR, SSIM) a value below `fail`
// fails; otherwise a value above it does.
struct Level {
    double warn = std::numeric_limits<double>::infinity();
    double fail = std::numeric_limits<double>::infinity();
    bool higher_is_better = false;
    // "pass", "warn" or "fail".
    const char* Judge(double value) const;
};

struct Tolerances {
    double pixel_threshold = 0.02;  // a channel difference (0-1) that makes a pixel fail
    Level fail_fraction{0.001, 0.005};
    Level psnr_db{35, 28, true};
    Level ssim{0.99, 0.97, true};
    Level perceptual_fraction{0.002, 0.01};
    Level path_m{0.01, 0.05};            // largest distance between the two planned paths
    Level joint_mm{5, 20};               // largest joint-position difference of the motions
    Level quality_relative{0.05, 0.25};  // relative change of each quality metric
    Level stage_slowdown{1.5, std::numeric_limits<double>::infinity()};  // candidate / baseline
    double timing_floor_s = 0.05;  // stages faster than this in the baseline are not timed
    std::vector<Mask> masks;
};

struct ToleranceFile {
    std::filesystem::path file;  // empty: the defaults
    Tolerances defaults;
    std::map<std::string, Tolerances> scenarios;  // defaults with that scenario's overrides
    const Tolerances& For(const std::string& scenario) const;
};

// Reads a tolerance file (see README.md, "Image regressions in CI").
ToleranceFile LoadTolerances(const std::filesystem::path& path);

}  // namespace mocapnav::compare
