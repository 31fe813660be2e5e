// The edge-aware denoiser: on generated frames with a known noise-free answer it removes most
// of the noise, keeps the albedo's texture and the edges of geometry, leaves noiseless and
// sky pixels alone, and gives the same pixels on any thread count. On a rendered frame the
// cached renderer's denoised 1-sample image is closer to a 256-sample reference than the
// undenoised one.

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "core/error.h"
#include "render/denoiser.h"
#include "render/render_test_scenes.h"
#include "render/renderer.h"

namespace mocapnav::render {
namespace {

constexpr int kW = 96, kH = 64;

// A generated frame: the true light at each pixel, an albedo, geometry, and the frame as a
// 1-sample render would give it (the light plus Gaussian noise, times the albedo).
struct Synthetic {
    Image truth{kW, kH}, noisy{kW, kH};
    DenoiseGuides guides{kW, kH};
    float noise_sd = 0.06f;
};

using LightFn = float (*)(int x, int y);
using AlbedoFn = Rgb (*)(int x, int y);

Synthetic Make(LightFn light, AlbedoFn albedo, float noise_sd, unsigned seed,
               float (*depth)(int, int) = nullptr, Eigen::Vector3f (*normal)(int, int) = nullptr) {
    Synthetic s;
    s.noise_sd = noise_sd;
    std::mt19937 rng(seed);
    std::normal_distribution<float> noise(0, noise_sd);
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const size_t i = s.guides.Index(x, y);
            const Rgb a = albedo(x, y);
            const float l = light(x, y), n = noise(rng);
            for (int c = 0; c < 3; ++c) {
                s.truth.Pixel(x, y)[c] = a[c] * l;
                s.noisy.Pixel(x, y)[c] = a[c] * (l + n);
            }
            s.guides.albedo[i] = a;
            s.guides.normal[i] = normal ? normal(x, y) : Eigen::Vector3f(0, 0, 1);
            s.guides.depth[i] = depth ? depth(x, y) : 3.0f;
            s.guides.coverage[i] = 1;
            s.guides.variance[i] = -1;  // one sample: unknown
        }
    return s;
}

float SmoothLight(int x, int y) { return 0.4f + 0.3f * static_cast<float>(x + y) / (kW + kH); }
Rgb Grey(int, int) { return Rgb::Constant(0.6f); }
// An 8-pixel checker of two albedos, as the floor has.
Rgb Checker(int x, int y) {
    return ((x / 8 + y / 8) & 1) ? Rgb(0.42f, 0.42f, 0.41f) : Rgb(0.62f, 0.62f, 0.60f);
}

double Rmse(const Image& a, const Image& b) {
    double sum = 0;
    for (size_t i = 0; i < a.rgb.size(); ++i) {
        const double d = static_cast<double>(a.rgb[i] - b.rgb[i]);
        sum += d * d;
    }
    return std::sqrt(sum / static_cast<double>(a.rgb.size()));
}

TEST(Denoiser, RemovesMostOfTheNoiseOnASmoothlyLitSurface) {
    Synthetic s = Make(SmoothLight, Grey, 0.06f, 1);
    const double before = Rmse(s.noisy, s.truth);
    Image out = s.noisy;
    const DenoiseStats stats = Denoise(out, s.guides);
    EXPECT_EQ(stats.filtered_pixels, kW * kH);
    const double after = Rmse(out, s.truth);
    EXPECT_LT(after, before / 3) << "before " << before << ", after " << after;
}

TEST(Denoiser, KeepsTheAlbedosTextureSharp) {
    // The checker is in the albedo, so filtering the light leaves its edges as they were:
    // every pixel's colour ratio to its neighbour across a square's edge survives.
    Synthetic s = Make(SmoothLight, Checker, 0.06f, 2);
    Image out = s.noisy;
    Denoise(out, s.guides);
    EXPECT_LT(Rmse(out, s.truth), Rmse(s.noisy, s.truth) / 2.5);
    double worst = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 7; x + 1 < kW; x += 8) {  // the column left of each vertical edge
            const float contrast = out.Pixel(x + 1, y)[1] / out.Pixel(x, y)[1];
            const float truth = s.truth.Pixel(x + 1, y)[1] / s.truth.Pixel(x, y)[1];
            worst = std::max(worst, static_cast<double>(std::abs(contrast - truth) / truth));
        }
    EXPECT_LT(worst, 0.2) << "a checker edge lost its contrast";
}

float StepDepth(int x, int) { return x < kW / 2 ? 2.0f : 5.0f; }
float StepLight(int x, int) { return x < kW / 2 ? 0.2f : 0.9f; }
Eigen::Vector3f CornerNormal(int x, int) {
    return x < kW / 2 ? Eigen::Vector3f(1, 0, 0) : Eigen::Vector3f(0, 0, 1);
}

TEST(Denoiser, DoesNotBleedAcrossADepthOrNormalEdge) {
    for (bool by_depth : {true, false}) {
        Synthetic s = by_depth ? Make(StepLight, Grey, 0.05f, 3, StepDepth)
                               : Make(StepLight, Grey, 0.05f, 3, nullptr, CornerNormal);
        Image out = s.noisy;
        Denoise(out, s.guides);
        // The two columns beside the edge keep their own side's light: a filter blind to the
        // edge would pull them halfway (0.55).
        double left = 0, right = 0;
        for (int y = 0; y < kH; ++y) {
            left += static_cast<double>(out.Pixel(kW / 2 - 1, y)[1] / 0.6f);
            right += static_cast<double>(out.Pixel(kW / 2, y)[1] / 0.6f);
        }
        left /= kH;
        right /= kH;
        EXPECT_NEAR(left, 0.2, 0.04) << (by_depth ? "depth" : "normal") << " edge";
        EXPECT_NEAR(right, 0.9, 0.04) << (by_depth ? "depth" : "normal") << " edge";
        EXPECT_LT(Rmse(out, s.truth), Rmse(s.noisy, s.truth) / 2.5);
    }
}

TEST(Denoiser, LeavesNoiselessAndSkyPixelsAsTheyAre) {
    Synthetic s = Make(SmoothLight, Grey, 0.06f, 4);
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const size_t i = s.guides.Index(x, y);
            if (x < 20) s.guides.variance[i] = 0;           // the cache's exact light
            if (y < 10) s.guides.coverage[i] = 0.5f;        // the sky shows through
            if (x >= 80 && y >= 50) s.guides.depth[i] = 0;  // sky alone
        }
    Image out = s.noisy;
    Denoise(out, s.guides);
    long changed_kept = 0, changed_filtered = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const bool keep = x < 20 || y < 10 || (x >= 80 && y >= 50);
            const bool changed = out.Pixel(x, y)[0] != s.noisy.Pixel(x, y)[0];
            (keep ? changed_kept : changed_filtered) += changed;
        }
    EXPECT_EQ(changed_kept, 0);
    EXPECT_GT(changed_filtered, (kW - 20) * (kH - 10) * 9 / 10);
}

TEST(Denoiser, AKnownSmallVarianceHoldsTheFilterBack) {
    // The luminance weight scales with each pixel's noise: told the noise is a hundredth of
    // what it is, the filter must leave most of it; told the truth, it removes most.
    Synthetic told_truth = Make(SmoothLight, Grey, 0.06f, 5), told_small = told_truth;
    for (size_t i = 0; i < told_truth.guides.variance.size(); ++i) {
        const float lum_sd = 0.06f * 0.6f;  // the colour's noise: albedo times the light's
        told_truth.guides.variance[i] = lum_sd * lum_sd;
        told_small.guides.variance[i] = lum_sd * lum_sd * 1e-4f;
    }
    Image a = told_truth.noisy, b = told_small.noisy;
    Denoise(a, told_truth.guides);
    Denoise(b, told_small.guides);
    const double before = Rmse(told_truth.noisy, told_truth.truth);
    EXPECT_LT(Rmse(a, told_truth.truth), before / 3);
    EXPECT_GT(Rmse(b, told_small.truth), before * 0.7);
}

TEST(Denoiser, GivesTheSamePixelsOnAnyThreadCount) {
    const Synthetic s = Make(SmoothLight, Checker, 0.06f, 6, StepDepth);
    std::vector<Image> outs;
    for (int threads : {1, 2, 4}) {
        const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                        static_cast<size_t>(threads));
        Image out = s.noisy;
        Denoise(out, s.guides);
        outs.push_back(out);
    }
    EXPECT_EQ(outs[0].rgb, outs[1].rgb);
    EXPECT_EQ(outs[0].rgb, outs[2].rgb);
}

TEST(Denoiser, RefusesGuidesOfAnotherSize) {
    Synthetic s = Make(SmoothLight, Grey, 0.06f, 7);
    Image small(kW / 2, kH);
    EXPECT_THROW(Denoise(small, s.guides), core::InternalError);
}

// The rendered scene: the cached renderer at one sample a pixel, with and without the
// denoiser, against a 256-sample full render.
TEST(DenoisedRender, IsCloserToTheReferenceThanTheUndenoisedFrame) {
    RenderWorld world(testing::TestDevice(), testing::GoldenWorld());
    world.SetDynamic(testing::GoldenFigure());
    const Camera cam = LookAt({-3.0f, -3.0f, 2.2f}, {0.2f, 0, 0.5f}, 40, 160.0f / 90);
    RenderSettings s;
    s.width = 160;
    s.height = 90;
    s.seed = 9;
    s.lighting.sun_angle_deg = 1.5f;
    RenderSettings ref = s;
    ref.mode = RenderMode::kFull;
    ref.spp = 256;
    s.spp = 1;
    RenderSettings denoised = s;
    denoised.denoise = true;
    const Image reference = RenderFrame(world, cam, ref, 0);
    const Image plain = RenderFrame(world, cam, s, 0);
    RenderStats stats;
    const Image clean = RenderFrame(world, cam, denoised, 0, &stats);
    // At one sample a pixel the error is noise in the pixels the denoiser filters and
    // aliasing along edges, which it leaves: over the pixels it changed, the squared error
    // must fall by over 40% (about half here: on a figure a few pixels wide the filter has
    // little to average), and over the frame it must fall.
    double plain_sq = 0, clean_sq = 0;
    long changed = 0, kept = 0;
    for (size_t i = 0; i < plain.rgb.size(); ++i) {
        if (plain.rgb[i] == clean.rgb[i]) {
            ++kept;
            continue;
        }
        ++changed;
        plain_sq += std::pow(static_cast<double>(plain.rgb[i] - reference.rgb[i]), 2);
        clean_sq += std::pow(static_cast<double>(clean.rgb[i] - reference.rgb[i]), 2);
    }
    ASSERT_GT(changed, 0);
    EXPECT_LT(clean_sq, 0.6 * plain_sq) << changed << " values changed";
    EXPECT_LT(Rmse(clean, reference), Rmse(plain, reference));
    EXPECT_GT(stats.denoise_s, 0);
    // Pixels none of whose samples drew a random ray are exact already and stay as they are.
    EXPECT_GT(kept, static_cast<long>(plain.rgb.size() / 10));
}

TEST(DenoisedRender, AFixedCameraReusesItsStaticFrameWithItsGuides) {
    RenderWorld world(testing::TestDevice(), testing::GoldenWorld());
    world.SetDynamic(testing::GoldenFigure());
    const Camera cam = LookAt({0.2f, -4.5f, 1.2f}, {0.2f, 0, 0.6f}, 40, 96.0f / 54);
    RenderSettings s;
    s.width = 96;
    s.height = 54;
    s.spp = 2;
    s.denoise = true;
    RenderSettings fixed = s;
    fixed.fixed_camera = true;
    RenderFrame(world, cam, fixed, 0);  // renders the static frame
    RenderStats with, without;
    const Image reused = RenderFrame(world, cam, fixed, 0, &with);
    const Image direct = RenderFrame(world, cam, s, 0, &without);
    // Frame 0 copies pixels of frame 0's own static samples, and they bring their guides:
    // the frame denoises as the one rendered in full.
    EXPECT_LT(with.primary_rays, without.primary_rays / 2);
    EXPECT_LT(Rmse(reused, direct), 0.002);
}

TEST(DenoisedRender, RefusesAVarianceImage) {
    RenderWorld world(testing::TestDevice(), testing::GoldenWorld());
    RenderSettings s;
    s.width = 32;
    s.height = 18;
    s.spp = 4;
    s.denoise = true;
    Image standard_error;
    EXPECT_THROW(RenderFrame(world, LookAt({0, -4, 1}, {0, 0, 0.5f}, 40, 16.0f / 9), s, 0, nullptr,
                             &standard_error),
                 core::InputError);
}

}  // namespace
}  // namespace mocapnav::render
