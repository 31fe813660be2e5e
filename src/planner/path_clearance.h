#pragma once
// How far the box model stays from the obstacles along a planned path: the planner
// benchmark's clearance measure.

#include <vector>

#include "planner/box_model_checker.h"
#include "planner/path_postprocess.h"

namespace mocapnav::planner {

// The smallest clearance along `path`: for each sample and box, the largest margin by which
// the box can grow on every side (footprint lengthways and sideways, height range up and down)
// and stay clear of every obstacle, found by bisection to 1 mm and capped at `cap_m`.
// 0 where a box touches an obstacle.
double PathClearance(const BoxModelChecker& checker, const std::vector<PathSample>& path,
                     double cap_m = 0.5);

}  // namespace mocapnav::planner
