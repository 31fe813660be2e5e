#pragma once
// The character's skinned body: its mesh built once in the bind pose, then deformed to every
// frame by dual-quaternion skinning. Knows nothing of the renderer: a frame is vertices and
// their normals, the triangles stay those of mesh().

#include <vector>

#include <Eigen/Core>

#include "body/body_mesh.h"
#include "body/body_pieces.h"
#include "mocap/clip.h"

namespace mocapnav::body {

class SkinnedBody {
  public:
    SkinnedBody(BodyPlan plan, BodyMesh mesh);
    // The body of a clip's skeleton (mapped as `parts`), bound in its rest pose when that
    // stands, else in the clip's first frame.
    static SkinnedBody Of(const mocap::Clip& clip, const mocap::BodyPartMap& parts,
                          const BodyMeshSettings& settings = {});

    // The surface at one frame's joint transforms.
    void Pose(const mocap::JointTransforms& frame, std::vector<Eigen::Vector3f>& vertices) const;
    // Area-weighted vertex normals of a posed surface.
    void Normals(const std::vector<Eigen::Vector3f>& vertices,
                 std::vector<Eigen::Vector3f>& normals) const;
    // The pieces moved rigidly by their joints: the posed body's parts.
    std::vector<BodyPiece> PosePieces(const mocap::JointTransforms& frame) const;

    const BodyMesh& mesh() const { return mesh_; }
    const BodyPlan& plan() const { return plan_; }

  private:
    // Each joint's rigid motion from the bind pose to this frame.
    std::vector<Eigen::Isometry3d> JointMotions(const mocap::JointTransforms& frame) const;

    BodyPlan plan_;
    BodyMesh mesh_;
};

}  // namespace mocapnav::body
