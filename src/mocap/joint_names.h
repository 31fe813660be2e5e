#pragma once
// What a joint's name says, whatever the exporter's conventions: the words of the name
// without namespaces and rig prefixes ("mixamorig:LeftUpLeg", "CC_Base_L_Thigh",
// "Bip01 L Thigh", "thigh_l" and "left_up_leg" all give a side and the words thigh/up leg),
// its side, and the body part its words name (thigh, upleg and hip are synonyms).

#include <string>
#include <string_view>
#include <vector>

namespace mocapnav::mocap {

enum class Side { kNone, kLeft, kRight };

// Lower-case words of a joint name: namespaces (up to the last ':') and known rig prefixes
// dropped, split at separators, case changes and digits.
std::vector<std::string> NameWords(std::string_view name);

// The side a name gives ("Left", "L", "_l", "lThigh", "lfemur"), or kNone.
Side NameSide(std::string_view name);

// The limb segment a name names, as a canonical word: "thigh", "shin", "foot", "toe",
// "head", "neck", "spine", "pelvis", "arm", "hand", or "" for none.
std::string NamePart(std::string_view name);

}  // namespace mocapnav::mocap
