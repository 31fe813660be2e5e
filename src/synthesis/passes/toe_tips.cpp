#include "synthesis/passes/toe_tips.h"

#include <algorithm>
#include <cmath>

namespace mocapnav::synthesis {
namespace {

// The bend (rad, about the axis across the bone) that raises `child` to height `floor` (file
// units, +Y up) by turning `joint`, or 0 where it is there or above.
double NeededBend(const Eigen::Matrix3Xd& p, int joint, int child, double floor) {
    const Eigen::Vector3d bone = p.col(child) - p.col(joint);
    const double length = bone.norm();
    if (length < 1e-9 || p(1, child) >= floor) return 0;
    const double now = std::asin(std::clamp(bone.y() / length, -1.0, 1.0));
    const double goal = std::asin(std::clamp((floor - p(1, joint)) / length, -1.0, 1.0));
    return std::max(0.0, goal - now);
}

// Bends `toe` of `pose` by `angle` so `tip` rises (about the world axis across the bone
// between them), keeping its parents.
void Bend(const CharacterRig& rig, int toe, int tip, double angle, Pose& pose) {
    const mocap::Skeleton& s = *rig.skeleton;
    Eigen::Matrix3Xd p;
    PoseJointPositions(s, pose, p);
    std::vector<Eigen::Quaterniond> world;
    PoseJointRotations(s, pose, world);
    const Eigen::Vector3d bone = p.col(tip) - p.col(toe);
    Eigen::Vector3d axis = bone.cross(Eigen::Vector3d::UnitY());
    if (axis.norm() < 1e-9) return;
    axis.normalize();
    // Rotating the bone about bone x up turns it towards up.
    const Eigen::Quaterniond lift(Eigen::AngleAxisd(angle, axis));
    const Eigen::Quaterniond parent = world[static_cast<size_t>(s.parent(toe))];
    Eigen::Quaterniond& local = pose.rotations[static_cast<size_t>(toe)];
    local = (parent.conjugate() * lift * parent * local).normalized();
}

}  // namespace

namespace {

// Bends `joint` wherever `child` goes under `floor`, eased over `ease` frames either side;
// returns the frames bent.
int LiftBelow(const CharacterRig& rig, int joint, int child, double floor,
              std::vector<SynthFrame>& frames, int ease) {
    const int n = static_cast<int>(frames.size());
    std::vector<double> need(static_cast<size_t>(n), 0);
    Eigen::Matrix3Xd p;
    for (int f = 0; f < n; ++f) {
        PoseJointPositions(*rig.skeleton, frames[static_cast<size_t>(f)].pose, p);
        need[static_cast<size_t>(f)] = NeededBend(p, joint, child, floor);
    }
    // Each frame's bend is the largest its neighbours need, eased by their distance: the
    // point is never under and the joint never snaps.
    int bent = 0;
    for (int f = 0; f < n; ++f) {
        double bend = 0;
        for (int k = -ease; k <= ease; ++k) {
            const int g = std::clamp(f + k, 0, n - 1);
            bend =
                std::max(bend, (1.0 - std::abs(k) / (ease + 1.0)) * need[static_cast<size_t>(g)]);
        }
        if (bend <= 0) continue;
        Bend(rig, joint, child, bend, frames[static_cast<size_t>(f)].pose);
        ++bent;
    }
    return bent;
}

}  // namespace

int LiftToeTips(const CharacterRig& rig, std::vector<SynthFrame>& frames, int ease_frames) {
    const mocap::Skeleton& s = *rig.skeleton;
    // The ball of the foot kept 12 mm above the floor (a body's thinnest sole and the mesh's
    // error), by the ankle; then the tips on it, by the toes.
    const double ball = 0.012 / rig.unit_to_m;
    int bent = 0;
    for (int side = 0; side < 2; ++side) {
        const int ankle = rig.ankle[static_cast<size_t>(side)],
                  toe = rig.toe[static_cast<size_t>(side)];
        int frames_bent = LiftBelow(rig, ankle, toe, ball, frames, ease_frames);
        for (int tip : s.Children(toe)) {
            if (s.is_end_site(tip))
                frames_bent =
                    std::max(frames_bent, LiftBelow(rig, toe, tip, 0, frames, ease_frames));
        }
        bent += frames_bent;
    }
    return bent;
}

}  // namespace mocapnav::synthesis
