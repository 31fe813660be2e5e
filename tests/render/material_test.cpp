// Obstacle materials: creases found where faces meet at an angle and not along a face's
// diagonal; a grain that averages to the base colour and fades under a large footprint; worn
// bands that lighten a crease by the wear and shrink with distance.

#include <cmath>

#include <gtest/gtest.h>

#include "render/material.h"
#include "render/render_test_scenes.h"
#include "render/render_world.h"

namespace mocapnav::render {
namespace {

Mesh Cube() { return testing::BoxMesh({0, 0, 0.5f}, {1, 1, 1}, {0.5f, 0.5f, 0.5f}); }

TEST(MeshCreases, AreTheCubesEdgesAndNotItsFaceDiagonals) {
    const Mesh cube = Cube();
    const MeshCreases creases(cube);
    for (unsigned t = 0; t < cube.triangles.size(); ++t) {
        int n = 0;
        for (int e = 0; e < 3; ++e) n += creases.IsCrease(t, e);
        EXPECT_EQ(n, 2) << "triangle " << t;  // two box edges; the third is the diagonal
    }
    // A point in the middle of the top face (triangles 2 and 3 in BoxMesh's order; 3 holds
    // the x = 0.5 edge) is half a metre from the nearest crease; one 1 cm from that edge is
    // 1 cm off.
    for (unsigned t : {2u, 3u}) {
        const float centre = creases.Distance(t, {0, 0, 1});
        EXPECT_NEAR(centre, 0.5f, 0.02f);  // the triangle's own two creases
    }
    float near = 1e9f;
    for (unsigned t : {2u, 3u}) near = std::min(near, creases.Distance(t, {0.49f, 0.1f, 1}));
    EXPECT_NEAR(near, 0.01f, 1e-4f);
}

TEST(MeshCreases, AFlatSplitQuadHasOnlyItsOutline) {
    Mesh quad;
    quad.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    quad.triangles = {{0, 1, 2}, {0, 2, 3}};
    const MeshCreases creases(quad);
    EXPECT_TRUE(creases.IsCrease(0, 0));   // 0-1: open
    EXPECT_FALSE(creases.IsCrease(0, 2));  // 2-0: the shared diagonal
    EXPECT_FALSE(creases.IsCrease(1, 0));  // 0-2: the same diagonal
    EXPECT_NEAR(creases.Distance(0, {0.5f, 0.5f, 0}), 0.5f, 1e-5f);
}

TEST(GrainNoise, AveragesToZeroVariesAndFadesUnderALargeFootprint) {
    double sum = 0, sum_sq = 0;
    const int n = 4000;
    for (int i = 0; i < n; ++i) {
        const Eigen::Vector3f p(0.0137f * static_cast<float>(i),
                                0.3f + 0.0071f * static_cast<float>(i % 97),
                                0.011f * static_cast<float>(i % 13));
        const double g = static_cast<double>(GrainNoise(p, 0.05f, 0));
        EXPECT_LE(std::abs(g), 1.0);
        sum += g;
        sum_sq += g * g;
    }
    const double mean = sum / n, sd = std::sqrt(sum_sq / n - mean * mean);
    EXPECT_LT(std::abs(mean), 0.05);
    EXPECT_GT(sd, 0.1);
    // Seen from far enough that a pixel spans the grain twice over, it is its mean.
    EXPECT_EQ(GrainNoise({0.3f, 0.2f, 0.1f}, 0.05f, 0.1f), 0.0f);
    // The same point gives the same value (it is fixed in space).
    EXPECT_EQ(GrainNoise({0.3f, 0.2f, 0.1f}, 0.05f, 0), GrainNoise({0.3f, 0.2f, 0.1f}, 0.05f, 0));
}

TEST(MaterialAlbedo, LightensACreaseByTheWearAndNotTheFaces) {
    const Mesh cube = Cube();
    const MeshCreases creases(cube);
    Material worn;
    worn.edge_wear = 0.2f;
    const Rgb base(0.5f, 0.4f, 0.3f);
    // On the crease, a small footprint: the full wear.
    const Rgb on = MaterialAlbedo(base, worn, creases, 3, {0.5f, 0.0f, 1}, 1e-4f);
    EXPECT_NEAR(on.x(), 0.5f * 1.2f, 1e-4f);
    // In the face (on its diagonal, which is no crease): the base colour.
    const Rgb off = MaterialAlbedo(base, worn, creases, 3, {0.1f, 0.1f, 1}, 1e-4f);
    EXPECT_NEAR(off.x(), 0.5f, 1e-6f);
    // A pixel 10 cm wide over the crease sees the 2.4 cm band as 24% of itself.
    const Rgb far = MaterialAlbedo(base, worn, creases, 3, {0.5f, 0.0f, 1}, 0.1f);
    EXPECT_NEAR(far.x(), 0.5f * (1 + 0.2f * 0.24f), 1e-3f);
}

TEST(MaterialAlbedo, AFlatMeshKeepsItsColourInTheWorld) {
    StaticWorld w = testing::PlainFloor(0.5f);
    w.meshes.push_back(Cube());
    Mesh worn = Cube();
    worn.material.edge_wear = 0.2f;
    worn.material.grain = 0.08f;
    for (auto& v : worn.vertices) v.x() += 3;
    w.meshes.push_back(worn);
    const RenderWorld world(testing::TestDevice(), w);
    // Geometry 1 is the flat cube, 2 the worn one (0 is the floor).
    EXPECT_EQ(world.Albedo(RenderWorld::kStaticInstance, 1, 3, {0.5f, 0, 1}),
              Rgb(0.5f, 0.5f, 0.5f));
    const Rgb edge = world.Albedo(RenderWorld::kStaticInstance, 2, 3, {3.5f, 0, 1}, 1e-4f);
    EXPECT_GT(edge.x(), 0.5f * 1.1f);
}

}  // namespace
}  // namespace mocapnav::render
