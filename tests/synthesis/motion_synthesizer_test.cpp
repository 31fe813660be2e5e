// The whole synthesis on the paper's four scenes, with the shared clips.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>

#include "anim/body_capsules.h"
#include "body/body_checks.h"
#include "body/skinned_body.h"
#include "core/build_info.h"
#include "mocap/body_parts.h"
#include "mocap/bvh.h"
#include "mocap/clip_library.h"
#include "mocap/forward_kinematics.h"
#include "motiondb/behaviour_classifier.h"
#include "planner/planner.h"
#include "scene/scene.h"
#include "support/test_data.h"
#include "synthesis/crawl/crawl_support_planting.h"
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

// The skinned body drawn over a motion: closed and 2-manifold, its volume within 5% of the
// bind pose's in every frame, its lowest point at most 1 cm under the floor, no limb in
// another part by more than 1 cm, and no fold at a hip deeper than 4 cm (a deep bend folds
// the belly onto the thigh).
void ExpectTheBodyHolds(const World& w, const SynthesisResult& motion, const std::string& name) {
    const mocap::Clip clip =
        mocap::ClipFromDocument(ToBvh(*w.library, motion), name, w.library->rig.unit_to_m);
    const body::SkinnedBody body =
        body::SkinnedBody::Of(clip, mocap::MapBodyParts(*clip.skeleton, clip.name));
    EXPECT_TRUE(body::CheckTopology(body.mesh().triangles).closed_manifold()) << name;
    const body::BodyMotionCheck check = body::CheckBodyMotion(body, clip);
    EXPECT_LE(check.volume_deviation_max, 0.05) << name;
    EXPECT_GE(check.lowest_point_m, -0.01)
        << name << ": " << check.lowest_part << " at frame " << check.lowest_frame;
    EXPECT_LE(check.interpenetration_max_m, 0.01) << name << ": " << check.interpenetration_parts
                                                  << " at frame " << check.interpenetration_frame;
    EXPECT_LE(check.fold_max_m, 0.04) << name << ": " << check.fold_parts;
}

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
    ExpectTheBodyHolds(w, motion, GetParam());
}

INSTANTIATE_TEST_SUITE_P(All, PaperScene,
                         ::testing::Values("walk-around", "walk-jump-walk", "walk-bend-walk",
                                           "composite"),
                         [](const auto& p) {
                             std::string n = p.param;
                             for (char& c : n) c = c == '-' ? '_' : c;
                             return n;
                         });

// The penetration metric on a motion walked through a crate it was never planned around:
// the frames inside it by more than the tolerance, as runs that together are the count, and
// the deepest frame among them.
TEST(Penetration, ACrateOnThePathIsEnteredInRunsOfFrames) {
    MOCAPNAV_NEED_SHARED_DATA();
    const World& w = Shared();
    const Result r = Prepare("walk-around");
    ASSERT_TRUE(r.plan.solved());
    const SynthesisResult motion = Synthesize(*w.library, r.plan.samples, r.segments, w.box, {});
    scene::Scene crossed = r.scene;
    const planner::PathSample& mid = r.plan.samples[r.plan.samples.size() / 2];
    scene::Obstacle crate;
    crate.center = {mid.position.x(), mid.position.y(), 0.5};
    crate.size = {0.4, 0.4, 1.0};
    crossed.obstacles.push_back(crate);
    const QualityMetrics q = MeasureQuality(w.library->rig, motion.frames, 30, r.plan.samples,
                                            crossed, motion.boundaries);
    EXPECT_GT(q.penetrating_frames, 5);
    EXPECT_GT(q.penetration_max_m, 0.1) << "through the crate's middle";
    int in_runs = 0;
    bool deepest_in_a_run = false;
    for (const auto& [a, b] : q.penetrating_runs) {
        ASSERT_LE(a, b);
        in_runs += b - a + 1;
        deepest_in_a_run |= a <= q.penetration_max_frame && q.penetration_max_frame <= b;
        for (int f = a; f <= b; ++f)
            EXPECT_LT(q.frame_clearance_m[static_cast<size_t>(f)], -kPenetrationToleranceM);
        if (a > 0) {
            EXPECT_GE(q.frame_clearance_m[static_cast<size_t>(a - 1)], -kPenetrationToleranceM);
        }
    }
    EXPECT_EQ(in_runs, q.penetrating_frames);
    EXPECT_TRUE(deepest_in_a_run);
    for (size_t i = 1; i < q.penetrating_runs.size(); ++i)
        EXPECT_GT(q.penetrating_runs[i][0], q.penetrating_runs[i - 1][1] + 1) << "runs apart";
}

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

// A box beside a straight walk that the right hand swings 2.5 cm into (the generated maze's
// box: 2.8 cm): KeepArmsClear turns the shoulder away, a few degrees eased in and out, and moves
// nothing but the arms.
TEST(ArmClearance, AHandSwingingIntoABoxBesideThePathIsTurnedAway) {
    MOCAPNAV_NEED_SHARED_DATA();
    const World& w = Shared();
    const CharacterRig& rig = w.library->rig;
    const Result r = Prepare("walk-jump-walk");  // it walks straight along +x to the wall
    ASSERT_TRUE(r.plan.solved());
    const SynthesisResult motion = Synthesize(*w.library, r.plan.samples, r.segments, w.box, {});
    const int f0 = 30, reach = 12;
    ASSERT_GT(motion.segments[0].last_frame, f0 + reach);
    // How far right (-y) each joint gets over frames f0 +- reach, and how far along x.
    Eigen::Matrix3Xd p;
    std::vector<double> right(static_cast<size_t>(rig.skeleton->num_joints()), -1e300);
    double x_from = 1e300, x_to = -1e300;
    for (int f = f0 - reach; f <= f0 + reach; ++f) {
        PoseJointPositions(*rig.skeleton, motion.frames[static_cast<size_t>(f)].pose, p);
        for (int j = 0; j < p.cols(); ++j) {
            const Eigen::Vector3d q = rig.SceneFromFile() * Eigen::Vector3d(p.col(j));
            right[static_cast<size_t>(j)] = std::max(right[static_cast<size_t>(j)], -q.y());
            if (j == 0) x_from = std::min(x_from, q.x()), x_to = std::max(x_to, q.x());
        }
    }
    double hand = -1e300, body = -1e300;  // the arms' and the rest's rightmost capsule surface
    for (const BodyCapsule& c : BodyCapsules(rig)) {
        const double out =
            std::max(right[static_cast<size_t>(c.from)], right[static_cast<size_t>(c.to)]) +
            c.radius_m;
        // The right forearm and hand: joints of arm radius reaching 15 cm right of the pelvis.
        const bool arm = c.radius_m < 0.05 && right[static_cast<size_t>(c.to)] > right[0] + 0.15;
        double& side = arm ? hand : body;
        side = std::max(side, out);
    }
    ASSERT_GT(hand, body + 0.06);  // the hand swings clear of the body by more than the margins
    scene::Scene beside;
    scene::Obstacle box;
    box.size = {x_to - x_from, 0.4, 2.0};
    box.center = {0.5 * (x_from + x_to), -(hand - 0.025) - 0.2, 1.0};
    beside.obstacles.push_back(box);
    const auto before = FrameClearances(rig, motion.frames, beside, 2.0);
    ASSERT_LT(*std::min_element(before.begin(), before.end()), -0.02);

    std::vector<SynthFrame> frames = motion.frames;
    const ArmClearanceReport report = KeepArmsClear(rig, beside, frames, 30);
    const auto after = FrameClearances(rig, frames, beside, 2.0);
    EXPECT_GT(*std::min_element(after.begin(), after.end()), 0.0);
    EXPECT_GT(report.frames_turned, 0);
    EXPECT_LT(report.largest_turn_rad, 8 * M_PI / 180);
    // Only the arms moved: the root, the legs and the spine keep their poses; far from the box
    // (a second either side) nothing moved.
    for (size_t f = 0; f < frames.size(); ++f) {
        const Pose &a = motion.frames[f].pose, &b = frames[f].pose;
        EXPECT_EQ(a.root_position, b.root_position);
        int changed = 0;
        for (size_t j = 0; j < a.rotations.size(); ++j)
            changed += a.rotations[j].coeffs() != b.rotations[j].coeffs() ? 1 : 0;
        EXPECT_LE(changed, 2) << "frame " << f;  // the two shoulders at most
        if (std::abs(static_cast<int>(f) - f0) > 30 + reach) {
            EXPECT_EQ(changed, 0) << "frame " << f;
        }
    }
    // The turn is eased: the arms' angular speeds change gently (a turn switched on in one
    // frame would jump by its few degrees times 30 fps, over 1 rad/s).
    std::vector<int> every_frame(frames.size() - 2);
    for (size_t i = 0; i < every_frame.size(); ++i) every_frame[i] = static_cast<int>(i) + 2;
    EXPECT_LT(LargestAngularSpeedJump(frames, every_frame, 30),
              LargestAngularSpeedJump(motion.frames, every_frame, 30) + 0.3);

    // The same box lowered onto the arm from above (its bottom 2.5 cm into the capsule that
    // reaches farthest out) is no side: turning the arm away from it would push the hand down.
    // The hand keeps its height (only a clavicle beside the box's edge may turn, level).
    scene::Scene above = beside;
    above.obstacles[0].size.y() = 0.4;
    above.obstacles[0].center.y() = -(hand - 0.08 + 0.2);  // over the last 8 cm of the swing
    double top = -1e300;
    for (int f = f0 - reach; f <= f0 + reach; ++f) {
        PoseJointPositions(*rig.skeleton, motion.frames[static_cast<size_t>(f)].pose, p);
        for (const BodyCapsule& c : BodyCapsules(rig)) {
            const Eigen::Vector3d q = rig.SceneFromFile() * Eigen::Vector3d(p.col(c.to));
            if (-q.y() + c.radius_m > hand - 0.08) top = std::max(top, q.z() + c.radius_m);
        }
    }
    above.obstacles[0].center.z() = top - 0.025 + 1.0;
    std::vector<SynthFrame> under = motion.frames;
    const auto touching = FrameClearances(rig, under, above, 2.0);
    ASSERT_LT(*std::min_element(touching.begin(), touching.end()), -0.01);
    KeepArmsClear(rig, above, under, 30);
    Eigen::Matrix3Xd q;
    for (size_t f = 0; f < under.size(); ++f) {
        PoseJointPositions(*rig.skeleton, motion.frames[f].pose, p);
        PoseJointPositions(*rig.skeleton, under[f].pose, q);
        for (const SupportChain& chain : CrawlSupportChains(rig)) {
            if (!chain.arm) continue;
            const int hand_joint = chain.joints[2];
            const double was = (rig.SceneFromFile() * Eigen::Vector3d(p.col(hand_joint))).z();
            const double now = (rig.SceneFromFile() * Eigen::Vector3d(q.col(hand_joint))).z();
            EXPECT_GT(now, was - 0.002) << "frame " << f;
        }
    }
}

// A low box beside a straight walk that the right foot steps 2.5 cm into (a take-off blended
// into a wall turned to the path: 11 cm): KeepFeetClear moves the foot out across the box's
// side by leg IK, eased in and out, and moves nothing but the legs. The jump's own wall, under
// the feet as they pass over it, is no side: nothing moves for it.
TEST(FootClearance, AFootSteppingIntoALowBoxBesideThePathIsMovedOut) {
    MOCAPNAV_NEED_SHARED_DATA();
    const World& w = Shared();
    const CharacterRig& rig = w.library->rig;
    const Result r = Prepare("walk-jump-walk");  // it walks straight along +x to the wall
    ASSERT_TRUE(r.plan.solved());
    const SynthesisResult motion = Synthesize(*w.library, r.plan.samples, r.segments, w.box, {});
    const int f0 = 30, reach = 12;
    ASSERT_GT(motion.segments[0].last_frame, f0 + reach);
    // How far right (-y) the right foot's capsules reach over frames f0 +- reach, and where.
    Eigen::Matrix3Xd p;
    double right = -1e300, x_from = 1e300, x_to = -1e300;
    const std::vector<int> foot = rig.FootPoints(1);
    for (int f = f0 - reach; f <= f0 + reach; ++f) {
        PoseJointPositions(*rig.skeleton, motion.frames[static_cast<size_t>(f)].pose, p);
        for (const BodyCapsule& c : BodyCapsules(rig)) {
            if (std::find(foot.begin(), foot.end(), c.to) == foot.end()) continue;
            const Eigen::Vector3d q = rig.SceneFromFile() * Eigen::Vector3d(p.col(c.to));
            right = std::max(right, -q.y() + c.radius_m);
            x_from = std::min(x_from, q.x());
            x_to = std::max(x_to, q.x());
        }
    }
    ASSERT_GT(right, 0.05);  // the right foot steps right of the path
    scene::Scene beside;
    scene::Obstacle box;
    box.size = {x_to - x_from, 0.4, 0.15};
    box.center = {0.5 * (x_from + x_to), -(right - 0.025) - 0.2, 0.075};
    beside.obstacles.push_back(box);
    const auto before = FrameClearances(rig, motion.frames, beside, 2.0);
    ASSERT_LT(*std::min_element(before.begin(), before.end()), -0.02);

    std::vector<SynthFrame> frames = motion.frames;
    const FootClearanceReport report = KeepFeetClear(rig, beside, frames);
    const auto after = FrameClearances(rig, frames, beside, 2.0);
    EXPECT_GT(*std::min_element(after.begin(), after.end()), -0.002);
    EXPECT_GT(report.frames_moved, 0);
    EXPECT_LT(report.largest_move_m, 0.05);
    // Only the right leg moved (hip, knee and ankle); far from the box nothing did.
    const std::array<int, 3> leg = {rig.skeleton->parent(rig.skeleton->parent(rig.ankle[1])),
                                    rig.skeleton->parent(rig.ankle[1]), rig.ankle[1]};
    for (size_t f = 0; f < frames.size(); ++f) {
        const Pose &a = motion.frames[f].pose, &b = frames[f].pose;
        EXPECT_EQ(a.root_position, b.root_position);
        for (size_t j = 0; j < a.rotations.size(); ++j) {
            const bool changed = a.rotations[j].coeffs() != b.rotations[j].coeffs();
            const bool in_leg = std::find(leg.begin(), leg.end(), static_cast<int>(j)) != leg.end();
            EXPECT_FALSE(changed && (!in_leg || std::abs(static_cast<int>(f) - f0) > 2 * reach))
                << "frame " << f << " joint " << rig.skeleton->name(static_cast<int>(j));
        }
    }
    // Eased, and held over a plant: the feet skate no more than before.
    EXPECT_LT(FootSkating(rig, frames, 30), FootSkating(rig, motion.frames, 30) + 0.002);

    std::vector<SynthFrame> over = motion.frames;
    EXPECT_EQ(KeepFeetClear(rig, r.scene, over).frames_moved, 0);
}

}  // namespace
}  // namespace mocapnav::synthesis
