#pragma once
// One clip through the analysis front end: body parts, forward kinematics, statistics and
// the five point heights per frame.

#include <string>

#include <Eigen/Core>

#include "mocap/body_parts.h"
#include "mocap/clip.h"
#include "mocap/clip_stats.h"
#include "mocap/forward_kinematics.h"
#include "motiondb/height_vector.h"

namespace mocapnav::motiondb {

struct ClipAnalysis {
    mocap::BodyPartMap parts;
    mocap::JointPositions positions;  // scene metres, Z up
    mocap::ClipStats stats;
    Eigen::MatrixXd heights;  // 5 x frames, metres above the clip's floor
};

// Maps body parts (errors name `source`; `parts` when given, e.g. after --joint-map), runs
// FK and measures the clip.
ClipAnalysis AnalyseClip(const mocap::Clip& clip, const std::string& source,
                         const ObservedPointModel& model = ObservedPointModel::PaperDefaults(),
                         const mocap::BodyPartMap* parts = nullptr);

// Every joint's position in the clip's first frame (for mapping rigs that do not stand in
// their rest pose).
std::vector<Eigen::Vector3d> FirstFramePose(const mocap::JointPositions& positions);

}  // namespace mocapnav::motiondb
