#pragma once
// Generated scene families (beyond the paper): many valid scenes of one kind, each with the
// behaviours (or the refusal) its geometry implies, so that a batch of thousands can check
// itself. The expectation is derived from the obstacles' heights and clearances against the
// box model's limits, never from running the planner.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/scenario_status.h"
#include "planner/box_model.h"

namespace mocapnav::scenegen {

// The one-character families: walls (jump), beams (bend), slabs (crawl), mazes (walk around),
// mixed (several of the first three in a row), spacing and refused (start inside an obstacle,
// or the goal walled in). GenerateFamily also makes "crowd": many characters crossing a
// 30 x 30 m floor among pillars, four groups from its four sides.
const std::vector<std::string>& FamilyNames();

struct BoxSpec {
    Eigen::Vector3d center = Eigen::Vector3d::Zero(), size = Eigen::Vector3d::Ones();
    double yaw_deg = 0;
};

// One of many characters (the crowd family): name, start and goal (x, y, heading in degrees).
struct AgentSpec {
    std::string name;
    Eigen::Vector3d start = Eigen::Vector3d::Zero(), goal = Eigen::Vector3d::Zero();
    double speed_mps = 0;  // preferred (0: the planner's)
};

struct SceneSpec {
    std::string name, description;
    Eigen::Vector2d floor_min{-5, -3}, floor_max{5, 3};
    Eigen::Vector3d start{-4, 0, 0}, goal{4, 0, 0};  // x, y, heading (degrees)
    std::vector<BoxSpec> obstacles;
    std::vector<AgentSpec> agents;  // none: one character from start to goal
    int milestones = 0;             // the roadmap's (0: the planner's default)
    bool arrivals_leave = false;    // characters leave the floor at their goals
    std::uint64_t seed = 1;
    // What the geometry implies: a behaviour sequence, or the planner status of a refusal.
    std::vector<std::string> expected_behaviours;
    std::optional<core::ScenarioStatus> expected_status;  // none: solvable
};

// The expectation of a scene from its geometry: obstacles that cut the floor across (their
// footprint covers its whole width in y) are crossed in order along the way (a wall no higher than
// the feet box rises: jump; an underside above the deepest bend's head top: bend; above the crawl
// posture's head top: crawl; above the stature: nothing), others are walked around; a start
// inside an obstacle is refused, and so is a goal that no floor path reaches (flood fill of
// the floor with the body's radius).
void DeriveExpectation(const planner::BoxModelParams& box, SceneSpec& scene);

// `count` scenes of a family from `seed` (the same seed gives the same scenes); a crowd scene
// has `characters` characters.
std::vector<SceneSpec> GenerateFamily(const std::string& family, int count, std::uint64_t seed,
                                      const planner::BoxModelParams& box, int characters = 100);

// The scene as a scene file (scenes/*.yaml format).
std::string ToYaml(const SceneSpec& scene);

// Writes DIR/<name>.yaml for every scene and DIR/batch.yaml listing them, atomically.
void WriteFamily(const std::vector<SceneSpec>& scenes, const std::string& family,
                 const std::filesystem::path& dir);

}  // namespace mocapnav::scenegen
