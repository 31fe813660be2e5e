// The whole-body separation check between characters.
#include <gtest/gtest.h>

#include "crowd/body_separation.h"

namespace mocapnav::crowd {
namespace {

Capsule Upright(double x, double y, double r = 0.2) { return {{x, y, 0.1}, {x, y, 1.6}, r}; }

TEST(BodySeparation, CapsuleGapIsSegmentDistanceLessBothRadii) {
    EXPECT_NEAR(CapsuleGap(Upright(0, 0), Upright(1, 0)), 0.6, 1e-12);
    const Capsule lying{{-1, 0.5, 1.0}, {1, 0.5, 1.0}, 0.1};
    EXPECT_NEAR(CapsuleGap(Upright(0, 0), lying), 0.5 - 0.3, 1e-12);
    const Capsule above{{0, 0, 2.0}, {0, 0, 3.0}, 0.1};
    EXPECT_NEAR(CapsuleGap(Upright(0, 0), above), 0.4 - 0.3, 1e-12);
    const Capsule point{{0.2, 0, 0.5}, {0.2, 0, 0.5}, 0.05};
    EXPECT_NEAR(CapsuleGap(Upright(0, 0), point), -0.05, 1e-12);  // a sphere half inside
}

// Two bodies 2 m apart walking towards each other, 0.1 m a frame each, then standing.
std::vector<BodyTrack> Approaching(int frames) {
    std::vector<BodyTrack> t(2);  // unnamed: GCC 12 misreads a name's copy at -O3 (-Wrestrict)
    for (int f = 0; f < frames; ++f) {
        t[0].poses.push_back({Upright(-1 + 0.1 * f, 0)});
        t[1].poses.push_back({Upright(1 - 0.1 * f, 0)});
    }
    return t;
}

TEST(BodySeparation, FindsThePairAndTheFramesUnderTheMargin) {
    // Gaps 1.6, 1.4, ... 0.2, 0.0 (frame 8) then standing at 0.0 from frame 8 to 11.
    const SeparationReport r = CheckSeparation(Approaching(9), 12, 0.1);
    EXPECT_NEAR(r.min_m, 0.0, 1e-9);
    EXPECT_EQ(r.a, 0);
    EXPECT_EQ(r.b, 1);
    EXPECT_EQ(r.frame, 8);
    ASSERT_EQ(r.under_margin.size(), 1u);
    EXPECT_EQ(r.under_margin[0].first_frame, 8);
    EXPECT_EQ(r.under_margin[0].last_frame, 11);
}

TEST(BodySeparation, ABodyThatLeftIsNotThere) {
    std::vector<BodyTrack> t = Approaching(8);  // closest 0.2 at frame 7
    t[1].leaves = true;
    const SeparationReport r = CheckSeparation(t, 20, 0.1);
    EXPECT_NEAR(r.min_m, 0.2, 1e-9);
    EXPECT_TRUE(r.under_margin.empty());
    // Starting 5 frames later, it meets the other (standing from frame 7) at its last pose,
    // frame 12, and is gone after.
    t[1].first_frame = 5;
    const SeparationReport later = CheckSeparation(t, 20, 0.1);
    EXPECT_NEAR(later.min_m, 0.2, 1e-9);
    EXPECT_EQ(later.frame, 12);
}

}  // namespace
}  // namespace mocapnav::crowd
