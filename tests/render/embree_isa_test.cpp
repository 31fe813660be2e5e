// Choosing Embree's ISA: names, the CPU's limits, and renders that agree under every ISA,
// including image sizes whose edge packets are only partly filled (the AVX2 split-packet path
// asserts on the lanes that carry no ray).

#include <cstdlib>

#include <gtest/gtest.h>

#include "core/error.h"
#include "render/embree_isa.h"
#include "render/render_test_scenes.h"
#include "render/renderer.h"

namespace mocapnav::render {
namespace {

// Sets an environment variable for one test and restores it afterwards.
class ScopedEnv {
  public:
    ScopedEnv(const char* name, const char* value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        value ? setenv(name, value, 1) : unsetenv(name);
    }
    ~ScopedEnv() { old_.empty() ? unsetenv(name_) : setenv(name_, old_.c_str(), 1); }

  private:
    const char* name_;
    std::string old_;
};

std::string MessageOf(std::string_view request) {
    try {
        ResolveIsa(request);
    } catch (const core::InputError& e) {
        return e.what();
    }
    return "";
}

TEST(EmbreeIsa, NamesResolveToThemselvesAndAutoToTheBest) {
    const std::vector<EmbreeIsa> all = SupportedIsas();
    ASSERT_FALSE(all.empty());
    for (EmbreeIsa isa : all) EXPECT_EQ(ResolveIsa(IsaName(isa)), isa);
    EXPECT_EQ(ResolveIsa("auto"), all.back());
    // SSE4.2 is older than every x86-64 CPU Embree 3 supports with packets.
    EXPECT_TRUE(CpuSupports(EmbreeIsa::kSse42));
}

TEST(EmbreeIsa, UnknownNamesAndMissingIsasAreClearErrors) {
    EXPECT_NE(MessageOf("avx3").find("--embree-isa avx3: expected sse4.2, avx, avx2, avx512"),
              std::string::npos)
        << MessageOf("avx3");
    for (EmbreeIsa isa : {EmbreeIsa::kAvx, EmbreeIsa::kAvx2, EmbreeIsa::kAvx512}) {
        if (CpuSupports(isa)) continue;
        const std::string m = MessageOf(IsaName(isa));
        EXPECT_NE(m.find("this CPU cannot run Embree's"), std::string::npos) << m;
        EXPECT_THROW(EmbreeDevice device(isa), core::InputError);
    }
}

TEST(EmbreeIsa, EmptyRequestFollowsTheEnvironment) {
    {
        const ScopedEnv env("MOCAPNAV_EMBREE_ISA", "sse4.2");
        EXPECT_EQ(ResolveIsa(""), EmbreeIsa::kSse42);
        if (CpuSupports(EmbreeIsa::kAvx)) {
            EXPECT_EQ(ResolveIsa("avx"), EmbreeIsa::kAvx) << "a request wins over the environment";
        }
    }
    {
        const ScopedEnv env("MOCAPNAV_EMBREE_ISA", "mmx");
        const std::string m = MessageOf("");
        EXPECT_NE(m.find("MOCAPNAV_EMBREE_ISA mmx"), std::string::npos) << m;
    }
    const ScopedEnv env("MOCAPNAV_EMBREE_ISA", nullptr);
    EXPECT_EQ(ResolveIsa(""), ResolveIsa("auto"));
}

// Odd sizes leave lanes of the edge packets empty; every ISA must trace them, and agree.
TEST(EmbreeIsa, EveryIsaRendersOddSizesAndAgrees) {
    RenderSettings s;
    s.width = 37;
    s.height = 23;
    s.spp = 2;
    s.lighting.sun_angle_deg = 1.5f;
    const Camera cam = LookAt({0.3f, -4.2f, 1.6f}, {0, 0, 0.6f}, 40, 37.0f / 23);
    std::vector<Image> images;
    for (EmbreeIsa isa : SupportedIsas()) {
        RenderWorld world(std::make_shared<EmbreeDevice>(isa), testing::GoldenWorld());
        world.SetDynamic(testing::GoldenFigure());
        RenderStats stats;
        images.push_back(RenderFrame(world, cam, s, 0, &stats));
        EXPECT_EQ(stats.primary_rays, 37u * 23u * 2u) << IsaName(isa);
        for (float v : images.back().rgb) ASSERT_TRUE(std::isfinite(v) && v >= 0) << IsaName(isa);
    }
    // Another ISA may round a hit differently; at most a few pixels may tell.
    for (size_t i = 1; i < images.size(); ++i) {
        int differ = 0;
        for (size_t k = 0; k < images[0].rgb.size(); ++k)
            differ += std::abs(images[0].rgb[k] - images[i].rgb[k]) > 0.02f;
        EXPECT_LE(differ, static_cast<int>(images[0].rgb.size() / 200))
            << IsaName(SupportedIsas()[i]);
    }
}

}  // namespace
}  // namespace mocapnav::render
