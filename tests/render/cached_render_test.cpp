// The cached renderer against the full one: the same images within the golden tolerance, on
// every camera and lighting, from sampling alone; the cache's own values where the answer is
// known; and the same pixels whatever the thread count.

#include <cmath>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "render/lighting_cache.h"
#include "render/render_test_scenes.h"
#include "render/renderer.h"

namespace mocapnav::render {
namespace {

using testing::TestDevice;

// The golden tolerance (golden_test.cpp): a channel may differ by 2% of full scale on at most
// 0.5% of the pixels.
constexpr float kChannelTolerance = 0.02f;
constexpr double kFailingFraction = 0.005;

double FailingFraction(const Image& a, const Image& b) {
    const auto x = ToSrgb8(a), y = ToSrgb8(b);
    long failing = 0;
    for (size_t p = 0; p < x.size(); p += 3) {
        bool bad = false;
        for (size_t c = 0; c < 3; ++c)
            bad |= std::abs(x[p + c] - y[p + c]) > 255 * kChannelTolerance;
        failing += bad;
    }
    return static_cast<double>(failing) / static_cast<double>(x.size() / 3);
}

double MeanAbsolute(const Image& a, const Image& b) {
    double sum = 0;
    for (size_t i = 0; i < a.rgb.size(); ++i)
        sum += static_cast<double>(std::abs(a.rgb[i] - b.rgb[i]));
    return sum / static_cast<double>(a.rgb.size());
}

RenderSettings Settings(RenderMode mode, int spp) {
    RenderSettings s;
    s.mode = mode;
    s.width = 96;
    s.height = 54;
    s.spp = spp;
    s.seed = 5;
    return s;
}

struct View {
    const char* name;
    Eigen::Vector3f eye, target;
};

// Side, end-on, three-quarter, top-down, close to the figure and grazing the floor: every
// kind of camera the sequences use, and the cache's worst angles.
const View kViews[] = {
    {"side", {0.2f, -4.5f, 1.2f}, {0.2f, 0, 0.6f}},
    {"end-on", {-4.5f, 0.1f, 1.0f}, {0, 0, 0.5f}},
    {"three-quarter", {-3.0f, -3.0f, 2.2f}, {0.2f, 0, 0.5f}},
    {"top", {0.01f, 0, 6.0f}, {0, 0, 0}},
    {"close", {-0.6f, -1.2f, 1.1f}, {-0.1f, 0, 0.7f}},
    {"grazing", {-3.5f, -0.8f, 0.15f}, {1.0f, 0.2f, 0.1f}},
};

class CachedRender : public ::testing::TestWithParam<int> {};

TEST_P(CachedRender, MatchesTheFullRenderOnEveryCamera) {
    const View& v = kViews[GetParam()];
    RenderWorld world(TestDevice(), testing::GoldenWorld());
    world.SetDynamic(testing::GoldenFigure());
    const Camera cam = LookAt(v.eye, v.target, 40, 96.0f / 54);
    for (float sun_angle : {0.0f, 2.0f}) {
        // The same samples a pixel: the character (shaded alike in both) carries the same
        // noise, so what differs is the static light, the full render's noise against the
        // cache's.
        RenderSettings full = Settings(RenderMode::kFull, 256),
                       cached = Settings(RenderMode::kCached, 256);
        full.lighting.sun_angle_deg = cached.lighting.sun_angle_deg = sun_angle;
        const Image a = RenderFrame(world, cam, full, 0);
        const Image b = RenderFrame(world, cam, cached, 0);
        EXPECT_LE(FailingFraction(a, b), kFailingFraction)
            << v.name << " camera, sun radius " << sun_angle << " deg";
        EXPECT_LT(MeanAbsolute(a, b), 0.004) << v.name << ", sun " << sun_angle;
    }
}

INSTANTIATE_TEST_SUITE_P(Cameras, CachedRender, ::testing::Range(0, 6),
                         [](const ::testing::TestParamInfo<int>& p) {
                             std::string n = kViews[p.param].name;
                             for (char& c : n) c = c == '-' ? '_' : c;
                             return n;
                         });

TEST(CachedRenderCheck, AMovedBoxStillFailsTheComparison) {
    // The tolerance above can fail: the full render of the scene against a cached render of
    // the same scene with the box 10 cm further.
    RenderWorld world(TestDevice(), testing::GoldenWorld()),
        moved(TestDevice(), testing::GoldenWorld(0.1f));
    world.SetDynamic(testing::GoldenFigure());
    moved.SetDynamic(testing::GoldenFigure());
    const Camera cam = LookAt(kViews[0].eye, kViews[0].target, 40, 96.0f / 54);
    const Image a = RenderFrame(world, cam, Settings(RenderMode::kFull, 64), 0);
    const Image b = RenderFrame(moved, cam, Settings(RenderMode::kCached, 16), 0);
    EXPECT_GT(FailingFraction(a, b), 4 * kFailingFraction);
}

TEST(CachedRenderCheck, CharacterShadowIsDrawnOnTheCachedFloor) {
    // The figure's shadow comes from the per-frame character rays alone: with the figure the
    // floor around its feet is darker than without, by about what the full render shows.
    RenderWorld with(TestDevice(), testing::GoldenWorld()),
        without(TestDevice(), testing::GoldenWorld());
    with.SetDynamic(testing::GoldenFigure());
    without.SetDynamic({});
    const Camera cam = LookAt({0.01f, 0, 5.0f}, {0, 0, 0}, 40, 96.0f / 54);
    const auto sum = [](const Image& img) {
        double s = 0;
        for (float v : img.rgb) s += static_cast<double>(v);
        return s;
    };
    const double lost_cached =
        sum(RenderFrame(without, cam, Settings(RenderMode::kCached, 16), 0)) -
        sum(RenderFrame(with, cam, Settings(RenderMode::kCached, 16), 0));
    const double lost_full = sum(RenderFrame(without, cam, Settings(RenderMode::kFull, 64), 0)) -
                             sum(RenderFrame(with, cam, Settings(RenderMode::kFull, 64), 0));
    EXPECT_GT(lost_full, 0);
    EXPECT_NEAR(lost_cached, lost_full, 0.1 * lost_full);
}

TEST(CachedRenderCheck, SamePixelsWhateverTheThreadCount) {
    const Camera cam = LookAt(kViews[2].eye, kViews[2].target, 40, 96.0f / 54);
    RenderSettings s = Settings(RenderMode::kCached, 4);
    s.lighting.sun_angle_deg = 2;
    const auto render = [&](int threads) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                  static_cast<size_t>(threads));
        RenderWorld world(TestDevice(), testing::GoldenWorld());  // its cache built here too
        world.SetDynamic(testing::GoldenFigure());
        return RenderFrame(world, cam, s, 3);
    };
    const Image one = render(1), two = render(2), four = render(4);
    EXPECT_EQ(one.rgb, two.rgb);
    EXPECT_EQ(one.rgb, four.rgb);
}

// A 1 m cube on the floor, the sun straight above, a uniform sky of 0.5: a cache of the sun
// alone and one of the sky alone, so that each term is read on its own.
struct CubeOnTheFloor {
    static StaticWorld World() {
        StaticWorld w = testing::PlainFloor(0.5f);
        w.meshes.push_back(testing::BoxMesh({0, 0, 0.5f}, {1, 1, 1}, {0.5f, 0.5f, 0.5f}));
        return w;
    }
    static RenderSettings Lit(bool by_sun) {
        RenderSettings s;
        s.lighting = testing::SunOnly({0.3f, 0, 1}, by_sun ? 1 : 0);
        s.lighting.sky = by_sun ? 0 : 1;
        s.lighting.sky_zenith = s.lighting.sky_horizon = Rgb::Constant(0.5f);
        return s;
    }
    float Sun(unsigned g, unsigned t, const Eigen::Vector3f& p) const {
        return sun.Light(g, t, p, Eigen::Vector3f::UnitZ()).x();
    }
    float Sky(unsigned g, unsigned t, const Eigen::Vector3f& p) const {
        return sky.Light(g, t, p, Eigen::Vector3f::UnitZ()).x();
    }
    RenderWorld world{TestDevice(), World()};
    StaticLightingCache sun{world, Lit(true)}, sky{world, Lit(false)};
};

TEST(StaticLightingCache, OpenFloorShadowAndContact) {
    const CubeOnTheFloor c;
    const float cos_sun = Eigen::Vector3f(0.3f, 0, 1).normalized().z();
    // Far from the cube: the open sky and the unshadowed sun.
    EXPECT_NEAR(c.Sun(0, 0, {4, 4, 0}), cos_sun, 1e-4f);
    EXPECT_NEAR(c.Sky(0, 0, {4, 4, 0}), 0.5f, 1e-4f);
    // Beside the cube, away from the sun (-x): in its shadow, and some sky hidden.
    EXPECT_NEAR(c.Sun(0, 0, {-0.6f, 0, 0}), 0, 1e-4f);
    EXPECT_LT(c.Sky(0, 0, {-0.6f, 0, 0}), 0.45f);
    EXPECT_GT(c.Sky(0, 0, {-0.6f, 0, 0}), 0.2f);
    // On the sun's side, lit; farther away, more sky.
    EXPECT_NEAR(c.Sun(0, 0, {0.7f, 0, 0}), cos_sun, 1e-4f);
    EXPECT_LT(c.Sky(0, 0, {0.7f, 0, 0}), c.Sky(0, 0, {1.5f, 0, 0}));
    // The cube's top sees the whole sky (it is the highest thing) and the sun.
    int tops = 0;
    for (unsigned t = 0; t < 12; ++t) {
        if (std::abs(c.Sun(1, t, {0.1f, 0.1f, 1.0f}) - cos_sun) > 1e-3f) continue;  // not a top
        EXPECT_NEAR(c.Sky(1, t, {0.1f, 0.1f, 1.0f}), 0.5f, 0.02f);
        ++tops;
    }
    EXPECT_EQ(tops, 2);  // the top face's two triangles, and only they, see the sun head-on
    EXPECT_GT(c.sun.rays(), 0u);
    EXPECT_GT(c.sun.texels(), 0u);
}

TEST(StaticLightingCache, RebuiltOnlyWhenTheLightingChanges) {
    RenderWorld world(TestDevice(), testing::GoldenWorld());
    world.SetDynamic({});
    RenderSettings s;
    double build_s = 0;
    const StaticLightingCache* first = &world.cache().Lighting(world, s, &build_s);
    EXPECT_GT(build_s, 0);
    const double once = build_s;
    s.spp = 16;  // sampling of the camera: the same cache
    EXPECT_EQ(&world.cache().Lighting(world, s, &build_s), first);
    EXPECT_EQ(build_s, once);
    s.lighting.sun_angle_deg = 2;  // another sun: a new cache
    world.cache().Lighting(world, s, &build_s);
    EXPECT_GT(build_s, once);
}

}  // namespace
}  // namespace mocapnav::render

namespace mocapnav::render {
namespace {

TEST(CachedRenderCheck, FixedCameraCopiesWhatNothingMovingChanges) {
    // Two frames from a camera that stays put, the figure moved between them: with reuse
    // most pixels are copied (far fewer camera rays), and the images still match renders
    // without reuse within the golden tolerance, figure, shadow and all.
    const Camera cam = LookAt(kViews[0].eye, kViews[0].target, 40, 96.0f / 54);
    RenderSettings plain = Settings(RenderMode::kCached, 64), reuse = plain;
    reuse.fixed_camera = true;
    RenderWorld a(TestDevice(), testing::GoldenWorld()), b(TestDevice(), testing::GoldenWorld());
    DynamicShapes figure = testing::GoldenFigure();
    for (int frame = 0; frame < 2; ++frame) {
        a.SetDynamic(figure);
        b.SetDynamic(figure);
        RenderStats with, without;
        const Image copied = RenderFrame(a, cam, reuse, frame, &with);
        const Image traced = RenderFrame(b, cam, plain, frame, &without);
        EXPECT_LE(FailingFraction(copied, traced), kFailingFraction) << "frame " << frame;
        EXPECT_LT(with.primary_rays, without.primary_rays / 2) << "frame " << frame;
        if (frame == 0) {
            EXPECT_GT(with.cache_build_s, 0);  // the static frame, rendered once
        }
        for (auto& c : figure.capsules) c.a.x() += 0.5f, c.b.x() += 0.5f;
        for (auto& s : figure.spheres) s.center.x() += 0.5f;
    }
}

}  // namespace
}  // namespace mocapnav::render
