#pragma once
// What 'mocapnav plan' writes: path.csv, plan.json, roadmap.vtp, path.vtp and the figures of
// the paper's Fig. 9/14a (top view) and Fig. 10/14b/16b (box heights along the path).

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "planner/planner.h"
#include "report/figure.h"
#include "scenario/character.h"
#include "scene/scene.h"

namespace mocapnav::scenario {

// One row per frame: t_s, x, y, heading_deg, h1..h5 (m, lowest box first), hint.
std::string PathCsv(const planner::PlanResult& result);
nlohmann::json PlanJson(const planner::PlanResult& result, const scene::Scene& scene,
                        const planner::PlannerSettings& settings, const Character& character);
// Writes every output into `dir` (each file atomically). `roadmap` may be null (RRT-Connect).
void WritePlanOutputs(const std::filesystem::path& dir, const planner::PlanResult& result,
                      const scene::Scene& scene, const planner::PlannerSettings& settings,
                      const Character& character, const planner::Roadmap* roadmap,
                      report::FigureMode figures = report::FigureMode::kDraw);
// Fig. 9/14a: floor, obstacles, roadmap, and the searched, shortcut and smoothed paths.
void DrawTopView(const planner::PlanResult& result, const scene::Scene& scene,
                 const planner::Roadmap* roadmap, const planner::LocalPathLimits& limits,
                 const std::filesystem::path& png,
                 report::FigureMode figures = report::FigureMode::kDraw);
// Fig. 10/14b: the five box heights along the path.
void DrawHeights(const planner::PlanResult& result, const scene::Scene& scene,
                 const std::filesystem::path& png,
                 report::FigureMode figures = report::FigureMode::kDraw);

}  // namespace mocapnav::scenario
