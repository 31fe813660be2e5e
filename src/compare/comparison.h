#pragma once
// mocapnav compare: a candidate's outputs against a baseline's, for CI image regressions.
// Each side is a batch output folder (scenario folders paired by name), one scenario folder,
// a folder of frames or a single image. Frames are compared pixel by pixel (frame_metrics.h);
// scenario folders also by what the pixels cannot show: the behaviour sequence, the plan's
// status, the path, the motion (forward kinematics of both motion.bvh), the quality metrics,
// and the stage timings (a slower stage warns: a performance regression).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "compare/frame_metrics.h"
#include "compare/tolerance.h"

namespace mocapnav::compare {

// One verdict: "pass", "warn" or "fail", with what was measured.
struct Check {
    std::string name, status = "pass", message;
};

struct FrameResult {
    int index = 0;
    std::string file, status = "pass";
    std::filesystem::path baseline, candidate;  // the two frame files
    FrameMetrics metrics;
    std::optional<NoiseTestResult> noise;  // noise-aware mode only
    std::string difference_map;            // relative to the output folder, for failing frames
};

struct ScenarioComparison {
    std::string name, status = "pass";
    std::string isa;        // the platform its tolerances were chosen for
    Tolerances tolerances;  // and what they are
    std::vector<FrameResult> frames;
    std::vector<Check> checks;  // one per measure of the frames, and the non-pixel checks
};

struct Comparison {
    std::string status = "pass";  // the worst of every scenario's
    std::string machine, baseline, candidate;
    std::vector<ScenarioComparison> scenarios;
    double seconds = 0;
    nlohmann::json ToJson() const;
    // JUnit XML: one test case per scenario and check, failures and warnings (as
    // <system-out>) as CI test reporters read them.
    std::string ToJunit() const;
};

struct CompareOptions {
    std::filesystem::path baseline, candidate;
    std::filesystem::path output;  // compare.json, junit.xml, difference maps ("" for none)
    ToleranceFile tolerances;
    // The machine name platform overrides match (default: this host's name). The ISA is
    // the one the candidate records (metrics.json, render.json), else this CPU's best.
    std::string machine;
};

// Compares; throws core::InputError for bad input (a missing folder, a corrupt image, frames
// of different sizes, frames missing on one side), which the CLI reports with exit status 2.
Comparison Compare(const CompareOptions& options);

// The worse of two statuses.
std::string Worse(const std::string& a, const std::string& b);

}  // namespace mocapnav::compare
