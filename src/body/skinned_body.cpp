#include "body/skinned_body.h"

#include "body/dual_quaternion.h"
#include "core/error.h"

namespace mocapnav::body {

SkinnedBody::SkinnedBody(BodyPlan plan, BodyMesh mesh)
    : plan_(std::move(plan)), mesh_(std::move(mesh)) {}

SkinnedBody SkinnedBody::Of(const mocap::Clip& clip, const mocap::BodyPartMap& parts,
                            const BodyMeshSettings& settings) {
    const mocap::JointTransforms bind = ComputeBindPose(*clip.skeleton, parts, clip.SceneFromFile(),
                                                        clip.num_frames() ? clip.row(0) : nullptr);
    BodyPlan plan = PlanBody(*clip.skeleton, parts, bind, StandingHeights(clip));
    BodyMesh mesh = BuildBodyMesh(plan, settings);
    return {std::move(plan), std::move(mesh)};
}

std::vector<Eigen::Isometry3d> SkinnedBody::JointMotions(
    const mocap::JointTransforms& frame) const {
    const auto n = plan_.bind.rotation.size();
    if (frame.rotation.size() != n)
        throw core::InternalError("body: a frame's joints are not the body's skeleton's");
    std::vector<Eigen::Isometry3d> out(n);
    for (size_t j = 0; j < n; ++j) {
        const auto jj = static_cast<long>(j);
        const Eigen::Quaterniond q = frame.rotation[j] * plan_.bind.rotation[j].conjugate();
        out[j] = Eigen::Isometry3d::Identity();
        out[j].linear() = q.toRotationMatrix();
        out[j].translation() = frame.position.col(jj) - q * plan_.bind.position.col(jj);
    }
    return out;
}

void SkinnedBody::Pose(const mocap::JointTransforms& frame,
                       std::vector<Eigen::Vector3f>& vertices) const {
    const std::vector<Eigen::Isometry3d> motions = JointMotions(frame);
    std::vector<DualQuaternion> dq(motions.size());
    for (size_t j = 0; j < motions.size(); ++j) {
        dq[j] = DualQuaternion::FromRigid(Eigen::Quaterniond(motions[j].linear()).cast<float>(),
                                          motions[j].translation().cast<float>());
    }
    vertices.resize(mesh_.vertices.size());
    for (size_t i = 0; i < mesh_.vertices.size(); ++i) {
        const SkinWeights& w = mesh_.weights[i];
        DualQuaternion blend = dq[static_cast<size_t>(w.joint[0])];
        blend.real *= w.weight[0];
        blend.dual *= w.weight[0];
        for (size_t k = 1; k < 4 && w.weight[k] > 0; ++k)
            blend.AddWeighted(dq[static_cast<size_t>(w.joint[k])], w.weight[k]);
        vertices[i] = mesh_.vertices[i];
        blend.Apply(vertices[i]);
    }
}

void SkinnedBody::Normals(const std::vector<Eigen::Vector3f>& vertices,
                          std::vector<Eigen::Vector3f>& normals) const {
    normals.assign(vertices.size(), Eigen::Vector3f::Zero());
    for (const Eigen::Vector3i& t : mesh_.triangles) {
        const auto a = static_cast<size_t>(t[0]), b = static_cast<size_t>(t[1]),
                   c = static_cast<size_t>(t[2]);
        // The cross product's length is twice the area: the sum weights by area.
        const Eigen::Vector3f n = (vertices[b] - vertices[a]).cross(vertices[c] - vertices[a]);
        normals[a] += n, normals[b] += n, normals[c] += n;
    }
    for (Eigen::Vector3f& n : normals) {
        const float len = n.norm();
        n = len > 1e-20f ? Eigen::Vector3f(n / len) : Eigen::Vector3f::UnitZ();
    }
}

std::vector<BodyPiece> SkinnedBody::PosePieces(const mocap::JointTransforms& frame) const {
    const std::vector<Eigen::Isometry3d> motions = JointMotions(frame);
    std::vector<BodyPiece> out = plan_.pieces;
    for (BodyPiece& p : out) {
        const Eigen::Isometry3d& m = motions[static_cast<size_t>(p.joint)];
        p.a = m * p.a;
        p.b = m * p.b;
    }
    return out;
}

}  // namespace mocapnav::body
