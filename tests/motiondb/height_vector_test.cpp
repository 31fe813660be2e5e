#include "motiondb/height_vector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/error.h"
#include "mocap/clip_library.h"
#include "motiondb/clip_analysis.h"
#include "support/test_data.h"

namespace mocapnav::motiondb {
namespace {

// ---- validity ------------------------------------------------------------------------

TEST(ObservedPointModel, UnknownPointOrBodyPartIsAnErrorWithLine) {
    const auto dir = testing::ScratchDir("points_yaml");
    {
        std::ofstream(dir / "bad_part.yaml") << "feet:\n  left_foot: 0.5\n  left_fot: 0.5\n";
        std::ofstream(dir / "bad_point.yaml") << "head: {head: 1}\nneck: {head: 1}\n";
    }
    try {
        ObservedPointModel::FromYaml(dir / "bad_part.yaml");
        FAIL();
    } catch (const core::InputError& e) {
        EXPECT_EQ(e.where().line, 3) << e.what();
        EXPECT_NE(std::string(e.what()).find("feet.left_fot"), std::string::npos) << e.what();
    }
    try {
        ObservedPointModel::FromYaml(dir / "bad_point.yaml");
        FAIL();
    } catch (const core::InputError& e) {
        EXPECT_EQ(e.where().line, 2) << e.what();
    }
}

// ---- behaviour on constructed series -------------------------------------------------

TEST(HeightVector, ResamplingKeepsEndsAndLinearSeries) {
    Eigen::MatrixXd rows(kNumPoints, 7);
    for (int c = 0; c < 7; ++c) rows.col(c).setConstant(0.1 * c);
    const Eigen::MatrixXd r = ResampleRows(rows, 13);
    ASSERT_EQ(r.cols(), 13);
    EXPECT_DOUBLE_EQ(r(0, 0), 0.0);
    EXPECT_NEAR(r(4, 12), 0.6, 1e-12);
    for (int c = 0; c < 13; ++c) EXPECT_NEAR(r(2, c), 0.05 * c, 1e-12);
}

Eigen::MatrixXd Bump(int frames, int at, double height, bool up) {
    Eigen::MatrixXd rows = Eigen::MatrixXd::Ones(kNumPoints, frames);
    for (int c = 0; c < frames; ++c) {
        const double g = height * std::exp(-0.5 * std::pow((c - at) / 8.0, 2));
        rows.col(c).array() += up ? g : -g;
    }
    return rows;
}

TEST(HeightVector, TimeCentringPutsThePeakAtTheMiddle) {
    for (CentreRule rule : {CentreRule::kHighestPeak, CentreRule::kLargestExcursion}) {
        HeightVectorParams p;
        p.m = 500;
        p.centre = rule;
        const HeightVector hv = MakeHeightVector(Bump(300, 240, 0.4, true), p);
        const Eigen::MatrixXd rows = UnstackRows(hv.values, kNumPoints);
        Eigen::Index peak = 0;
        rows.row(4).maxCoeff(&peak);
        EXPECT_EQ(peak, p.m / 2) << CentreRuleName(rule);
        // Hold-ends padding: the shifted-out border repeats the last value, no zeros.
        EXPECT_NEAR(rows(0, p.m - 1), rows(0, p.m - 2), 1e-9);
        EXPECT_GT(rows.minCoeff(), 0.99);
    }
}

TEST(HeightVector, LargestExcursionCentresADipWhereTheHighestPeakCannot) {
    HeightVectorParams p;
    p.m = 200;
    p.centre = CentreRule::kLargestExcursion;
    const HeightVector hv = MakeHeightVector(Bump(100, 20, 0.5, /*up=*/false), p);
    Eigen::Index low = 0;
    UnstackRows(hv.values, kNumPoints).row(4).minCoeff(&low);
    EXPECT_EQ(low, p.m / 2);
}

TEST(HeightVector, StackAndUnstackAreInverse) {
    const Eigen::MatrixXd rows = Eigen::MatrixXd::Random(kNumPoints, 11);
    EXPECT_TRUE(UnstackRows(StackRows(rows), kNumPoints).isApprox(rows));
    EXPECT_DOUBLE_EQ(StackRows(rows)[11 * 2 + 3], rows(2, 3));
}

// ---- behaviour on the shared clips ----------------------------------------------------

TEST(SharedHeights, BendingClipLowersHeadAndShouldersWhileFeetStayDown) {
    MOCAPNAV_NEED_SHARED_DATA();
    const mocap::Clip clip = mocap::LoadClipAnywhere(testing::SharedCmuDir() / "02_06.bvh", 0);
    const ClipAnalysis a = AnalyseClip(clip, "02_06.bvh");
    const Eigen::MatrixXd& h = a.heights;
    Eigen::Index deepest = 0;
    h.row(4).minCoeff(&deepest);
    const double head_drop = h.row(4).maxCoeff() - h(4, deepest);
    const double spine_drop = h.row(3).maxCoeff() - h(3, deepest);
    EXPECT_GT(head_drop, 0.5);  // the paper's Fig. 5b: head and shoulders go down ...
    EXPECT_GT(spine_drop, 0.3);
    EXPECT_LT(h(0, deepest), 0.2);  // ... while the feet stay on the floor
    const double pelvis_median = h.row(2).mean();
    EXPECT_GT(h(2, deepest), pelvis_median - 0.35);  // and the waist stays roughly up
}

TEST(SharedHeights, WalkingHeightsAreOrderedAndFeetTouchTheFloor) {
    MOCAPNAV_NEED_SHARED_DATA();
    const mocap::Clip clip = mocap::LoadClipAnywhere(testing::SharedCmuDir() / "02_01.bvh", 0);
    const ClipAnalysis a = AnalyseClip(clip, "02_01.bvh");
    for (Eigen::Index f = 0; f < a.heights.cols(); ++f) {
        for (int p = 1; p < kNumPoints; ++p) ASSERT_GT(a.heights(p, f), a.heights(p - 1, f)) << f;
    }
    EXPECT_LT(a.heights.row(0).minCoeff(), 0.15);
    EXPECT_GE(a.heights.row(0).minCoeff(), 0.0);
}

}  // namespace
}  // namespace mocapnav::motiondb
