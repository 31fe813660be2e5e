#pragma once
// Tolerances of a comparison: warn and fail levels of every measure, defaults and overrides
// per scenario, and regions to leave out. Read from a strict YAML file (unknown keys are
// errors naming the file, line and key); without a file, defaults that pass renders of the
// same scene under any Embree ISA and fail a moved obstacle or a changed colour.

#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "compare/frame_metrics.h"
#include "compare/noise_test.h"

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

// Noise-aware mode (noise_test.h): "auto" tests against the renders' noise when both sides
// have standard-error images, "on" requires them, "off" never uses them. In that mode a
// frame's verdict is the test's; PSNR, SSIM and the fixed-threshold measures, which measure
// the noise itself, are still reported but not judged.
struct NoiseTolerance {
    std::string mode = "auto";
    NoiseTestSettings test;
    Level significant_fraction{0.0002, 0.0005};  // pixels whose difference the noise cannot explain
};

struct Tolerances {
    double pixel_threshold = 0.02;  // a channel difference (0-1) that makes a pixel fail
    Level fail_fraction{0.001, 0.005};
    Level psnr_db{35, 28, true};
    Level ssim{0.99, 0.97, true};
    Level flip{0.002, 0.01};
    Level path_m{0.01, 0.05};            // largest distance between the two planned paths
    Level joint_mm{5, 20};               // largest joint-position difference of the motions
    Level quality_relative{0.05, 0.25};  // relative change of each quality metric
    Level stage_slowdown{1.5, std::numeric_limits<double>::infinity()};  // candidate / baseline
    double timing_floor_s = 0.05;  // stages faster than this in the baseline are not timed
    NoiseTolerance noise;
    std::vector<Mask> masks;
};

// What the rare platform-specific override is keyed by: the Embree ISA that rendered the
// candidate and the name of the machine comparing.
struct Platform {
    std::string isa, machine;
};

// An override that applies on one ISA or machine (or both), to some scenarios or all.
struct PlatformOverride {
    std::string isa, machine;            // empty: any
    std::vector<std::string> scenarios;  // empty: every scenario
    std::function<void(Tolerances&)> apply;
    bool Matches(const std::string& scenario, const Platform& platform) const;
};

struct ToleranceFile {
    std::filesystem::path file;  // empty: the defaults
    Tolerances defaults;
    std::map<std::string, Tolerances> scenarios;  // defaults with that scenario's overrides
    std::vector<PlatformOverride> overrides;      // applied in file order, after the above
    // A scenario's tolerances on a platform.
    Tolerances For(const std::string& scenario, const Platform& platform = {}) const;
};

// Reads a tolerance file (see docs/image-regression.md).
ToleranceFile LoadTolerances(const std::filesystem::path& path);

}  // namespace mocapnav::compare
