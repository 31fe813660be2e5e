#pragma once
// SteerBench test cases (SteerSuite's XML, Singh et al. 2009) as mocapnav scenes: agents and
// seeded agent regions with their goals and desired speeds, and box obstacles with their
// heights. SteerSuite's world is Y up; a scene's is Z up: (x, y, z) there is (x, -z, y) here,
// times `scale` (SteerSuite's units are metres: scale 1). Agents leave at their goals, as
// SteerSuite disables them there.

#include <cstdint>
#include <filesystem>

#include "scenegen/scene_families.h"

namespace mocapnav::scenegen {

struct SteerBenchImport {
    double scale = 1.0;
    std::uint64_t seed = 1;  // places the agents of agent regions
    // Agents placed in a region keep this far apart (and never closer than two bodies).
    double region_spacing_m = 1.2;
};

// Throws core::InputError naming the file and line of what it cannot read: an element it does
// not know, a missing or non-numeric value, a region too small for its agents.
SceneSpec ImportSteerBench(const std::filesystem::path& xml, const SteerBenchImport& options = {});

}  // namespace mocapnav::scenegen
