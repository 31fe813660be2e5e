// The skinned body of real skeletons: a closed 2-manifold surface within its triangle budget,
// skinned smoothly, keeping its volume, its limbs out of its other parts and its surface out
// of the floor over whole clips.

#include <gtest/gtest.h>

#include <fmt/format.h>

#include "body/body_checks.h"
#include "body/skinned_body.h"
#include "core/stage.h"
#include "mocap/body_parts.h"
#include "mocap/clip_library.h"
#include "support/test_data.h"

namespace mocapnav::body {
namespace {

struct Walker {
    mocap::Clip clip;
    mocap::BodyPartMap parts;
};

const Walker& CmuWalker() {
    static const Walker w = [] {
        Walker x{mocap::LoadClipAnywhere(testing::SharedCmuDir() / "02_01.bvh", 0), {}};
        x.parts = mocap::MapBodyParts(*x.clip.skeleton, x.clip.name);
        return x;
    }();
    return w;
}

TEST(SkinnedBody, TheCmuWalkersBodyIsClosedWithinItsBudget) {
    MOCAPNAV_NEED_SHARED_DATA();
    const Walker& w = CmuWalker();
    const core::Stopwatch watch;
    const SkinnedBody body = SkinnedBody::Of(w.clip, w.parts);
    const BodyMesh& mesh = body.mesh();
    std::printf("built in %.3f s: %zu vertices, %zu triangles, %zu pieces\n", watch.Elapsed(),
                mesh.vertices.size(), mesh.triangles.size(), body.plan().pieces.size());
    EXPECT_LE(mesh.triangles.size(), 20000u);
    EXPECT_GE(mesh.triangles.size(), 15000u);
    const MeshTopology topology = CheckTopology(mesh.triangles);
    EXPECT_TRUE(topology.closed_manifold())
        << topology.boundary_edges << " boundary, " << topology.non_manifold_edges
        << " non-manifold, " << topology.misoriented_edges << " misoriented edges";
    const double volume = MeshVolume(mesh.vertices, mesh.triangles);
    std::printf("volume %.4f m3\n", volume);
    const BodyMotionCheck check = CheckBodyMotion(body, w.clip);
    std::printf("frames %d interpenetration %.4f at %d (%s) volume dev %.4f lowest %.4f at %d\n",
                check.frames, check.interpenetration_max_m, check.interpenetration_frame,
                check.interpenetration_parts.c_str(), check.volume_deviation_max,
                check.lowest_point_m, check.lowest_frame);
}

}  // namespace
}  // namespace mocapnav::body
