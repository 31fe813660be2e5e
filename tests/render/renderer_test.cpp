// Analytic checks of the renderer: brightness of a lit plane, the pixels a box covers, where a
// shadow falls, and identical images whatever the thread count.

#include <cmath>

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include "core/error.h"
#include "render/render_test_scenes.h"
#include "render/renderer.h"

namespace mocapnav::render {
namespace {

using testing::TestDevice;

RenderSettings Small(int w, int h, int spp, const Lighting& l) {
    RenderSettings s;
    s.width = w;
    s.height = h;
    s.spp = spp;
    s.lighting = l;
    return s;
}

Camera LookingDown(float height) {
    return LookAt({0, 0, height}, {0, 0, 0}, 40, 1.0f, Eigen::Vector3f::UnitY());
}

TEST(Renderer, PlaneLitHeadOnHasAlbedoTimesSun) {
    RenderWorld world(TestDevice(), testing::PlainFloor(0.5f));
    world.SetDynamic({});
    const Image img =
        RenderFrame(world, LookingDown(3), Small(32, 32, 2, testing::SunOnly({0, 0, 1}, 0.8f)), 0);
    for (float v : img.rgb) EXPECT_NEAR(v, 0.5f * 0.8f, 1e-5f);
    // The same plane under a sun 60 degrees from its normal: Lambert's cosine law.
    const Eigen::Vector3f oblique(std::sin(1.0471976f), 0, std::cos(1.0471976f));
    const Image tilted =
        RenderFrame(world, LookingDown(3), Small(32, 32, 2, testing::SunOnly(oblique, 0.8f)), 0);
    for (float v : tilted.rgb) EXPECT_NEAR(v, 0.5f * 0.8f * 0.5f, 1e-5f);
    // And 8-bit sRGB encodes it as the transfer function says.
    const auto bytes = ToSrgb8(img);
    EXPECT_EQ(bytes[0], static_cast<int>(std::lround(255 * LinearToSrgb(0.4f))));
}

TEST(Renderer, SkyOnlyPlaneSeesTheWholeSky) {
    // No sun, uniform sky of radiance 0.6 and nothing to occlude it: cosine-weighted AO
    // rays all escape, so the plane shades to albedo * 0.6 exactly, with any sample count.
    RenderWorld world(TestDevice(), testing::PlainFloor(0.5f));
    world.SetDynamic({});
    Lighting l = testing::SunOnly({0, 0, 1}, 0);
    l.sky = 1;
    l.sky_zenith = l.sky_horizon = Rgb::Constant(0.6f);
    RenderSettings s = Small(16, 16, 3, l);
    s.ao_per_sample = 2;
    const Image img = RenderFrame(world, LookingDown(3), s, 0);
    for (float v : img.rgb) EXPECT_NEAR(v, 0.3f, 1e-5f);
}

TEST(Renderer, BoxCoversThePixelsItsProjectionPredicts) {
    StaticWorld w = testing::PlainFloor(0.2f);
    const Eigen::Vector3f c(0, 3, 0.6f), size(0.8f, 0.6f, 1.2f);
    w.meshes.push_back(testing::BoxMesh(c, size, {1, 0, 0}));  // only the box has red
    w.checker_light = w.checker_dark = w.ground = Rgb(0, 0, 0.5f);
    RenderWorld world(TestDevice(), w);
    world.SetDynamic({});
    const int W = 96, H = 72;
    const Camera cam = LookAt({0.9f, -1, 1.6f}, c, 40, static_cast<float>(W) / H);
    // No sun, and a uniform sky nothing occludes: every face of the box shades to exactly
    // 0.5 red, so a pixel's red / 0.5 is the fraction of its samples that hit the box.
    Lighting l = testing::SunOnly({0.3f, -0.5f, 0.8f}, 0);
    l.sky = 1;
    l.sky_zenith = l.sky_horizon = Rgb::Constant(0.5f);
    l.ao_distance_m = 1e-4f;
    const Image img = RenderFrame(world, cam, Small(W, H, 4, l), 0);
    // Predicted silhouette: the convex hull of the 8 projected corners.
    std::vector<Eigen::Vector2f> pts;
    for (int k = 0; k < 8; ++k) {
        Eigen::Vector2f p;
        ASSERT_TRUE(cam.Project(c + Eigen::Vector3f(((k & 1) ? 0.5f : -0.5f) * size.x(),
                                                    ((k & 2) ? 0.5f : -0.5f) * size.y(),
                                                    ((k & 4) ? 0.5f : -0.5f) * size.z()),
                                p));
        pts.emplace_back(p.x() * W, p.y() * H);
    }
    std::sort(pts.begin(), pts.end(),
              [](auto& a, auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
    std::vector<Eigen::Vector2f> hull;  // Andrew's monotone chain
    auto cross = [](const Eigen::Vector2f& o, const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
        return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
    };
    for (int pass = 0; pass < 2; ++pass) {
        const size_t start = hull.size();
        for (const auto& p : pts) {
            while (hull.size() >= start + 2 && cross(hull[hull.size() - 2], hull.back(), p) <= 0)
                hull.pop_back();
            hull.push_back(p);
        }
        hull.pop_back();
        std::reverse(pts.begin(), pts.end());
    }
    // Signed distance of a pixel centre to the hull (positive inside), in pixels.
    auto inside = [&](const Eigen::Vector2f& p) {
        float d = 1e9f;
        for (size_t i = 0; i < hull.size(); ++i) {
            const Eigen::Vector2f a = hull[i], b = hull[(i + 1) % hull.size()];
            const Eigen::Vector2f e = (b - a).normalized();
            d = std::min(d, e.x() * (p - a).y() - e.y() * (p - a).x());
        }
        return d;
    };
    float area = 0;
    for (size_t i = 0; i < hull.size(); ++i)
        area += cross({0, 0}, hull[i], hull[(i + 1) % hull.size()]);
    area = std::abs(area) / 2;
    double covered = 0;
    long wrong = 0;
    for (int y = 0; y < H; ++y) {
        for (int x = 0; x < W; ++x) {
            const float* px = img.Pixel(x, y);
            const bool is_box = px[0] > 0.02f;
            covered += static_cast<double>(px[0]) / 0.5;
            const float d = inside({x + 0.5f, y + 0.5f});
            if (std::abs(d) > 1.0f && is_box != (d > 0)) ++wrong;
        }
    }
    EXPECT_EQ(wrong, 0);
    ASSERT_GT(area, 300);
    // 4 samples a pixel estimate the covered area to about a pixel per boundary pixel / 4.
    EXPECT_NEAR(covered, static_cast<double>(area), 0.03 * static_cast<double>(area));
}

TEST(Renderer, ShadowFallsWhereTheSunSays) {
    // A 1 m cube on the floor, the sun 45 degrees up towards +x: the shadow covers the floor
    // from the cube to 1 m beyond it on the -x side; the +x side is lit.
    StaticWorld w = testing::PlainFloor(0.5f);
    w.meshes.push_back(testing::BoxMesh({0, 0, 0.5f}, {1, 1, 1}, {0.5f, 0.5f, 0.5f}));
    RenderWorld world(TestDevice(), w);
    world.SetDynamic({});
    const int N = 80;
    const Camera cam = LookingDown(8);
    const Eigen::Vector3f to_sun = Eigen::Vector3f(1, 0, 1).normalized();
    const Image img = RenderFrame(world, cam, Small(N, N, 1, testing::SunOnly(to_sun, 1)), 0);
    auto pixel = [&](float x, float y) {
        Eigen::Vector2f p;
        EXPECT_TRUE(cam.Project({x, y, 0}, p));
        return img.Pixel(static_cast<int>(p.x() * N), static_cast<int>(p.y() * N))[0];
    };
    const float lit = 0.5f * std::cos(0.7853982f);
    for (float y : {-0.3f, 0.0f, 0.3f}) {
        EXPECT_EQ(pixel(-0.8f, y), 0.0f) << "inside the predicted shadow at y=" << y;
        EXPECT_EQ(pixel(-1.3f, y), 0.0f) << "inside the predicted shadow at y=" << y;
        EXPECT_NEAR(pixel(-1.7f, y), lit, 1e-5f) << "beyond the shadow's end";
        EXPECT_NEAR(pixel(0.9f, y), lit, 1e-5f) << "on the sunny side";
    }
    EXPECT_NEAR(pixel(-1.0f, 0.8f), lit, 1e-5f) << "beside the shadow";
}

TEST(Renderer, SameImageWhateverTheThreadCount) {
    RenderWorld world(TestDevice(), testing::GoldenWorld());
    world.SetDynamic(testing::GoldenFigure());
    RenderSettings s;
    s.width = 120;
    s.height = 68;
    s.spp = 3;
    s.lighting.sun_angle_deg = 2;  // soft shadows draw more random numbers
    const Camera cam = LookAt({0, -4, 1.5f}, {0, 0, 0.6f}, 40, 120.0f / 68);
    Image one, two;
    tbb::task_arena(1).execute([&] { one = RenderFrame(world, cam, s, 7); });
    tbb::task_arena(2).execute([&] { two = RenderFrame(world, cam, s, 7); });
    ASSERT_EQ(one.rgb.size(), two.rgb.size());
    EXPECT_EQ(0, std::memcmp(one.rgb.data(), two.rgb.data(), one.rgb.size() * sizeof(float)));
    // Another frame number draws other random numbers: the noise changes.
    Image other;
    tbb::task_arena(2).execute([&] { other = RenderFrame(world, cam, s, 8); });
    EXPECT_NE(0, std::memcmp(one.rgb.data(), other.rgb.data(), one.rgb.size() * sizeof(float)));
}

TEST(Renderer, CharacterUpdatesReplaceTheMovingShapes) {
    RenderWorld world(TestDevice(), testing::PlainFloor(0.5f));
    DynamicShapes figure;
    figure.spheres.push_back({{0, 0, 1}, 0.5f, {1, 0, 0}});
    world.SetDynamic(figure);
    const RenderSettings s = Small(32, 32, 1, testing::SunOnly({0, 0, 1}, 1));
    const Image with = RenderFrame(world, LookingDown(3), s, 0);
    EXPECT_NEAR(with.Pixel(16, 16)[0], 1.0f, 5e-3f);  // the sphere's top faces the sun
    world.SetDynamic({});                             // gone: the floor under it is lit again
    const Image without = RenderFrame(world, LookingDown(3), s, 0);
    EXPECT_NEAR(without.Pixel(16, 16)[0], 0.5f, 1e-5f);
    figure.spheres[0].center.x() = 100;  // same count, moved: updated in place
    world.SetDynamic(figure);
    EXPECT_NEAR(RenderFrame(world, LookingDown(3), s, 0).Pixel(16, 16)[0], 0.5f, 1e-5f);
}

TEST(EmbreeDevice, ErrorsBecomeInternalErrors) {
    const auto device = std::make_shared<EmbreeDevice>();
    RTCGeometry g = rtcNewGeometry(device->get(), static_cast<RTCGeometryType>(12345));
    EXPECT_EQ(g, nullptr);
    EXPECT_THROW(device->Check("creating a geometry of no known type"), core::InternalError);
    EXPECT_NO_THROW(device->Check("nothing"));  // reported once
}

TEST(Renderer, RejectsImpossibleSizes) {
    RenderWorld world(TestDevice(), testing::PlainFloor(0.5f));
    RenderSettings s;
    s.width = 0;
    EXPECT_THROW(RenderFrame(world, LookingDown(3), s, 0), core::InputError);
}

// No NaN reaches Embree: not from the camera, not from a pose.
TEST(Renderer, NonFiniteCamerasAndPosesAreRefused) {
    RenderWorld world(TestDevice(), testing::PlainFloor(0.5f));
    const RenderSettings s = Small(8, 8, 1, testing::SunOnly({0, 0, 1}, 1));
    const Camera degenerate = LookAt({0, 0, 1}, {0, 0, 1}, 40, 1.0f);  // eye at the target
    EXPECT_THROW(RenderFrame(world, degenerate, s, 0), core::InputError);
    Camera nan = LookingDown(3);
    nan.eye.x() = std::nanf("");
    EXPECT_THROW(RenderFrame(world, nan, s, 0), core::InputError);
    DynamicShapes pose;
    pose.spheres.push_back({{0, std::nanf(""), 1}, 0.5f, {1, 0, 0}});
    EXPECT_THROW(world.SetDynamic(pose), core::InputError);
    pose.spheres.clear();
    pose.capsules.push_back({{0, 0, 0}, {0, 0, 1}, INFINITY, 0.1f, {1, 1, 1}});
    EXPECT_THROW(world.SetDynamic(pose), core::InputError);
}

}  // namespace
}  // namespace mocapnav::render
