#pragma once
// What two runs of a scenario must agree on beyond their pixels.

#include <filesystem>
#include <vector>

#include "compare/comparison.h"

namespace mocapnav::compare {

// Checks of two scenario folders: "behaviours" (the sequence, exact), "status" (the plan's),
// "path_m" (the largest distance between the two planned paths), "motion.joint_mm" (the
// largest joint-position difference, by forward kinematics of both motion.bvh),
// "quality.<metric>" (relative change) and "timing.<stage>" (slowdown: warns). A check whose
// files are missing on both sides is left out; on one side only, it fails.
std::vector<Check> ScenarioChecks(const std::filesystem::path& baseline,
                                  const std::filesystem::path& candidate, const Tolerances& t);

}  // namespace mocapnav::compare
