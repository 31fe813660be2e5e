#include "segment/path_segmenter.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/build_info.h"
#include "mocap/clip_library.h"
#include "planner/planner.h"
#include "scene/scene.h"
#include "support/test_data.h"

namespace mocapnav::segment {
namespace {
namespace fs = std::filesystem;

const planner::BoxHeights kNeutral = {0.12, 0.48, 0.97, 1.21, 1.38};

// A straight path at 1.2 m/s, 30 fps, with the feet box raised by `rise` on [a, b] (ramps of
// `ramp` frames) and the head lowered by `drop` on [c, d].
std::vector<planner::PathSample> Synthetic(int frames, int a, int b, double rise, int c, int d,
                                           double drop, int ramp) {
    std::vector<planner::PathSample> path(static_cast<size_t>(frames));
    auto bump = [&](int f, int lo, int hi) {
        if (f < lo - ramp || f > hi + ramp) return 0.0;
        if (f < lo) return static_cast<double>(f - (lo - ramp)) / ramp;
        if (f > hi) return static_cast<double>((hi + ramp) - f) / ramp;
        return 1.0;
    };
    for (int f = 0; f < frames; ++f) {
        planner::PathSample& s = path[static_cast<size_t>(f)];
        s.t_s = f / 30.0;
        s.s_m = 1.2 * s.t_s;
        s.position = {s.s_m, 0};
        s.heights = kNeutral;
        s.heights[0] += rise * bump(f, a, b);
        s.heights[1] += 0.7 * rise * bump(f, a, b);
        s.heights[4] -= drop * bump(f, c, d);
        s.heights[3] -= 0.6 * drop * bump(f, c, d);
    }
    return path;
}

TEST(SegmentPath, KnownStepsGiveEventsWithTheirMargins) {
    SegmentationParams p;
    p.margin_s = 0.2;  // 6 frames
    const auto path = Synthetic(300, 60, 80, 0.3, 180, 200, 0.4, 5);
    const auto segs = SegmentPath(path, kNeutral, 30, p);
    ASSERT_EQ(segs.size(), 5u);
    EXPECT_FALSE(segs[0].event);
    EXPECT_TRUE(segs[1].event);
    EXPECT_FALSE(segs[2].event);
    EXPECT_TRUE(segs[3].event);
    EXPECT_FALSE(segs[4].event);
    // An event runs from the last neutral frame before the change (55) to the first neutral
    // frame after it (85).
    EXPECT_EQ(segs[1].first, 55 - 6);
    EXPECT_EQ(segs[1].last, 85 + 6);
    EXPECT_GE(segs[1].peak, 60);
    EXPECT_LE(segs[1].peak, 80);
    EXPECT_EQ(segs[3].first, 175 - 6);
    EXPECT_EQ(segs[3].last, 205 + 6);
    // The pieces cover every frame once, in order.
    int next = 0;
    for (const PathSegment& s : segs) {
        EXPECT_EQ(s.first, next);
        next = s.last + 1;
    }
    EXPECT_EQ(next, 300);
    const SegmentParams jp = ComputeSegmentParams(path, segs[1], kNeutral);
    EXPECT_NEAR(jp.jump_height_m, 0.3, 1e-12);
    EXPECT_NEAR(jp.speed_mps, 1.2, 1e-9);
    EXPECT_NEAR(jp.obstacle_s_m, 1.2 * segs[1].peak / 30.0, 1e-9);
    EXPECT_NEAR(ComputeSegmentParams(path, segs[3], kNeutral).bend_depth_m, 0.4, 1e-12);
}

// Two lowerings whose margins meet are one event: the body stays down from one obstacle to
// the next. A flat path is one segment.
TEST(SegmentPath, CloseLoweringsMergeAndAFlatPathIsOneSegment) {
    SegmentationParams p;
    p.margin_s = 0.5;  // 15 frames: the two drops below are 20 frames apart
    auto path = Synthetic(300, -100, -90, 0, 60, 80, 0.4, 5);
    const auto second = Synthetic(300, -100, -90, 0, 100, 120, 0.5, 5);
    for (size_t f = 100; f < 130; ++f) path[f].heights = second[f].heights;
    const auto segs = SegmentPath(path, kNeutral, 30, p);
    ASSERT_EQ(segs.size(), 3u);
    EXPECT_TRUE(segs[1].event);
    EXPECT_GE(segs[1].peak, 100);  // the deeper drop
    EXPECT_LE(segs[1].peak, 120);
    const auto flat = SegmentPath(Synthetic(100, -100, -90, 0, -100, -90, 0, 5), kNeutral, 30, p);
    ASSERT_EQ(flat.size(), 1u);
    EXPECT_FALSE(flat[0].event);
    EXPECT_TRUE(SegmentPath({}, kNeutral, 30, p).empty());
}

// A rise whose margins meet another event's stays an event of its own (merged into a crawl,
// the jump over a wall was lost, and the character crawled through the wall): the two share
// the frames between them.
TEST(SegmentPath, ARiseNextToAnotherEventStaysItsOwnEvent) {
    SegmentationParams p;
    p.margin_s = 0.5;
    for (const bool rise_first : {true, false}) {
        const auto path = rise_first ? Synthetic(300, 60, 80, 0.3, 100, 120, 0.4, 5)
                                     : Synthetic(300, 100, 120, 0.3, 60, 80, 0.4, 5);
        const auto segs = SegmentPath(path, kNeutral, 30, p);
        ASSERT_EQ(segs.size(), 4u) << rise_first;
        EXPECT_TRUE(segs[1].event && segs[2].event);
        EXPECT_EQ(segs[1].last + 1, segs[2].first);
        EXPECT_GE(segs[1].last, 85);  // each keeps its own frames, and the gap is halved
        EXPECT_LT(segs[1].last, 94);
        EXPECT_GE(segs[1].peak, 60);
        EXPECT_LE(segs[1].peak, 80);
        EXPECT_GE(segs[2].peak, 100);
        EXPECT_LE(segs[2].peak, 120);
        const SegmentParams jump = ComputeSegmentParams(path, segs[rise_first ? 1 : 2], kNeutral);
        const SegmentParams bend = ComputeSegmentParams(path, segs[rise_first ? 2 : 1], kNeutral);
        EXPECT_NEAR(jump.jump_height_m, 0.3, 1e-12);
        EXPECT_NEAR(bend.bend_depth_m, 0.4, 1e-12);
        EXPECT_NEAR(bend.jump_height_m, 0, 1e-12);  // the rise is not in the bend's frames
    }
}

// An event near the goal leaves a margin's frames for the walk out of it.
TEST(SegmentPath, ALandingBeforeTheGoalStillEndsWalking) {
    SegmentationParams p;
    p.margin_s = 0.5;  // 15 frames; the jump's own frames end at 85, the path at 109
    const auto segs = SegmentPath(Synthetic(110, 60, 80, 0.3, -100, -90, 0, 5), kNeutral, 30, p);
    ASSERT_EQ(segs.size(), 3u);
    EXPECT_TRUE(segs[1].event);
    EXPECT_FALSE(segs[2].event);
    EXPECT_EQ(segs[2].first, 95);
    EXPECT_EQ(segs[2].last, 109);
}

// Margins that leave one frame between two events, and one at the end of the path: no piece
// of one frame (it could not be resampled for the classifier); the neighbours take it.
TEST(SegmentPath, NoPieceOfOneFrame) {
    SegmentationParams p;
    // 15 frames: the jump ends at 100 with its margin, the bend starts at 102 and its own
    // frames end at 160, one before the path's last.
    p.margin_s = 0.5;
    const auto segs = SegmentPath(Synthetic(162, 60, 80, 0.3, 122, 155, 0.4, 5), kNeutral, 30, p);
    ASSERT_EQ(segs.size(), 3u);
    EXPECT_FALSE(segs[0].event);
    EXPECT_TRUE(segs[1].event);
    EXPECT_TRUE(segs[2].event);
    EXPECT_EQ(segs[1].first, 40);
    EXPECT_EQ(segs[1].last, 101);  // took frame 101
    EXPECT_EQ(segs[2].first, 102);
    EXPECT_EQ(segs[2].last, 161);  // took the path's last frame
    int next = 0;
    for (const PathSegment& s : segs) {
        EXPECT_EQ(s.first, next);
        EXPECT_GE(s.last - s.first + 1, 2);
        next = s.last + 1;
    }
    EXPECT_EQ(next, 162);
}

TEST(SegmentPath, SlowDriftIsNotAStrongChange) {
    auto path = Synthetic(200, -100, -90, 0, -100, -90, 0, 5);
    for (int f = 0; f < 200; ++f) path[static_cast<size_t>(f)].heights[2] += 0.001 * f;  // 0.03 m/s
    EXPECT_EQ(SegmentPath(path, kNeutral, 30, {}).size(), 1u);
}

// The paper's four scenes: planned, segmented and classified against the CMU database.
TEST(PaperScenes, LabelSequencesAreThePapers) {
    MOCAPNAV_NEED_SHARED_DATA();
    const motiondb::DatabaseConfig config;
    const auto clips = mocap::LoadCollection(testing::SharedCmuDir(), "cmu", config.labels);
    const motiondb::MotionDatabase db = motiondb::MotionDatabase::Build(
        motiondb::MakeExamples(motiondb::PrepareSourceClips(clips, config), config), config,
        "tests");
    const motiondb::BehaviourClassifier classifier(db);
    const planner::BoxModelParams params =
        planner::BoxModelParams::FromPointHeights(kNeutral, 1.57);
    for (const char* name : {"walk-around", "walk-jump-walk", "walk-bend-walk", "composite"}) {
        const scene::Scene s =
            scene::LoadScene(core::SourceDir() / "scenes" / (std::string(name) + ".yaml"));
        planner::PlannerSettings settings;
        settings.seed = s.seed;
        planner::Planner planner(s, params, settings);
        const auto plan = planner.Plan({s.start.x, s.start.y, s.start.heading_rad},
                                       {s.goal.x, s.goal.y, s.goal.heading_rad});
        ASSERT_TRUE(plan.solved()) << name;
        const auto classified = ClassifySegments(
            plan.samples, SegmentPath(plan.samples, kNeutral, settings.fps, {}), classifier,
            kNeutral, db.config().vector, db.config().cutting.window_s);
        std::vector<std::string> labels;
        for (const auto& c : classified) {
            labels.push_back(c.label);
            EXPECT_GT(c.classification.confidence, 0.5) << name;
        }
        EXPECT_EQ(labels, s.expected_behaviours) << name;
    }
}

}  // namespace
}  // namespace mocapnav::segment
