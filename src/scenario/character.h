#pragma once
// The character the pipeline animates: a walking clip's skeleton, and the stature and neutral
// point heights measured from it, which size the planner's box model (the planner itself
// knows nothing of motion capture).

#include <string>

#include "planner/box_model.h"
#include "scenario/data_source.h"

namespace mocapnav::scenario {

struct Character {
    std::string clip;    // the walking clip that defines the skeleton
    std::string source;  // how the measurements were obtained, for reports
    double stature_m = 1.57;
    planner::BoxHeights neutral{};
    planner::BoxModelParams box_model;
};

// The default character: CMU subject 02 (clip 02_01, the paper's walking subject).
inline constexpr const char* kDefaultCharacterClip = "02_01";

// Measures the character from its clip in the data (median point heights while walking).
Character LoadCharacter(const DataOptions& data, const std::string& clip = kDefaultCharacterClip);
// The box model of a character of this stature with the CMU proportions, when no data is at hand.
Character CharacterFromStature(double stature_m);

}  // namespace mocapnav::scenario
