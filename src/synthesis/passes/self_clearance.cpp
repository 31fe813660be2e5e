#include "synthesis/passes/self_clearance.h"

#include <algorithm>
#include <cmath>

#include "body/body_checks.h"
#include "body/body_pieces.h"
#include "synthesis/passes/arm_turning.h"

namespace mocapnav::synthesis {
namespace {

// The body's pieces of one arm against the rest, posed from joint positions alone.
class ArmAgainstBody {
  public:
    ArmAgainstBody(const CharacterRig& rig, const body::BodyPlan& plan, int shoulder)
        : plan_(plan), scene_from_file_(rig.SceneFromFile()) {
        const mocap::Skeleton& s = *rig.skeleton;
        for (size_t i = 0; i < plan.pieces.size(); ++i) {
            const body::BodyPiece& p = plan.pieces[i];
            if (p.from == p.to) continue;  // the head's: an arm turned out does not reach it
            const bool arm = p.is_limb() && p.region <= body::Region::kHand;
            if (arm && s.IsAncestorOrSelf(shoulder, p.joint)) {
                arm_.push_back(i);
                owns_upper_arm_ =
                    owns_upper_arm_ || (p.region == body::Region::kUpperArm && p.from == shoulder);
            } else {
                rest_.push_back(i);
            }
        }
    }
    bool valid() const { return owns_upper_arm_; }

    Approach Closest(const Eigen::Matrix3Xd& p, double margin) const {
        Approach out;
        std::vector<body::BodyPiece> posed = plan_.pieces;
        for (size_t i : arm_) Pose(p, posed[i]);
        for (size_t k : rest_) Pose(p, posed[k]);
        // The deepest overlap sets how far; every overlap, by its depth, which way: an arm
        // between a thigh and the hips turns out of both, not from one into the other.
        double deepest = -margin;
        Eigen::Vector3d way = Eigen::Vector3d::Zero();
        for (size_t i : arm_) {
            for (size_t k : rest_) {
                if (body::PiecesJoin(posed[i], posed[k], plan_.parents)) continue;
                double s = 0, t = 0;
                const double overlap = body::PieceOverlap(posed[i], posed[k], &s, &t);
                if (overlap <= -margin) continue;
                const Eigen::Vector3d on_arm = posed[i].a + s * (posed[i].b - posed[i].a);
                const Eigen::Vector3d away = on_arm - (posed[k].a + t * (posed[k].b - posed[k].a));
                if (away.norm() < 1e-6) continue;
                way += (overlap + margin) * away.normalized();
                if (overlap <= deepest) continue;
                deepest = overlap;
                out.point = scene_from_file_.inverse() * on_arm;
                out.clearance_m = -overlap;
            }
        }
        if (way.norm() < 1e-9) return Approach{};
        out.side = true;
        out.away = way.normalized();
        return out;
    }

  private:
    // A piece carried rigidly by its joints: its ends where its joints are now (scene frame),
    // an end short of its joint (an End Site's) as far short along the bone.
    void Pose(const Eigen::Matrix3Xd& p, body::BodyPiece& piece) const {
        const Eigen::Vector3d from = scene_from_file_ * Eigen::Vector3d(p.col(piece.from)),
                              to = scene_from_file_ * Eigen::Vector3d(p.col(piece.to));
        const Eigen::Vector3d bind_from = plan_.bind.position.col(piece.from),
                              bind_to = plan_.bind.position.col(piece.to);
        const double bone = (bind_to - bind_from).norm();
        const double frac = bone > 1e-9 ? (piece.b - piece.a).norm() / bone : 1.0;
        piece.a = from;
        piece.b = from + frac * (to - from);
    }

    const body::BodyPlan& plan_;
    const Eigen::Affine3d scene_from_file_;
    std::vector<size_t> arm_, rest_;
    bool owns_upper_arm_ = false;
};

}  // namespace

SelfClearanceReport KeepArmsOffTheBody(const CharacterRig& rig, std::vector<SynthFrame>& frames,
                                       double fps, double margin_m) {
    SelfClearanceReport report;
    if (frames.empty()) return report;
    const mocap::Skeleton& s = *rig.skeleton;
    const body::BodyPlan plan = body::PlanBody(
        s, rig.parts, body::ComputeBindPose(s, rig.parts, rig.SceneFromFile(), nullptr));
    const int ease = std::max(2, static_cast<int>(std::lround(0.3 * fps)));
    for (const Arm& arm : ArmsOf(rig)) {
        const ArmAgainstBody against(rig, plan, arm.shoulder);
        if (!against.valid()) continue;
        const ClosestFn closest = [&](const Eigen::Matrix3Xd& p) {
            return against.Closest(p, margin_m);
        };
        report.frames_turned +=
            TurnArmsAway(rig, arm, closest, frames, ease, margin_m, report.largest_turn_rad);
    }
    return report;
}

}  // namespace mocapnav::synthesis
