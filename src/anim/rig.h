#pragma once
// The character the synthesis animates, and clips retargeted onto it. Clips drive the
// character when their skeleton has its topology and rest bone directions (the CMU
// MotionBuilder and ASF-named releases do; the 3dsMax release's rest pose differs by up to
// 90 degrees): local rotations are then copied joint for joint, and positions scaled by the
// ratio of leg lengths.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "anim/pose.h"
#include "mocap/body_parts.h"
#include "mocap/clip.h"

namespace mocapnav::anim {

// A pelvis below this height (m) is crawling (or lying), not crouched or standing: the crawl's
// support planting, the foot IK's dragged feet and the crawl metrics go by it.
inline constexpr double kCrawlingPelvisM = 0.45;

struct CharacterRig {
    std::shared_ptr<const mocap::Skeleton> skeleton;
    mocap::BodyPartMap parts;
    double unit_to_m = 1;                              // metres per file unit of the character
    double leg_length = 0;                             // thigh + shank, file units
    std::array<int, 2> hip{}, knee{}, ankle{}, toe{};  // left, right
    std::vector<int> mirror;      // joint index of each joint's left/right counterpart
    std::vector<int> upper_body;  // the spine's subtree (spine, neck, head, arms)
    double head_radius_m = 0.10;
    Eigen::Affine3d SceneFromFile() const;
    // A foot's points (0 left, 1 right): its ankle, its toe and the toe's tips.
    std::vector<int> FootPoints(int side) const;
    std::string ToString() const;
};

// The rig of a character clip's skeleton.
CharacterRig MakeRig(const mocap::Clip& character, const std::string& source);
// Whether a skeleton can drive the rig; `why` says what differs.
bool CanDrive(const CharacterRig& rig, const mocap::Skeleton& source, std::string* why);

// A clip on the character: poses in the character's file frame with the floor at y = 0, and
// which feet are planted in each frame.
struct SourceMotion {
    std::string clip;
    std::string label;
    bool mirrored = false;
    double fps = 120;
    std::vector<Pose> poses;
    std::vector<std::array<bool, 2>> contacts;  // left, right planted
    int num_frames() const { return static_cast<int>(poses.size()); }
};

// Retargets a clip (CanDrive must hold) and detects its foot contacts.
SourceMotion Retarget(const CharacterRig& rig, const mocap::Clip& clip, const std::string& label);
// The left-right mirror image (turns left become turns right).
SourceMotion Mirror(const CharacterRig& rig, const SourceMotion& motion);
// Foot contacts of a pose sequence: a foot is planted while its ankle or toe is near the
// floor and its toe moves slowly; runs shorter than 3 frames are dropped.
std::vector<std::array<bool, 2>> DetectContacts(const CharacterRig& rig,
                                                const std::vector<Pose>& poses, double fps);

// The height of the top of the head for a pose (file units): head End Site plus the head radius.
double HeadTopHeight(const CharacterRig& rig, const Pose& pose);

}  // namespace mocapnav::anim
