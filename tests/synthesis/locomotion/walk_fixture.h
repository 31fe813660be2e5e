#pragma once
// The walk the locomotion tests drive: CMU 02_01 on its own skeleton, and paths for it.

#include <algorithm>
#include <cmath>
#include <vector>

#include "mocap/clip_library.h"
#include "planner/path_postprocess.h"
#include "support/test_data.h"
#include "synthesis/frames/synth_frame.h"

namespace mocapnav::synthesis {

struct Fixture {
    mocap::Clip clip;
    CharacterRig rig;
    SourceMotion motion;
};

inline const Fixture& Walk0201() {
    static const Fixture f = [] {
        Fixture x;
        x.clip = mocap::LoadClipAnywhere(testing::SharedCmuDir() / "02_01.bvh", 0);
        x.rig = MakeRig(x.clip, "02_01.bvh");
        x.motion = Retarget(x.rig, x.clip, "walk");
        return x;
    }();
    return f;
}

// The fastest horizontal speed of either ankle over the frames (30 fps), m/s.
inline double FastestAnkle(const CharacterRig& rig, const std::vector<SynthFrame>& frames) {
    double fastest = 0;
    Eigen::Matrix3Xd p, q;
    for (size_t i = 1; i < frames.size(); ++i) {
        PoseJointPositions(*rig.skeleton, frames[i - 1].pose, p);
        PoseJointPositions(*rig.skeleton, frames[i].pose, q);
        for (int ankle : rig.ankle) {
            const Eigen::Vector3d d = q.col(ankle) - p.col(ankle);
            fastest = std::max(fastest, std::hypot(d.x(), d.z()) * rig.unit_to_m * 30);
        }
    }
    return fastest;
}

// A straight path along +X in the scene at `speed`, 30 fps.
inline std::vector<planner::PathSample> StraightPath(double speed, double seconds) {
    std::vector<planner::PathSample> path;
    for (int f = 0; f <= static_cast<int>(seconds * 30); ++f) {
        planner::PathSample s;
        s.t_s = f / 30.0;
        s.s_m = speed * s.t_s;
        s.position = {s.s_m, 0};
        path.push_back(s);
    }
    return path;
}

// A path that curves at `turn` rad/s (left positive) at `speed`, 30 fps.
inline std::vector<planner::PathSample> CurvedPath(double speed, double turn, double seconds) {
    std::vector<planner::PathSample> path;
    Eigen::Vector2d at(0, 0);
    double heading = 0;
    for (int f = 0; f <= static_cast<int>(seconds * 30); ++f) {
        planner::PathSample s;
        s.t_s = f / 30.0;
        s.s_m = speed * s.t_s;
        s.position = at;
        s.heading_rad = heading;
        path.push_back(s);
        at += speed / 30 * Eigen::Vector2d(std::cos(heading), std::sin(heading));
        heading += turn / 30;
    }
    return path;
}

}  // namespace mocapnav::synthesis
