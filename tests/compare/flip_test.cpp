// FLIP on frames whose error follows from the paper's formulas by hand: identical frames
// give 0; uniform black against uniform white gives the colour pipeline's value for a HyAB
// distance of 100 (no features: 0.95 + (100^0.7 - 0.4 cmax) / (0.6 cmax) * 0.05, with
// cmax = HyAB(green, blue)^0.7 = 41.3); larger differences give larger errors; an edge moved
// by a pixel is seen by the feature pipeline.

#include "compare/flip.h"

#include <cmath>

#include <gtest/gtest.h>

namespace mocapnav::compare {
namespace {

Rgb8Image Uniform(int w, int h, std::uint8_t v) {
    return {w, h, std::vector<std::uint8_t>(static_cast<size_t>(3 * w * h), v)};
}

Rgb8Image Edge(int w, int h, int at) {
    Rgb8Image img = Uniform(w, h, 40);
    for (int y = 0; y < h; ++y)
        for (int x = at; x < w; ++x)
            for (int c = 0; c < 3; ++c) img.rgb[static_cast<size_t>(3 * (y * w + x) + c)] = 200;
    return img;
}

TEST(Flip, IdenticalFramesHaveNoError) {
    const Rgb8Image a = Edge(80, 40, 30);
    EXPECT_EQ(MeanFlip(a, a), 0.0);
}

TEST(Flip, BlackAgainstWhiteMatchesTheColourPipelineByHand) {
    const double cmax = std::pow(203.3, 0.7);
    const double expected = 0.95 + (std::pow(100.0, 0.7) - 0.4 * cmax) / (0.6 * cmax) * 0.05;
    const auto e = FlipErrorMap(Uniform(64, 48, 0), Uniform(64, 48, 255));
    EXPECT_NEAR(e[static_cast<size_t>(24 * 64 + 32)], expected, 0.005);
    EXPECT_NEAR(MeanFlip(Uniform(64, 48, 0), Uniform(64, 48, 255)), expected, 0.005);
}

TEST(Flip, LargerDifferencesGiveLargerErrors) {
    const Rgb8Image a = Uniform(48, 48, 100);
    double last = 0;
    for (int d : {2, 8, 32, 96}) {
        const double f = MeanFlip(a, Uniform(48, 48, static_cast<std::uint8_t>(100 + d)));
        EXPECT_GT(f, last) << d;
        EXPECT_LT(f, 1.0);
        last = f;
    }
}

TEST(Flip, AMovedEdgeIsSeenAlongTheEdgeOnly) {
    const auto e = FlipErrorMap(Edge(120, 40, 60), Edge(120, 40, 62));
    const auto at = [&](int x) { return e[static_cast<size_t>(20 * 120 + x)]; };
    EXPECT_GT(at(61), 0.5f);
    EXPECT_LT(at(10), 0.01f);
    EXPECT_LT(at(110), 0.01f);
}

TEST(Flip, SizesMustAgree) {
    EXPECT_THROW(MeanFlip(Uniform(8, 8, 0), Uniform(9, 8, 0)), std::exception);
}

}  // namespace
}  // namespace mocapnav::compare
