// The per-pixel noise test on generated frames whose noise is known: Gaussian noise of a
// given standard error (rounded to 8 bits as a PNG would) is explained by its standard error,
// while a shifted patch of a few pixels is not.

#include "compare/noise_test.h"

#include <random>

#include <gtest/gtest.h>

namespace mocapnav::compare {
namespace {

constexpr int kW = 160, kH = 90;

// A smooth gradient with noise of standard error `se` (8-bit steps) and its se image.
void NoisyFrame(std::uint32_t seed, double se, Rgb8Image& img, StandardErrorImage& err) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0, se);
    img = {kW, kH, std::vector<std::uint8_t>(3 * kW * kH)};
    err = {kW, kH, 16, std::vector<float>(3 * kW * kH, static_cast<float>(se))};
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x)
            for (int c = 0; c < 3; ++c) {
                const double v = 60 + x + 0.5 * y + 20 * c + noise(rng);
                img.rgb[static_cast<size_t>(3 * (y * kW + x) + c)] =
                    static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
            }
}

TEST(NoiseTest, UnbiasedRendersOfKnownNoiseRarelyFail) {
    int frames_with_any = 0;
    for (std::uint32_t k = 0; k < 40; ++k) {
        Rgb8Image a, b;
        StandardErrorImage sa, sb;
        NoisyFrame(2 * k, 3.0, a, sa);
        NoisyFrame(2 * k + 1, 3.0, b, sb);
        const NoiseTestResult r = NoiseTest(a, b, sa, sb, {});
        EXPECT_EQ(r.tested, 3L * kW * kH);
        EXPECT_GT(r.max_t, 2.0) << "the frames differ";
        frames_with_any += r.significant > 0;
    }
    // alpha = 0.01 a frame: 40 frames should see about 0.4, and 3 is very unlikely.
    EXPECT_LE(frames_with_any, 3);
}

TEST(NoiseTest, AShiftedPatchIsSignificantAndMasksHideIt) {
    Rgb8Image a, b;
    StandardErrorImage sa, sb;
    NoisyFrame(1, 2.0, a, sa);
    NoisyFrame(2, 2.0, b, sb);
    for (int y = 40; y < 46; ++y)
        for (int x = 80; x < 84; ++x)
            for (int c = 0; c < 3; ++c) b.rgb[static_cast<size_t>(3 * (y * kW + x) + c)] = 250;
    const NoiseTestResult r = NoiseTest(a, b, sa, sb, {});
    EXPECT_GE(r.significant, 3 * 24 - 3);
    EXPECT_NEAR(r.significant_fraction, 24.0 / (kW * kH), 2.0 / (kW * kH));
    EXPECT_GE(r.max_x, 80);
    EXPECT_LT(r.max_x, 84);
    const NoiseTestResult masked = NoiseTest(a, b, sa, sb, {}, {{78, 38, 10, 10}});
    EXPECT_LE(masked.significant, 3);
    EXPECT_EQ(masked.tested, 3L * (kW * kH - 100));
}

TEST(NoiseTest, LargerNoiseExplainsLargerDifferences) {
    Rgb8Image a, b;
    StandardErrorImage sa, sb;
    NoisyFrame(1, 1.0, a, sa);
    b = a;
    for (auto& v : b.rgb) v = static_cast<std::uint8_t>(std::min(255, v + 12));
    EXPECT_GT(NoiseTest(a, b, sa, sa, {}).significant_fraction, 0.9);
    for (auto& v : sa.se) v = 8;
    EXPECT_EQ(NoiseTest(a, b, sa, sa, {}).significant, 0);
}

TEST(NoiseTest, SizesMustAgree) {
    Rgb8Image a, b;
    StandardErrorImage sa, sb;
    NoisyFrame(1, 1.0, a, sa);
    NoisyFrame(2, 1.0, b, sb);
    sb.width = kW / 2;
    EXPECT_THROW(NoiseTest(a, b, sa, sb, {}), std::exception);
}

}  // namespace
}  // namespace mocapnav::compare
