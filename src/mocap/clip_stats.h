#pragma once
// Measurements of one clip in the scene convention: floor, stature, speed, turning.

#include <string>
#include <vector>

#include "mocap/body_parts.h"
#include "mocap/clip.h"
#include "mocap/forward_kinematics.h"

namespace mocapnav::mocap {

struct ClipStats {
    std::string dialect;
    double floor_z_m = 0;     // lowest foot, toe or toe-tip point over the clip
    double min_height_m = 0;  // lowest joint above the floor, over all frames
    double max_height_m = 0;  // highest joint above the floor
    double stature_m = 0;     // median height of the head top above the floor
    double pelvis_height_median_m = 0;
    double head_min_m = 0;  // lowest head joint height above the floor
    // Distance travelled by the smoothed pelvis over the frames where the whole smoothing
    // window fits, divided by their duration (edges would shorten the track).
    double mean_ground_speed_mps = 0;
    double net_turn_deg = 0;  // heading change from the hip line, left turns positive
    std::string ToString() const;
};

// The top of the skull above the head's End Site: BVH head bones end below the crown (the
// CMU head bone is ~0.1 m long, Bandai's End Site has zero length), so the head top is the
// End Site plus this allowance, or the head joint plus kHeadTopAboveHeadJointM when the End
// Site is missing or shorter than 5 cm.
inline constexpr double kHeadTopAboveHeadEndM = 0.10;
inline constexpr double kHeadTopAboveHeadJointM = 0.20;

// The height of the floor under a clip: the lowest of both ankles, toes and toe tips.
double FloorHeight(const JointPositions& positions, const Skeleton& skeleton,
                   const BodyPartMap& parts);
// Height of the top of the head in one frame (see kHeadTopAboveHeadEndM).
double HeadTopHeight(const JointPositions& positions, const BodyPartMap& parts, int frame);
// Facing direction (unit, in the floor plane) from the hip line: up x (right hip - left hip).
Eigen::Vector2d FacingFromHips(const JointPositions& positions, const BodyPartMap& parts,
                               int frame);
// The pelvis ground track (x, y) per frame, smoothed by a centred moving average of
// `window_s` seconds (a gait cycle removes the side-to-side sway). Near the ends, where the
// window does not fit, the average is over what there is.
std::vector<Eigen::Vector2d> SmoothedGroundTrack(const JointPositions& positions, int pelvis,
                                                 double frame_time_s, double window_s);

ClipStats ComputeClipStats(const Clip& clip, const JointPositions& positions,
                           const BodyPartMap& parts);

}  // namespace mocapnav::mocap
