#include "synthesis/passes/arm_clearance.h"

#include <algorithm>
#include <cmath>

#include "synthesis/passes/arm_turning.h"
#include "synthesis/passes/obstacle_distance.h"

namespace mocapnav::synthesis {
namespace {

// Where an arm comes closest to an obstacle's side: the point on a capsule's axis (file frame),
// the clearance of its capsule (m), and the horizontal direction away from the obstacle (scene
// frame). `side` is false when nothing is near, or the nearest obstacle is above or below.
Approach Closest(const CharacterRig& rig, const Arm& arm, const Eigen::Matrix3Xd& p,
                 const ObstacleIndex& index, double margin) {
    Approach out;
    const Eigen::Vector3d shoulder = ScenePoint(rig, p.col(arm.shoulder));
    double reach = 0;
    for (const BodyCapsule& c : arm.capsules)
        reach = std::max(reach, (ScenePoint(rig, p.col(c.to)) - shoulder).norm() + c.radius_m);
    const scene::Obstacle* nearest = nullptr;
    Eigen::Vector3d at = Eigen::Vector3d::Zero();
    for (const scene::Obstacle* near : index.Near(shoulder, shoulder, reach + margin)) {
        const scene::Obstacle& o = *near;
        if (index.Distance(o, shoulder, reach + margin) > reach + margin) continue;
        for (const BodyCapsule& c : arm.capsules) {
            const Eigen::Vector3d a = p.col(c.from), b = p.col(c.to);
            const double length = (ScenePoint(rig, b) - ScenePoint(rig, a)).norm();
            const int steps = std::max(1, static_cast<int>(std::ceil(length / 0.02)));
            for (int k = 0; k <= steps; ++k) {
                const Eigen::Vector3d q = a + (b - a) * (static_cast<double>(k) / steps);
                const Eigen::Vector3d qs = ScenePoint(rig, q);
                const double d = index.Distance(o, qs, c.radius_m + margin) - c.radius_m;
                if (d >= out.clearance_m) continue;
                out.clearance_m = d;
                out.point = q;
                at = qs;
                nearest = &o;
            }
        }
    }
    if (!nearest || out.clearance_m >= margin) return out;
    out.away = SideAway(index, *nearest, at);
    out.side = !out.away.isZero();
    return out;
}

}  // namespace

ArmClearanceReport KeepArmsClear(const CharacterRig& rig, const scene::Scene& scene,
                                 std::vector<SynthFrame>& frames, double fps,
                                 const ArmClearanceParams& params) {
    ArmClearanceReport report;
    if (scene.obstacles.empty() || frames.empty()) return report;
    const int ease = std::max(2, static_cast<int>(std::lround(params.ease_s * fps)));
    const ObstacleIndex index(scene);
    for (const Arm& arm : ArmsOf(rig)) {
        const ClosestFn closest = [&](const Eigen::Matrix3Xd& p) {
            return Closest(rig, arm, p, index, params.margin_m);
        };
        report.frames_turned +=
            TurnArmsAway(rig, arm, closest, frames, ease, params.margin_m, report.largest_turn_rad);
    }
    return report;
}

}  // namespace mocapnav::synthesis
