#pragma once
// synthesis.json of one scenario: the motion's quality (root deviation, foot skating,
// penetration, transitions), the same motion without IK and in every transition mode, and per
// behaviour the body's smallest clearance from the obstacles and, for crawls, how the limbs
// rest on the floor.

#include <nlohmann/json.hpp>

#include "scenario/scenario.h"

namespace mocapnav::scenario {

nlohmann::json SynthesisMetrics(const SharedResources& shared, const ScenarioResult& result,
                                const scene::Scene& scene, const ScenarioSettings& settings);

// {label: {clearance_min_m}} from the per-frame clearances (QualityMetrics, at most
// kClearanceReachM), and crawl.support: a list of CrawlSupport, one per crawl segment.
nlohmann::json BehaviourMetrics(const anim::CharacterRig& rig, const ScenarioResult& result,
                                const std::vector<double>& frame_clearance_m, double fps);

}  // namespace mocapnav::scenario
