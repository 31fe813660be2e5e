#include "render/render_test_scenes.h"

#include <cstdio>
#include <cstdlib>
#include <string_view>

#include <gtest/gtest.h>

namespace mocapnav::testing {

namespace {

// With MOCAPNAV_EMBREE_ISA naming an ISA this CPU lacks, the run exits with status 77,
// which ctest reports as skipped (SKIP_RETURN_CODE), instead of failing on the machine's
// limits. (GoogleTest 1.12 reports a skip in a global environment as a pass.)
class IsaEnvironment : public ::testing::Environment {
  public:
    void SetUp() override {
        const char* isa = std::getenv("MOCAPNAV_EMBREE_ISA");
        if (!isa || !*isa || std::string_view(isa) == "auto") return;
        for (render::EmbreeIsa i : render::SupportedIsas())
            if (std::string_view(isa) == render::IsaName(i)) return;
        std::printf("skipped: this CPU cannot run Embree's %s kernels\n", isa);
        std::fflush(stdout);
        std::_Exit(77);
    }
};
[[maybe_unused]] ::testing::Environment* const kIsaEnvironment =
    ::testing::AddGlobalTestEnvironment(new IsaEnvironment);

}  // namespace

std::shared_ptr<const render::EmbreeDevice> TestDevice() {
    static const auto device = std::make_shared<render::EmbreeDevice>(render::ResolveIsa(""));
    return device;
}

render::StaticWorld PlainFloor(float albedo) {
    render::StaticWorld w;
    w.floor_min = {-5, -5};
    w.floor_max = {5, 5};
    w.checker_light = w.checker_dark = w.ground = render::Rgb::Constant(albedo);
    return w;
}

render::Mesh BoxMesh(const Eigen::Vector3f& c, const Eigen::Vector3f& size,
                     const render::Rgb& albedo) {
    render::Mesh m;
    for (int k = 0; k < 8; ++k) {
        m.vertices.emplace_back(c.x() + ((k & 1) ? 0.5f : -0.5f) * size.x(),
                                c.y() + ((k & 2) ? 0.5f : -0.5f) * size.y(),
                                c.z() + ((k & 4) ? 0.5f : -0.5f) * size.z());
    }
    const int faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                             {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
    for (const auto& f : faces) {
        m.triangles.emplace_back(f[0], f[1], f[2]);
        m.triangles.emplace_back(f[0], f[2], f[3]);
    }
    m.color = albedo;
    return m;
}

render::Lighting SunOnly(const Eigen::Vector3f& to_sun, float sun) {
    render::Lighting l;
    l.to_sun = to_sun;
    l.sun = sun;
    l.sky = 0;
    l.background_horizon = l.background_zenith = render::Rgb::Zero();
    l.sun_disc = l.sun_glow = 0;
    return l;
}

render::StaticWorld GoldenWorld(float box_shift_m) {
    render::StaticWorld w;
    w.floor_min = {-2, -1.5f};
    w.floor_max = {2, 1.5f};
    w.meshes.push_back(
        BoxMesh({0.6f + box_shift_m, 0.3f, 0.25f}, {0.4f, 0.8f, 0.5f}, {0.7f, 0.5f, 0.3f}));
    w.meshes.push_back(render::FloorStrip({{-1.8f, 0}, {-0.5f, 0.1f}, {0.5f, -0.3f}, {1.8f, -0.3f}},
                                          0.06f, 0.004f, {}, {0.9f, 0.45f, 0.05f}));
    return w;
}

render::DynamicShapes GoldenFigure() {
    render::DynamicShapes s;
    const render::Rgb body{0.6f, 0.6f, 0.55f}, left{0.1f, 0.2f, 0.6f}, right{0.66f, 0.14f, 0.08f};
    s.capsules.push_back({{-0.6f, 0, 0.9f}, {-0.6f, 0, 1.35f}, 0.11f, 0.12f, body});
    s.capsules.push_back({{-0.6f, 0.1f, 0.9f}, {-0.45f, 0.1f, 0.05f}, 0.07f, 0.045f, left});
    s.capsules.push_back({{-0.6f, -0.1f, 0.9f}, {-0.75f, -0.1f, 0.05f}, 0.07f, 0.045f, right});
    s.spheres.push_back({{-0.6f, 0, 1.58f}, 0.1f, {0.8f, 0.76f, 0.7f}});
    return s;
}

}  // namespace mocapnav::testing
