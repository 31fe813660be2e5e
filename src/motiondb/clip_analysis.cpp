#include "motiondb/clip_analysis.h"

namespace mocapnav::motiondb {

ClipAnalysis AnalyseClip(const mocap::Clip& clip, const std::string& source,
                         const ObservedPointModel& model, const mocap::BodyPartMap* parts) {
    ClipAnalysis a;
    a.positions = mocap::ComputeJointPositions(clip);
    if (parts) {
        a.parts = *parts;
    } else {
        const std::vector<Eigen::Vector3d> pose = FirstFramePose(a.positions);
        a.parts = mocap::MapBodyParts(*clip.skeleton, source, mocap::BuiltinDialects(), &pose);
    }
    a.stats = mocap::ComputeClipStats(clip, a.positions, a.parts);
    const auto w = WeightMatrix(model, a.parts, clip.skeleton->num_joints());
    a.heights = ComputePointHeights(a.positions, w, model, a.stats.floor_z_m);
    return a;
}

std::vector<Eigen::Vector3d> FirstFramePose(const mocap::JointPositions& positions) {
    std::vector<Eigen::Vector3d> pose;
    if (positions.num_frames() == 0) return pose;
    for (int j = 0; j < positions.num_joints(); ++j) pose.push_back(positions.At(0, j));
    return pose;
}

}  // namespace mocapnav::motiondb
