#include "mocap/body_parts.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "core/error.h"
#include "core/strict_yaml.h"
#include "mocap/structural_mapping.h"

namespace mocapnav::mocap {
namespace {

constexpr std::array<std::string_view, kBodyPartCount> kPartNames = {
    "head",       "spine",     "pelvis",     "left_hip", "right_hip", "left_knee",
    "right_knee", "left_foot", "right_foot", "left_toe", "right_toe"};

SkeletonDialect Dialect(std::string name, std::vector<std::string> signature,
                        std::array<std::string, kBodyPartCount> parts) {
    return {std::move(name), std::move(signature), std::move(parts)};
}

int HeadTop(const Skeleton& s, int head) {
    for (int c : s.Children(head)) {
        if (s.is_end_site(c)) return c;
    }
    return -1;
}

}  // namespace

std::string_view BodyPartName(BodyPart part) { return kPartNames[static_cast<size_t>(part)]; }

bool ParseBodyPart(std::string_view name, BodyPart& part) {
    for (int i = 0; i < kBodyPartCount; ++i) {
        if (kPartNames[static_cast<size_t>(i)] == name) {
            part = static_cast<BodyPart>(i);
            return true;
        }
    }
    return false;
}

const std::vector<SkeletonDialect>& BuiltinDialects() {
    // Part order: head, spine, pelvis, hips L/R, knees L/R, feet (ankles) L/R, toes L/R.
    static const std::vector<SkeletonDialect> kDialects = {
        Dialect("cmu-motionbuilder", {"LHipJoint", "LeftUpLeg", "Spine1"},
                {"Head", "Spine1", "Hips", "LeftUpLeg", "RightUpLeg", "LeftLeg", "RightLeg",
                 "LeftFoot", "RightFoot", "LeftToeBase", "RightToeBase"}),
        Dialect("cmu-3dsmax", {"LHipJoint", "LeftHip", "Chest2"},
                {"Head", "Chest2", "Hips", "LeftHip", "RightHip", "LeftKnee", "RightKnee",
                 "LeftAnkle", "RightAnkle", "LeftToe", "RightToe"}),
        Dialect("cmu-asf", {"lfemur", "ltibia", "thorax"},
                {"head", "thorax", "hip", "lfemur", "rfemur", "ltibia", "rtibia", "lfoot", "rfoot",
                 "ltoes", "rtoes"}),
        // Daz/Poser figures have no toe joint: the foot's End Site stands in for it.
        Dialect("daz-poser", {"abdomen", "lThigh", "lShin"},
                {"head", "chest", "hip", "lThigh", "rThigh", "lShin", "rShin", "lFoot", "rFoot",
                 "lFoot_End", "rFoot_End"}),
        Dialect("bandai-namco", {"joint_Root", "UpperLeg_L", "LowerLeg_L"},
                {"Head", "Chest", "Hips", "UpperLeg_L", "UpperLeg_R", "LowerLeg_L", "LowerLeg_R",
                 "Foot_L", "Foot_R", "Toes_L", "Toes_R"}),
        Dialect("sfu", {"LeftUpLeg", "Spine1", "L_Wrist_End"},
                {"Head", "Spine1", "Hips", "LeftUpLeg", "RightUpLeg", "LeftLeg", "RightLeg",
                 "LeftFoot", "RightFoot", "LeftToeBase", "RightToeBase"}),
        Dialect("motionbuilder-style", {"LeftUpLeg", "LeftLeg", "LeftFoot"},
                {"Head", "Spine1", "Hips", "LeftUpLeg", "RightUpLeg", "LeftLeg", "RightLeg",
                 "LeftFoot", "RightFoot", "LeftToeBase", "RightToeBase"}),
    };
    return kDialects;
}

std::vector<SkeletonDialect> ReadDialects(const std::filesystem::path& yaml) {
    std::vector<SkeletonDialect> out;
    YAML::Node root;
    try {
        root = YAML::LoadFile(yaml.string());
    } catch (const YAML::Exception& e) {
        throw core::InputError({yaml.string(), e.mark.line + 1, e.mark.column + 1}, e.msg);
    }
    if (!root.IsSequence()) throw core::InputError({yaml.string()}, "expected a list of dialects");
    for (const YAML::Node& d : root) {
        const auto where =
            core::SourceLocation{yaml.string(), d.Mark().line + 1, d.Mark().column + 1};
        SkeletonDialect dialect;
        if (!d["name"] || !d["signature"] || !d["parts"]) {
            throw core::InputError(where, "a dialect needs 'name', 'signature' and 'parts'");
        }
        dialect.name = d["name"].as<std::string>();
        for (const YAML::Node& s : d["signature"]) dialect.signature.push_back(s.as<std::string>());
        for (const auto& kv : d["parts"]) {
            BodyPart part{};
            const std::string key = kv.first.as<std::string>();
            if (!ParseBodyPart(key, part)) {
                throw core::InputError(
                    {yaml.string(), kv.first.Mark().line + 1, kv.first.Mark().column + 1},
                    fmt::format("parts.{}: unknown body part", key));
            }
            dialect.part_joint[static_cast<size_t>(part)] = kv.second.as<std::string>();
        }
        out.push_back(std::move(dialect));
    }
    return out;
}

MappingAttempt TryMapBodyParts(const Skeleton& skeleton,
                               const std::vector<SkeletonDialect>& dialects,
                               const std::vector<Eigen::Vector3d>* pose) {
    MappingAttempt out;
    std::string dialect_note;
    for (const SkeletonDialect& d : dialects) {
        size_t found = 0;
        for (const std::string& name : d.signature) found += skeleton.Find(name) >= 0 ? 1 : 0;
        if (found != d.signature.size() || d.signature.empty()) continue;
        BodyPartMap map;
        map.dialect = d.name;
        std::vector<std::string> missing;
        for (int p = 0; p < kBodyPartCount; ++p) {
            const int j = skeleton.Find(d.part_joint[static_cast<size_t>(p)]);
            map.joint[static_cast<size_t>(p)] = j;
            map.match[static_cast<size_t>(p)] = {1.0, fmt::format("dialect {}", d.name)};
            if (j < 0)
                missing.push_back(fmt::format("{} (joint '{}')",
                                              BodyPartName(static_cast<BodyPart>(p)),
                                              d.part_joint[static_cast<size_t>(p)]));
        }
        if (missing.empty()) {
            map.head_top = HeadTop(skeleton, map[BodyPart::kHead]);
            out.map = std::move(map);
            return out;
        }
        dialect_note = fmt::format("; it looks like dialect '{}' but lacks {}", d.name,
                                   fmt::join(missing, ", "));
        break;
    }
    std::string why;
    if (auto map = MapByStructure(skeleton, &why, pose)) {
        out.map = std::move(map);
        return out;
    }
    out.failure = why + dialect_note;
    return out;
}

BodyPartMap MapBodyParts(const Skeleton& skeleton, const std::string& source,
                         const std::vector<SkeletonDialect>& dialects,
                         const std::vector<Eigen::Vector3d>* pose) {
    MappingAttempt a = TryMapBodyParts(skeleton, dialects, pose);
    if (!a.map)
        throw core::InputError(
            {source}, fmt::format("cannot map the skeleton's joints to head, spine, pelvis, "
                                  "knees, feet and toes: {}",
                                  a.failure));
    return *std::move(a.map);
}

void ApplyJointMap(const Skeleton& skeleton, const std::filesystem::path& yaml, BodyPartMap& map) {
    const core::YamlValue root = core::YamlValue::LoadFile(yaml);
    std::vector<std::string> names;
    for (int i = 0; i < kBodyPartCount; ++i) names.emplace_back(kPartNames[static_cast<size_t>(i)]);
    root.ExpectKeys(names);
    for (const std::string& key : root.Keys()) {
        BodyPart part{};
        ParseBodyPart(key, part);
        const std::string joint = root[key].AsString();
        const int j = skeleton.Find(joint);
        if (j < 0) root[key].Fail(fmt::format("no joint named '{}' in the skeleton", joint));
        map.joint[static_cast<size_t>(part)] = j;
        map.match[static_cast<size_t>(part)] = {
            1.0, fmt::format("joint map {}", yaml.filename().string())};
        if (part == BodyPart::kHead) map.head_top = HeadTop(skeleton, j);
    }
}

}  // namespace mocapnav::mocap
