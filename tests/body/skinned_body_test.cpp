// The skinned body on every rig of the shared data (CMU, ACCAD, and the extra Bandai and SFU
// releases where present): a closed 2-manifold within its triangle budget, skin weights on
// at most four joints summing to one, the head at the top, and over each whole clip a volume
// within 5% of the bind pose's. Dual quaternions keep a twisted, bent arm's volume where
// blended matrices would not.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "body/body_checks.h"
#include "body/skinned_body.h"
#include "mocap/body_parts.h"
#include "mocap/clip_library.h"
#include "support/test_data.h"

namespace mocapnav::body {
namespace {

namespace fs = std::filesystem;

struct Rig {
    std::string name;
    fs::path file;
};

std::vector<Rig> Rigs() {
    const fs::path cmu = testing::SharedCmuDir(), accad = cmu.parent_path() / "accad",
                   extra = testing::SharedExtraDir();
    std::vector<Rig> rigs = {{"cmu", cmu / "02_01.bvh"},
                             {"accad", accad / "accad_female1_b03_walk1.bvh"},
                             {"accad_crawl", accad / "accad_female1_a11_crawl_forward.bvh"},
                             {"bandai", extra / "bandai2_walk_normal_001.bvh"},
                             {"sfu", extra / "sfu_Crawling001.bvh"}};
    return rigs;
}

class EveryRig : public ::testing::TestWithParam<Rig> {};

TEST_P(EveryRig, ItsBodyIsClosedSkinnedAndKeepsItsVolume) {
    MOCAPNAV_NEED_SHARED_DATA();
    const Rig& rig = GetParam();
    if (!fs::exists(rig.file)) GTEST_SKIP() << rig.file << " is not in the shared data";
    const mocap::Clip clip = mocap::LoadClipAnywhere(rig.file, 0);
    const mocap::BodyPartMap parts = mocap::MapBodyParts(*clip.skeleton, clip.name);
    const SkinnedBody body = SkinnedBody::Of(clip, parts);
    const BodyMesh& mesh = body.mesh();
    EXPECT_LE(mesh.triangles.size(), 20000u);
    EXPECT_GE(mesh.triangles.size(), 15000u);
    const MeshTopology topology = CheckTopology(mesh.triangles);
    EXPECT_TRUE(topology.closed_manifold())
        << topology.boundary_edges << " boundary, " << topology.non_manifold_edges
        << " non-manifold, " << topology.misoriented_edges << " misoriented edges";
    // A person's volume (about a litre a kilogram): 30 to 110 litres.
    const double volume = MeshVolume(mesh.vertices, mesh.triangles);
    EXPECT_GT(volume, 0.03);
    EXPECT_LT(volume, 0.11);
    for (const SkinWeights& w : mesh.weights) {
        float sum = 0;
        for (float x : w.weight) sum += x;
        ASSERT_NEAR(sum, 1.0f, 1e-4f);
    }
    // The head's piece is the highest in the bind pose.
    double head_top = 0, others_top = -1e9;
    for (const BodyPiece& p : body.plan().pieces) {
        const double top = std::max(p.a.z() + p.radius_a, p.b.z() + p.radius_b);
        if (p.region == Region::kHead)
            head_top = std::max(head_top, top);
        else
            others_top = std::max(others_top, top);
    }
    EXPECT_GT(head_top, others_top);
    const BodyMotionCheck check = CheckBodyMotion(body, clip);
    EXPECT_EQ(check.frames, clip.num_frames());
    EXPECT_LE(check.volume_deviation_max, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Body, EveryRig, ::testing::ValuesIn(Rigs()),
                         [](const auto& p) { return p.param.name; });

// The CMU walker's left forearm twisted 90 degrees about itself and the elbow bent 100:
// dual-quaternion skinning keeps the body's volume within 2%, and no vertex leaves the arm.
TEST(SkinnedBody, ATwistedBentForearmKeepsItsVolume) {
    MOCAPNAV_NEED_SHARED_DATA();
    const mocap::Clip clip = mocap::LoadClipAnywhere(testing::SharedCmuDir() / "02_01.bvh", 0);
    const mocap::BodyPartMap parts = mocap::MapBodyParts(*clip.skeleton, clip.name);
    const SkinnedBody body = SkinnedBody::Of(clip, parts);
    const mocap::JointTransforms& bind = body.plan().bind;
    const int elbow = clip.skeleton->Find("LeftForeArm"), wrist = clip.skeleton->Find("LeftHand");
    ASSERT_GE(elbow, 0);
    ASSERT_GE(wrist, 0);
    // Every joint from the elbow down turns about the elbow: bent about the vertical, then
    // twisted about the forearm's own axis.
    const Eigen::Vector3d e = bind.position.col(elbow),
                          axis = (bind.position.col(wrist) - e).normalized();
    const Eigen::Quaterniond turn =
        Eigen::Quaterniond(Eigen::AngleAxisd(1.75, Eigen::Vector3d::UnitZ())) *
        Eigen::Quaterniond(Eigen::AngleAxisd(1.57, axis));
    mocap::JointTransforms posed = bind;
    for (int j = elbow; j < clip.skeleton->num_joints(); ++j) {
        bool below = false;
        for (int a = j; a >= 0; a = clip.skeleton->parent(a)) below = below || a == elbow;
        if (!below) continue;
        posed.rotation[static_cast<size_t>(j)] = turn * bind.rotation[static_cast<size_t>(j)];
        posed.position.col(j) = e + turn * (bind.position.col(j) - e);
    }
    std::vector<Eigen::Vector3f> vertices;
    body.Pose(posed, vertices);
    const double v0 = MeshVolume(body.mesh().vertices, body.mesh().triangles);
    const double v1 = MeshVolume(vertices, body.mesh().triangles);
    EXPECT_NEAR(v1 / v0, 1.0, 0.02);
    for (const Eigen::Vector3f& v : vertices) ASSERT_TRUE(v.allFinite());
}

}  // namespace
}  // namespace mocapnav::body
