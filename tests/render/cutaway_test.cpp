// The cut-away view: a slab over a lying figure hides it from a camera above; cut away, the
// figure shows through a porthole, the slab's section and rim are drawn, and the visible share
// of the figure's silhouette says so.

#include <gtest/gtest.h>

#include "render/character_view.h"
#include "render/cutaway.h"
#include "render/render_world.h"
#include "render/renderer.h"
#include "render/single_rays.h"
#include "render_test_scenes.h"

namespace mocapnav::render {
namespace {

using testing::TestDevice;

struct SlabScene {
    std::unique_ptr<RenderWorld> world;
    Camera camera;
};

// A red figure lying along x at 0.15 m under a slab from 0.5 to 0.6 m, seen from 3 m back
// and 2.5 m up.
SlabScene Make() {
    StaticWorld w = testing::PlainFloor(0.5f);
    Mesh slab = testing::BoxMesh({0, 0, 0.55f}, {3, 2, 0.1f}, {0.8f, 0.7f, 0.5f});
    slab.cutaway = true;
    w.meshes.push_back(slab);
    SlabScene s{std::make_unique<RenderWorld>(TestDevice(), w), {}};
    DynamicShapes figure;
    figure.capsules.push_back(
        {{-0.8f, 0, 0.15f}, {0.8f, 0, 0.15f}, 0.15f, 0.15f, {0.9f, 0.1f, 0.1f}});
    s.world->SetDynamic(figure);
    s.camera = LookAt({0, -3, 2.5f}, {0, 0, 0.15f}, 40, 16.0f / 9.0f);
    return s;
}

TEST(Cutaway, TheFigureUnderTheSlabShowsThroughThePorthole) {
    const SlabScene s = Make();
    const CharacterView hidden = MeasureCharacterView(*s.world, s.camera, 160, 90);
    ASSERT_GT(hidden.silhouette_rays, 50);
    EXPECT_LT(hidden.visible_fraction, kCutawayBelowVisible) << "the slab hides it";
    const Cutaway cut = Cutaway::Around(s.world->dynamic_bounds(), s.camera);
    ASSERT_TRUE(cut.on);
    const CharacterView shown = MeasureCharacterView(*s.world, s.camera, 160, 90, cut);
    EXPECT_GE(shown.visible_fraction, 0.95);

    RenderSettings settings;
    settings.width = 160, settings.height = 90, settings.spp = 2;
    settings.mode = RenderMode::kFull;
    const Image whole = RenderFrame(*s.world, s.camera, settings, 0);
    settings.cutaway = cut;
    const Image cutaway = RenderFrame(*s.world, s.camera, settings, 0);
    // The figure's middle: the slab's colour without the cut, the figure's red with it.
    Eigen::Vector2f centre;
    ASSERT_TRUE(s.camera.Project({0, 0, 0.2f}, centre));
    const int x = static_cast<int>(centre.x() * 160), y = static_cast<int>(centre.y() * 90);
    const float* a = whole.Pixel(x, y);
    const float* b = cutaway.Pixel(x, y);
    EXPECT_LT(a[0] - a[2], 0.35f) << "slab, not red";
    EXPECT_GT(b[0], 2 * b[1]) << "red figure";
    EXPECT_GT(b[0], 2 * b[2]);
    // The rim: a dark ring on the slab just outside the porthole (above it on screen, where
    // the slab's top runs on behind the figure).
    const int rim_x = static_cast<int>(cut.centre.x() * 160);
    const int rim_y = static_cast<int>((cut.centre.y() - cut.radii.y() - 0.003f) * 90);
    ASSERT_GE(rim_y, 2);
    const auto brightness = [&](const Image& im, int yy) {
        const float* p = im.Pixel(rim_x, yy);
        return p[0] + p[1] + p[2];
    };
    float darkest = 1e9f;
    for (int yy = rim_y - 2; yy <= rim_y + 2; ++yy)
        darkest = std::min(darkest, brightness(cutaway, yy));
    EXPECT_GT(whole.Pixel(rim_x, rim_y)[0], whole.Pixel(rim_x, rim_y)[2] + 0.1f)
        << "the slab is there";
    EXPECT_LT(darkest, 0.6f * brightness(whole, rim_y));
}

TEST(Cutaway, ParsesItsModes) {
    CutawayMode m = CutawayMode::kOff;
    EXPECT_TRUE(ParseCutawayMode("auto", m));
    EXPECT_EQ(m, CutawayMode::kAuto);
    EXPECT_TRUE(ParseCutawayMode("on", m));
    EXPECT_EQ(m, CutawayMode::kOn);
    EXPECT_FALSE(ParseCutawayMode("sometimes", m));
}

// Whether a ray straight down at (x, y) meets the moving shapes.
bool HitsFromAbove(const RenderWorld& world, float x, float y) {
    return HitDistance(world.dynamic_scene(), {x, y, 5}, {0, 0, -1}, 0, 100, -1) >= 0;
}

// A moving mesh whose counts stay but whose triangles change (another body, the same size) is
// rebuilt, not refitted with the old triangles.
TEST(MovingMesh, OtherTrianglesOfTheSameCountReplaceTheOld) {
    RenderWorld world(testing::TestDevice(), testing::PlainFloor(0.5f));
    DynamicShapes shapes;
    DynamicMesh& m = shapes.meshes.emplace_back();
    m.vertices = {{0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {-1, 0, 1}};
    m.normals.assign(4, Eigen::Vector3f::UnitZ());
    m.triangles = {{0, 1, 2}};
    m.triangle_colors = {{1, 0, 0}};
    world.SetDynamic(shapes);
    EXPECT_TRUE(HitsFromAbove(world, 0.2f, 0.2f));
    EXPECT_FALSE(HitsFromAbove(world, -0.2f, 0.2f));
    shapes.meshes[0].triangles = {{0, 2, 3}};  // the same counts, the other side
    world.SetDynamic(shapes);
    EXPECT_FALSE(HitsFromAbove(world, 0.2f, 0.2f));
    EXPECT_TRUE(HitsFromAbove(world, -0.2f, 0.2f));
    // The same triangles again with moved vertices: refitted where they are now.
    shapes.meshes[0].vertices[3] = {-2, 0, 1};
    world.SetDynamic(shapes);
    EXPECT_TRUE(HitsFromAbove(world, -1.2f, 0.2f));
}

}  // namespace
}  // namespace mocapnav::render
