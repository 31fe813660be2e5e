#pragma once
// The body parts the pipeline needs, found in any skeleton dialect of the shared data by a
// table of dialects (signature joints + one joint name per part).

#include <array>
#include <filesystem>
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

// Joint index of each body part in one skeleton.
struct BodyPartMap {
    std::string dialect;
    std::array<int, kBodyPartCount> joint{};
    int head_top = -1;  // an End Site at the top of the head, or -1
    int operator[](BodyPart p) const { return joint[static_cast<size_t>(p)]; }
};

// Maps a skeleton's joints to body parts with the first dialect whose signature matches.
// Throws core::InputError naming `source`, the best-matching dialect and each missing part.
BodyPartMap MapBodyParts(const Skeleton& skeleton, const std::string& source,
                         const std::vector<SkeletonDialect>& dialects = BuiltinDialects());

}  // namespace mocapnav::mocap
