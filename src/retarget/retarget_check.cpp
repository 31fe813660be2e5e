#include "retarget/retarget_check.h"

#include <algorithm>
#include <cmath>

#include "mocap/forward_kinematics.h"

namespace mocapnav::retarget {
namespace {

using Eigen::Vector3d;
using mocap::BodyPart;

constexpr BodyPart kHip[2] = {BodyPart::kLeftHip, BodyPart::kRightHip};
constexpr BodyPart kKnee[2] = {BodyPart::kLeftKnee, BodyPart::kRightKnee};
constexpr BodyPart kAnkle[2] = {BodyPart::kLeftFoot, BodyPart::kRightFoot};

// How far forwards (+) or backwards (-) the knee stands off the hip-ankle line, relative to
// the pelvis' facing (the hips' left x up); 0 when the leg is nearly straight.
double KneeBend(const mocap::JointPositions& p, const mocap::BodyPartMap& parts, int f, int side) {
    const Vector3d h = p.At(f, parts[kHip[side]]), k = p.At(f, parts[kKnee[side]]),
                   a = p.At(f, parts[kAnkle[side]]);
    const Vector3d left = p.At(f, parts[BodyPart::kLeftHip]) - p.At(f, parts[BodyPart::kRightHip]);
    const Vector3d line = (a - h).normalized();
    const Vector3d off = (k - h) - (k - h).dot(line) * line;
    if (off.norm() < 0.1 * (k - h).norm()) return 0;  // under ~12 degrees of flexion
    return off.dot(left.cross(Vector3d::UnitZ()).normalized());
}

}  // namespace

nlohmann::json RetargetCheck::ToJson() const {
    return {{"frames", frames},
            {"contact_frames", contact_frames},
            {"foot_error_contact_m", foot_error_contact_m},
            {"foot_error_max_m", foot_error_max_m},
            {"flipped_knee_frames", flipped_knee_frames}};
}

RetargetCheck CheckRetarget(const Retargeter& r, const HumanoidSkeleton& source_skeleton,
                            const mocap::Clip& source, const mocap::Clip& target) {
    const mocap::JointPositions ps = mocap::ComputeJointPositions(source);
    const mocap::JointPositions pt = mocap::ComputeJointPositions(target);
    const mocap::BodyPartMap& sp = source_skeleton.parts;
    const mocap::BodyPartMap& tp = r.target().parts;
    RetargetCheck c;
    c.frames = ps.num_frames();
    double floor = 1e300;
    for (int f = 0; f < ps.num_frames(); ++f)
        for (int side = 0; side < 2; ++side)
            floor = std::min(floor, ps.Height(f, sp[kAnkle[side]]));
    const double dt = source.frame_time_s;
    for (int f = 0; f < ps.num_frames(); ++f) {
        bool flipped = false;
        for (int side = 0; side < 2; ++side) {
            const int sa = sp[kAnkle[side]];
            const double err = (pt.At(f, tp[kAnkle[side]]) - r.TargetAnkle(ps.At(f, sa))).norm();
            c.foot_error_max_m = std::max(c.foot_error_max_m, err);
            // Planted: near its lowest height and slow (the synthesis' contact rule).
            const int g = f > 0 ? f - 1 : std::min(f + 1, ps.num_frames() - 1);
            const double speed = g == f ? 0 : (ps.At(f, sa) - ps.At(g, sa)).norm() / dt;
            if (ps.Height(f, sa) < floor + 0.05 && speed < 0.4) {
                ++c.contact_frames;
                c.foot_error_contact_m = std::max(c.foot_error_contact_m, err);
            }
            const double bs = KneeBend(ps, sp, f, side), bt = KneeBend(pt, tp, f, side);
            // Backwards by more than 1 cm where the source's is not (a leg bent sideways, as
            // in the crawl, stands within millimetres of the line either way).
            if (bt < -0.01 && bs > -0.005) flipped = true;
        }
        c.flipped_knee_frames += flipped ? 1 : 0;
    }
    return c;
}

}  // namespace mocapnav::retarget
