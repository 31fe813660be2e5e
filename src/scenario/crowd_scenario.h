#pragma once
// A scene of many characters end to end: one roadmap learned for all, the crowd planned in
// space-time on it, every solved character segmented, classified and synthesized along its
// own path (in parallel), and their whole bodies checked against each other on one timeline.

#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "crowd/body_separation.h"
#include "crowd/crowd_planner.h"
#include "mocap/forward_kinematics.h"
#include "scenario/scenario.h"

namespace mocapnav::scenario {

struct CrowdResult {
    crowd::CrowdPlan plan;
    std::vector<ScenarioResult> characters;  // in the scene's order; empty motion when unsolved
    // Per character, its motion's joints in scene metres (none without a motion): what the
    // body check and the render pose.
    std::vector<mocap::JointPositions> joints;
    crowd::SeparationReport separation;
    double margin_m = 0.1;
    double fps = 30;  // of the motions and the common timeline
    int frames = 0;   // of the common timeline
    // The timeline frame character i departs at.
    int FirstFrame(size_t i) const;
    double roadmap_s = 0, synthesis_s = 0, separation_s = 0;
    nlohmann::json Json(const scene::Scene& scene) const;
};

// Writes crowd.json into `dir` and each character's outputs into dir/characters/NAME/ (no
// renders, no figures). Bad input throws; a character that cannot be planned or synthesized
// is a status of its own, never the others' failure.
CrowdResult RunCrowdScenario(const SharedResources& shared, const scene::Scene& scene,
                             const ScenarioSettings& settings, const std::filesystem::path& dir,
                             const crowd::CrowdSettings& crowd = {}, double margin_m = 0.1);

}  // namespace mocapnav::scenario
