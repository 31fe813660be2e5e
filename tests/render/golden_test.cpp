// Small golden renders compared with OpenImageIO. Regenerate them deliberately with
//   MOCAPNAV_REGENERATE_GOLDENS=1 build/release/tests/render/render_tests --gtest_filter='Golden*'
// and look at the new images before committing them.

#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "core/build_info.h"
#include "render/image.h"
#include "render/render_test_scenes.h"
#include "support/test_data.h"

namespace mocapnav::render {
namespace {

namespace fs = std::filesystem;

// A channel may differ by 2% of full scale (noise of another libm or Embree ISA path), on
// at most 0.5% of the pixels.
constexpr float kChannelTolerance = 0.02f;
constexpr double kFailingFraction = 0.005;

fs::path GoldenDir() { return core::SourceDir() / "tests" / "golden"; }

bool Regenerate() {
    const char* v = std::getenv("MOCAPNAV_REGENERATE_GOLDENS");
    return v && std::string(v) == "1";
}

fs::path RenderGolden(const std::string& name, float box_shift_m, const fs::path& dir,
                      RenderMode mode = RenderMode::kFull) {
    RenderWorld world(testing::TestDevice(), testing::GoldenWorld(box_shift_m));
    world.SetDynamic(testing::GoldenFigure());
    RenderSettings s;
    s.width = 128;
    s.height = 72;
    s.spp = 4;
    s.seed = 3;
    s.mode = mode;
    const Camera cam = LookAt({0.3f, -4.2f, 1.6f}, {0, 0, 0.6f}, 40, 128.0f / 72);
    const fs::path out = dir / (name + ".png");
    WriteImage(out, RenderFrame(world, cam, s, 0));
    return out;
}

TEST(Golden, SceneMatchesItsGolden) {
    const fs::path golden = GoldenDir() / "render_scene.png";
    if (Regenerate()) {
        RenderGolden("render_scene", 0, GoldenDir());
        GTEST_SKIP() << "regenerated " << golden;
    }
    ASSERT_TRUE(fs::exists(golden))
        << "missing golden; regenerate with MOCAPNAV_REGENERATE_GOLDENS=1";
    const fs::path now = RenderGolden("render_scene", 0, testing::ScratchDir("golden"));
    const ImageComparison c = CompareImages(golden, now, kChannelTolerance);
    ASSERT_TRUE(c.same_size);
    EXPECT_LE(c.failing_fraction, kFailingFraction)
        << c.failing_pixels << " pixels differ (mean error " << c.mean_error << "); compare " << now
        << " with " << golden;
}

// The cached renderer has a golden of its own: its 4-sample image differs from the full
// renderer's by the full renderer's noise, beyond this tolerance (cached_render_test.cpp
// shows the two agree where both have converged).
TEST(Golden, CachedSceneMatchesItsGolden) {
    const fs::path golden = GoldenDir() / "render_scene_cached.png";
    if (Regenerate()) {
        RenderGolden("render_scene_cached", 0, GoldenDir(), RenderMode::kCached);
        GTEST_SKIP() << "regenerated " << golden;
    }
    ASSERT_TRUE(fs::exists(golden))
        << "missing golden; regenerate with MOCAPNAV_REGENERATE_GOLDENS=1";
    const fs::path now = RenderGolden("render_scene_cached", 0,
                                      testing::ScratchDir("golden_cached"), RenderMode::kCached);
    const ImageComparison c = CompareImages(golden, now, kChannelTolerance);
    ASSERT_TRUE(c.same_size);
    EXPECT_LE(c.failing_fraction, kFailingFraction)
        << c.failing_pixels << " pixels differ (mean error " << c.mean_error << "); compare " << now
        << " with " << golden;
}

TEST(Golden, MovingTheBoxTenCentimetresFailsTheComparison) {
    const fs::path golden = GoldenDir() / "render_scene.png";
    if (Regenerate() || !fs::exists(golden)) GTEST_SKIP() << "no golden to compare with";
    const fs::path moved =
        RenderGolden("render_scene_moved", 0.1f, testing::ScratchDir("golden_moved"));
    const ImageComparison c = CompareImages(golden, moved, kChannelTolerance);
    EXPECT_GT(c.failing_fraction, 2 * kFailingFraction);
}

}  // namespace
}  // namespace mocapnav::render
