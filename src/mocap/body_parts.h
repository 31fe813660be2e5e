#pragma once
// The body parts the pipeline needs, found in any skeleton dialect of the shared data by a
// table of dialects (signature joints + one joint name per part).

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mocap/skeleton.h"

namespace mocapnav::mocap {

enum class BodyPart : int {
    kHead,
    kSpine,  // spine/shoulders: the upper chest joint
    kPelvis,
    kLeftHip,
    kRightHip,
    kLeftKnee,
    kRightKnee,
    kLeftFoot,  // ankle
    kRightFoot,
    kLeftToe,
    kRightToe,
    kCount
};
inline constexpr int kBodyPartCount = static_cast<int>(BodyPart::kCount);

// "head", "spine", "pelvis", "left_hip", ..., "right_toe".
std::string_view BodyPartName(BodyPart part);
// Parses a name of BodyPartName(); returns false when it is none.
bool ParseBodyPart(std::string_view name, BodyPart& part);

// One skeleton dialect: the joints that identify it and the joint name of each part.
struct SkeletonDialect {
    std::string name;
    std::vector<std::string> signature;                  // all must be present
    std::array<std::string, kBodyPartCount> part_joint;  // joint name per part
};

// The dialects of the shared data: CMU MotionBuilder, 3dsMax and ASF-named releases,
// Daz/Poser, Bandai Namco and SFU, then a generic MotionBuilder-style fallback.
const std::vector<SkeletonDialect>& BuiltinDialects();
// Reads extra dialects from a YAML file: a list of {name, signature: [...], parts: {head: ...}}.
std::vector<SkeletonDialect> ReadDialects(const std::filesystem::path& yaml);

// How one body part was found, and how sure the mapping is of it (0-1).
struct PartMatch {
    double confidence = 0;
    std::string how;
};

// Joint index of each body part in one skeleton.
struct BodyPartMap {
    std::string dialect;  // the dialect's name, or "structure" (structural_mapping.h)
    std::array<int, kBodyPartCount> joint{};
    std::array<PartMatch, kBodyPartCount> match{};
    int head_top = -1;  // an End Site at the top of the head, or -1
    int operator[](BodyPart p) const { return joint[static_cast<size_t>(p)]; }
};

// Maps a skeleton's joints to body parts: with the first dialect whose signature matches
// (the shared data's, whose mapping every result so far was computed with), else by the
// skeleton's structure, names confirming (structural_mapping.h). Throws core::InputError
// naming `source` and what could not be mapped, and why.
// `pose` (every joint's position in one motion frame) serves rigs that do not stand in their
// rest pose.
BodyPartMap MapBodyParts(const Skeleton& skeleton, const std::string& source,
                         const std::vector<SkeletonDialect>& dialects = BuiltinDialects(),
                         const std::vector<Eigen::Vector3d>* pose = nullptr);

// The mapping, or why there is none (for `clip info`, which shows either).
struct MappingAttempt {
    std::optional<BodyPartMap> map;
    std::string failure;
};
MappingAttempt TryMapBodyParts(const Skeleton& skeleton,
                               const std::vector<SkeletonDialect>& dialects = BuiltinDialects(),
                               const std::vector<Eigen::Vector3d>* pose = nullptr);

// Overrides entries of a mapping from a YAML map {body part: joint name} (`--joint-map`);
// errors name the file, line and key (an unknown body part or joint).
void ApplyJointMap(const Skeleton& skeleton, const std::filesystem::path& yaml, BodyPartMap& map);

}  // namespace mocapnav::mocap
