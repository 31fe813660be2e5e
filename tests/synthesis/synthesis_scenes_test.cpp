// The whole synthesis on the paper's four scenes, with the shared clips.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "core/build_info.h"
#include "mocap/bvh.h"
#include "mocap/clip_library.h"
#include "mocap/forward_kinematics.h"
#include "motiondb/behaviour_classifier.h"
#include "planner/planner.h"
#include "scene/scene.h"
#include "support/test_data.h"
#include "synthesis/motion_synthesizer.h"

namespace mocapnav::synthesis {
namespace {
namespace fs = std::filesystem;

struct World {
    motiondb::MotionDatabase db;
    std::unique_ptr<MotionLibrary> library;
    planner::BoxModelParams box;
};

const World& Shared() {
    static const World w = [] {
        World x;
        const motiondb::DatabaseConfig config;
        const auto clips = mocap::LoadCollection(testing::SharedCmuDir(), "cmu");
        x.db = motiondb::MotionDatabase::Build(
            motiondb::MakeExamples(motiondb::PrepareSourceClips(clips, config), config), config,
            "tests");
        const auto character = std::find_if(clips.begin(), clips.end(),
                                            [](const auto& c) { return c.clip.name == "02_01"; });
        x.library = std::make_unique<MotionLibrary>(
            BuildMotionLibrary(character->clip, "02_01", clips, x.db));
        x.box = planner::BoxModelParams::FromPointHeights({0.12, 0.48, 0.97, 1.21, 1.38}, 1.57);
        return x;
    }();
    return w;
}

struct Result {
    scene::Scene scene;
    planner::PlanResult plan;
    std::vector<segment::ClassifiedSegment> segments;
};

Result Prepare(const std::string& name) {
    const World& w = Shared();
    Result r{scene::LoadScene(core::SourceDir() / "scenes" / (name + ".yaml")), {}, {}};
    planner::PlannerSettings ps;
    ps.seed = r.scene.seed;
    planner::Planner planner(r.scene, w.box, ps);
    r.plan = planner.Plan({r.scene.start.x, r.scene.start.y, r.scene.start.heading_rad},
                          {r.scene.goal.x, r.scene.goal.y, r.scene.goal.heading_rad});
    const motiondb::BehaviourClassifier classifier(w.db);
    r.segments = segment::ClassifySegments(
        r.plan.samples, segment::SegmentPath(r.plan.samples, w.box.Neutral(), 30, {}), classifier,
        w.box.Neutral(), w.db.config().vector, w.db.config().cutting.window_s);
    return r;
}

class PaperScene : public ::testing::TestWithParam<const char*> {};

TEST_P(PaperScene, FollowsThePathWithoutPenetratingAndTransitionsSmoothly) {
    MOCAPNAV_NEED_SHARED_DATA();
    const World& w = Shared();
    const Result r = Prepare(GetParam());
    ASSERT_TRUE(r.plan.solved());
    const SynthesisResult motion = Synthesize(*w.library, r.plan.samples, r.segments, w.box, {});
    ASSERT_EQ(motion.segments.size(), r.segments.size());
    for (size_t i = 0; i < motion.segments.size(); ++i)
        EXPECT_EQ(motion.segments[i].label, r.scene.expected_behaviours[i]);
    const QualityMetrics q = MeasureQuality(w.library->rig, motion.frames, 30, r.plan.samples,
                                            r.scene, motion.boundaries);
    EXPECT_LE(q.root_deviation_max_m, 0.15) << GetParam();
    EXPECT_EQ(q.penetrating_frames, 0) << GetParam() << " deepest " << q.penetration_max_m;
    // With the IK, no joint's angular speed jumps by more than 3 rad/s at a switch (the IK's
    // corrections are smoothed across it: 14.7 rad/s on composite before, 1.2 after).
    EXPECT_LE(q.transition_speed_jump_rps, 3.0) << GetParam();
    // No one-frame pelvis step over 5 mm (take-off and landing left out): cycles loop where
    // their ends match, with the residue spread over the cycle, and the ground speed is
    // inertialized at switches (18-44 mm before).
    EXPECT_LE(q.pelvis_step_max_m, 0.005) << GetParam() << " at frame " << q.pelvis_step_frame;
    // Before the foot IK pass, inertialized switches carry velocity through (measured ~0).
    SynthesisParams no_ik;
    no_ik.foot_ik = false;
    const SynthesisResult raw = Synthesize(*w.library, r.plan.samples, r.segments, w.box, no_ik);
    EXPECT_LT(LargestAngularSpeedJump(raw.frames, raw.boundaries, 30), 1.0) << GetParam();
    // The IK pass cuts foot skating by at least half, to at most 0.05 m/s (the issue's
    // targets). Measured on CMU data 2026-12-17: the feet come down on their spots instead of
    // gliding in, and a step's swing carries the plant's correction (walk-bend-walk's cut was
    // 4% when the feet caught up with their plants low over the floor).
    const double planted = FootSkating(w.library->rig, motion.frames, 30),
                 unplanted = FootSkating(w.library->rig, raw.frames, 30);
    std::printf("%s: foot skating %.4f m/s without IK, %.4f with\n", GetParam(), unplanted,
                planted);
    EXPECT_LE(planted, 0.05) << GetParam();
    EXPECT_LE(planted, 0.5 * unplanted) << GetParam();
    // No foot goes into the floor: the ankles stay near their lowest height in the opening
    // walk (within 3 cm), also when the pelvis sinks to pass under a beam (it once sank them
    // 10 cm).
    const mocap::Skeleton& skeleton = *w.library->rig.skeleton;
    auto lowest_ankle = [&](int first, int last) {
        double lowest = 1e300;
        Eigen::Matrix3Xd p;
        for (int f = first; f <= last; ++f) {
            PoseJointPositions(skeleton, motion.frames[static_cast<size_t>(f)].pose, p);
            for (int side = 0; side < 2; ++side)
                lowest = std::min(lowest, p(1, w.library->rig.ankle[static_cast<size_t>(side)]));
        }
        return lowest * w.library->rig.unit_to_m;
    };
    const double walking =
        lowest_ankle(motion.segments[0].first_frame, motion.segments[0].last_frame);
    EXPECT_GT(lowest_ankle(0, static_cast<int>(motion.frames.size()) - 1), walking - 0.03)
        << GetParam();
}

INSTANTIATE_TEST_SUITE_P(All, PaperScene,
                         ::testing::Values("walk-around", "walk-jump-walk", "walk-bend-walk",
                                           "composite"),
                         [](const auto& p) {
                             std::string n = p.param;
                             for (char& c : n) c = c == '-' ? '_' : c;
                             return n;
                         });

TEST(SynthesizedBvh, ReadsBackWithTheSameFrames) {
    MOCAPNAV_NEED_SHARED_DATA();
    const World& w = Shared();
    const Result r = Prepare("composite");
    const SynthesisResult motion = Synthesize(*w.library, r.plan.samples, r.segments, w.box, {});
    const fs::path file = testing::ScratchDir("synthesis_bvh") / "motion.bvh";
    mocap::WriteBvhFile(file, ToBvh(*w.library, motion));
    const mocap::Clip back =
        mocap::ClipFromDocument(mocap::ReadBvhFile(file), "back", w.library->rig.unit_to_m);
    ASSERT_EQ(back.num_frames(), static_cast<int>(motion.frames.size()));
    EXPECT_NEAR(back.frame_time_s, 1.0 / 30, 1e-12);
    const mocap::JointPositions pos = mocap::ComputeJointPositions(back);
    Eigen::Matrix3Xd p;
    for (int f = 0; f < back.num_frames(); f += 7) {
        PoseJointPositions(*w.library->rig.skeleton, motion.frames[static_cast<size_t>(f)].pose, p);
        for (int j = 0; j < p.cols(); ++j) {
            const Eigen::Vector3d scene =
                w.library->rig.SceneFromFile() * Eigen::Vector3d(p.col(j));
            EXPECT_LT((pos.At(f, j) - scene).norm(), 1e-4) << "frame " << f << " joint " << j;
        }
    }
}

}  // namespace
}  // namespace mocapnav::synthesis
