#include "motiondb/clip_analysis.h"

namespace mocapnav::motiondb {

ClipAnalysis AnalyseClip(const mocap::Clip& clip, const std::string& source,
                         const ObservedPointModel& model) {
    ClipAnalysis a;
    a.parts = mocap::MapBodyParts(*clip.skeleton, source);
    a.positions = mocap::ComputeJointPositions(clip);
    a.stats = mocap::ComputeClipStats(clip, a.positions, a.parts);
    const auto w = WeightMatrix(model, a.parts, clip.skeleton->num_joints());
    a.heights = ComputePointHeights(a.positions, w, model, a.stats.floor_z_m);
    return a;
}

}  // namespace mocapnav::motiondb
