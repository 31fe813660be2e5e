// The obstacle index the body's queries go through: it must find what a look at every obstacle
// and every triangle finds, on generated clutter.

#include <gtest/gtest.h>

#include <random>

#include "scene/floor_grid.h"
#include "synthesis/passes/obstacle_distance.h"

namespace mocapnav::synthesis {
namespace {

// A mesh of `n` random small triangles in a 10 x 10 x 2 m box.
scene::TriangleMesh Clutter(int n, std::mt19937& rng) {
    std::uniform_real_distribution<double> at(-5, 5), up(0, 2), near(-0.3, 0.3);
    scene::TriangleMesh mesh;
    for (int t = 0; t < n; ++t) {
        const Eigen::Vector3d c(at(rng), at(rng), up(rng));
        for (int k = 0; k < 3; ++k)
            mesh.vertices.push_back(c + Eigen::Vector3d(near(rng), near(rng), near(rng)));
        mesh.triangles.push_back({3 * t, 3 * t + 1, 3 * t + 2});
    }
    return mesh;
}

TEST(TriangleTree, FindsTheNearestTriangleAsALookAtEveryOneDoes) {
    std::mt19937 rng(5);
    scene::Scene scene;
    scene::Obstacle o;
    o.kind = scene::Obstacle::Kind::kMesh;
    o.mesh = Clutter(3000, rng);
    scene.obstacles.push_back(o);
    const TriangleTree tree(scene.obstacles[0].mesh);
    const ObstacleIndex index(scene);
    std::uniform_real_distribution<double> at(-6, 6), up(-0.5, 2.5);
    int within = 0;
    for (int i = 0; i < 2000; ++i) {
        const Eigen::Vector3d p(at(rng), at(rng), up(rng));
        const double every = ObstacleDistance(scene.obstacles[0], p, 1e300);
        for (const double reach : {0.05, 0.3, 2.0}) {
            const double d = tree.Distance(p, reach);
            if (every <= reach) {
                EXPECT_EQ(d, every) << "point " << i << " reach " << reach;
                ++within;
            } else {
                EXPECT_GT(d, reach) << "point " << i << " reach " << reach;
            }
            EXPECT_EQ(index.Distance(scene.obstacles[0], p, reach) <= reach, every <= reach);
        }
    }
    EXPECT_GT(within, 1000);  // the points test both sides of each reach
}

TEST(ObstacleIndex, NearFindsEveryObstacleWhoseBoundsComeWithinReach) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> at(-40, 40), size(0.1, 3.0), yaw(0, 3.14);
    scene::Scene scene;
    for (int i = 0; i < 2000; ++i) {
        scene::Obstacle o;
        o.center = {at(rng), at(rng), 1.0};
        o.size = {size(rng), size(rng), 2.0};
        o.yaw_rad = yaw(rng);
        scene.obstacles.push_back(o);
    }
    scene::Obstacle slab;  // over more cells than the grid keeps per item
    slab.center = {0, 0, 3};
    slab.size = {90, 90, 0.2};
    scene.obstacles.push_back(slab);
    const ObstacleIndex index(scene);
    std::uniform_real_distribution<double> where(-45, 45), reach(0, 3);
    for (int q = 0; q < 500; ++q) {
        const Eigen::Vector3d lo(where(rng), where(rng), 0), hi = lo + Eigen::Vector3d(1, 0.5, 1.8);
        const double r = reach(rng);
        const auto near = index.Near(lo, hi, r);
        // Every obstacle with a point within r of the box [lo, hi] is among them.
        for (const scene::Obstacle& o : scene.obstacles) {
            const Eigen::Vector3d closest = o.center.cwiseMax(lo).cwiseMin(hi);
            if (ObstacleDistance(o, closest, r) > r) continue;
            EXPECT_NE(std::find(near.begin(), near.end(), &o), near.end()) << "query " << q;
        }
        EXPECT_TRUE(std::is_sorted(near.begin(), near.end()));
    }
}

TEST(FloorGrid, QueriesReturnEveryItemTheirRegionMeetsOnceInOrder) {
    scene::FloorGrid grid(0.5);
    grid.Insert(0, {0, 0}, {0.2, 0.2});
    grid.Insert(1, {-100, -100}, {100, 100});  // kept aside: over kMostCells cells
    grid.Insert(2, {3, 3}, {4.2, 3.1});
    std::vector<int> out;
    grid.Insert(3, {-20, -20}, {-10, -10});  // 441 cells: queries below look cell by cell
    grid.Query({0.1, 0.1}, {0.1, 0.1}, out);
    EXPECT_EQ(out, (std::vector<int>{0, 1}));
    grid.Query({3.9, 2.0}, {5, 3.0}, out);
    EXPECT_EQ(out, (std::vector<int>{1, 2}));
    grid.Query({-1000, -1000}, {1000, 1000}, out);  // wider than the grid: all of them
    EXPECT_EQ(out, (std::vector<int>{0, 1, 2, 3}));
}

}  // namespace
}  // namespace mocapnav::synthesis
