#include "retarget/humanoid_skeleton.h"

#include <cmath>

#include <fmt/format.h>

#include "core/error.h"
#include "mocap/bvh.h"
#include "mocap/forward_kinematics.h"
#include "mocap/structural_mapping.h"

namespace mocapnav::retarget {

std::string HumanoidSkeleton::ToString() const {
    return fmt::format("{} ({} joints, {} m per unit, {} up, mapped by {})", source,
                       skeleton->num_real_joints(), unit_to_m, up_axis == 2 ? "+Z" : "+Y",
                       parts.dialect);
}

int RestUpAxis(const mocap::Skeleton& skeleton, const mocap::BodyPartMap& parts) {
    const Eigen::Vector3d up = mocap::MeasureRestPose(skeleton, parts).up;
    if (up.isApprox(Eigen::Vector3d::UnitY())) return 1;
    if (up.isApprox(Eigen::Vector3d::UnitZ())) return 2;
    return 0;
}

HumanoidSkeleton LoadHumanoidSkeleton(const std::filesystem::path& bvh, double unit_to_m,
                                      const std::filesystem::path& joint_map) {
    HumanoidSkeleton t;
    t.source = bvh.string();
    const mocap::BvhDocument doc = mocap::ReadBvhFile(bvh);
    t.skeleton = std::make_shared<const mocap::Skeleton>(mocap::Skeleton::FromRaw(doc.root));
    const mocap::Skeleton& s = *t.skeleton;
    // The rest pose, not a motion frame: it is what the rotations are relative to.
    t.parts = mocap::MapBodyParts(s, t.source);
    if (!joint_map.empty()) mocap::ApplyJointMap(s, joint_map, t.parts);
    t.up_axis = RestUpAxis(s, t.parts);
    if (t.up_axis == 0) {
        const mocap::RestGeometry g = mocap::MeasureRestPose(s, t.parts);
        throw core::InputError(
            {t.source}, fmt::format("its rest pose stands along ({:g}, {:g}, {:g}); a skeleton to "
                                    "retarget onto must stand along +Y or +Z",
                                    g.up.x(), g.up.y(), g.up.z()));
    }
    if (!s.channels(0).has_position()) {
        throw core::InputError({t.source}, fmt::format("its root '{}' has no position channels, so "
                                                       "it cannot carry the root motion",
                                                       s.name(0)));
    }
    t.unit_to_m = unit_to_m > 0 ? unit_to_m : mocap::GuessUnitFromSkeleton(s, t.parts);
    return t;
}

HumanoidSkeleton SkeletonOfClip(const mocap::Clip& clip, const std::string& source) {
    HumanoidSkeleton h;
    h.source = source;
    h.skeleton = clip.skeleton;
    h.unit_to_m = clip.unit_to_m;
    h.up_axis = clip.up_axis;
    std::vector<Eigen::Vector3d> pose;
    if (clip.num_frames() > 0) {
        Eigen::Matrix3Xd p(3, clip.skeleton->num_joints());
        Eigen::Affine3d file = Eigen::Affine3d::Identity();
        mocap::ComputeFramePositions(*clip.skeleton, clip.row(0), file, p);
        for (int j = 0; j < p.cols(); ++j) pose.push_back(p.col(j));
    }
    h.parts = mocap::MapBodyParts(*clip.skeleton, source, mocap::BuiltinDialects(),
                                  pose.empty() ? nullptr : &pose);
    return h;
}

}  // namespace mocapnav::retarget
