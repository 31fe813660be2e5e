// The locomotion controller on the shared clips: cycles, blending and a straight walk.

#include <gtest/gtest.h>

#include <cmath>

#include "mocap/clip_library.h"
#include "support/test_data.h"
#include "synthesis/foot_ik.h"
#include "synthesis/gait_cycles.h"
#include "synthesis/quality_metrics.h"

namespace mocapnav::synthesis {
namespace {

struct Fixture {
    mocap::Clip clip;
    CharacterRig rig;
    SourceMotion motion;
};

const Fixture& Walk0201() {
    static const Fixture f = [] {
        Fixture x;
        x.clip = mocap::LoadClipAnywhere(testing::SharedCmuDir() / "02_01.bvh", 0);
        x.rig = MakeRig(x.clip, "02_01.bvh");
        x.motion = Retarget(x.rig, x.clip, "walk");
        return x;
    }();
    return f;
}

// A straight path along +X in the scene at `speed`, 30 fps.
std::vector<planner::PathSample> StraightPath(double speed, double seconds) {
    std::vector<planner::PathSample> path;
    for (int f = 0; f <= static_cast<int>(seconds * 30); ++f) {
        planner::PathSample s;
        s.t_s = f / 30.0;
        s.s_m = speed * s.t_s;
        s.position = {s.s_m, 0};
        path.push_back(s);
    }
    return path;
}

TEST(GaitCycles, WalkingClipGivesCyclesConsistentWithItsSpeed) {
    MOCAPNAV_NEED_SHARED_DATA();
    const Fixture& f = Walk0201();
    const auto cycles = ExtractGaitCycles(f.rig, f.motion);
    ASSERT_GE(cycles.size(), 1u);
    for (const GaitCycle& c : cycles) {
        EXPECT_GT(c.duration_s, 0.8);  // a walking stride at ~1.2 m/s lasts about a second
        EXPECT_LT(c.duration_s, 1.4);
        EXPECT_NEAR(c.speed_mps, 1.18, 0.2);  // the clip's measured mean speed (manifest: 1.18 m/s)
        EXPECT_LT(std::abs(c.turn_rate_rps), 0.3);
        ASSERT_EQ(c.poses.size(), static_cast<size_t>(kPhaseSamples));
        // A left heel strike starts every cycle.
        EXPECT_EQ(c.contact.front()[0], 1.0);
    }
}

TEST(LocomotionBlender, ThreeIdenticalCyclesBlendToThatCycle) {
    MOCAPNAV_NEED_SHARED_DATA();
    const Fixture& f = Walk0201();
    GaitCycle c = ExtractGaitCycles(f.rig, f.motion).front();
    GaitCycle a = c, b = c, d = c;
    b.speed_mps += 0.5;  // three distinct points, same motion
    d.turn_rate_rps += 0.5;
    const LocomotionBlender blender({a, b, d});
    const auto w = blender.Query(c.speed_mps + 0.1, 0.1);
    EXPECT_FALSE(w.clamped);
    EXPECT_NEAR(w.weight[0] + w.weight[1] + w.weight[2], 1.0, 1e-9);
    for (double phase : {0.0, 0.3, 0.71}) {
        const Pose p = blender.Sample(w, phase);
        const Pose& q = c.poses[static_cast<size_t>(std::floor(phase * kPhaseSamples))];
        if (std::abs(phase * kPhaseSamples - std::floor(phase * kPhaseSamples)) < 1e-9) {
            for (size_t j = 0; j < p.rotations.size(); ++j)
                EXPECT_NEAR(p.rotations[j].angularDistance(q.rotations[j]), 0, 1e-9);
        }
    }
    EXPECT_NEAR(blender.Duration(w), c.duration_s, 1e-9);
    // Outside the data the query is clamped onto the hull.
    EXPECT_TRUE(blender.Query(10.0, 0.0).clamped);
}

TEST(Locomotion, StraightPathAtTheClipsSpeedReproducesItsStride) {
    MOCAPNAV_NEED_SHARED_DATA();
    const Fixture& f = Walk0201();
    const auto cycles = ExtractGaitCycles(f.rig, f.motion);
    std::vector<GaitCycle> all = cycles;
    for (auto& c : ExtractGaitCycles(f.rig, Mirror(f.rig, f.motion))) all.push_back(c);
    const LocomotionBlender blender(all);
    const double speed = cycles.front().speed_mps;
    const auto path = StraightPath(speed, 4);
    const FilePath file_path(f.rig, path);
    std::vector<SynthFrame> frames;
    ControllerReport report;
    double phase = 0;
    RunLocomotion(blender, file_path, 0, path.back().s_m, speed, 30, phase, frames, report);
    // Stride: distance between consecutive left-foot plants.
    std::vector<double> plants;
    Eigen::Matrix3Xd p;
    for (size_t i = 1; i < frames.size(); ++i) {
        if (frames[i].contact[0] > 0.5 && frames[i - 1].contact[0] <= 0.5) {
            PoseJointPositions(*f.rig.skeleton, frames[i].pose, p);
            plants.push_back(p(0, f.rig.ankle[0]) * f.rig.unit_to_m);  // scene x = file x
        }
    }
    ASSERT_GE(plants.size(), 3u);
    const double stride = (plants.back() - plants.front()) / static_cast<double>(plants.size() - 1);
    double clip_stride = 0;  // the clip's stride: the mean over its cycles and their mirror images
    for (const GaitCycle& c : all)
        clip_stride += c.speed_mps * c.duration_s / static_cast<double>(all.size());
    EXPECT_NEAR(stride, clip_stride, 0.05);
    std::vector<SynthFrame> source;
    for (size_t i = 0; i < f.motion.poses.size(); i += 4)
        source.push_back({f.motion.poses[i], {f.motion.contacts[i][0] ? 1.0 : 0.0, 0}});
    const double clip_skating = FootSkating(f.rig, source, 30);
    // Blending averages joint angles, not foot positions, so the blend slides some; the IK pass
    // must bring it down to about the clip's own (mocap is never perfectly planted).
    const double skating = FootSkating(f.rig, frames, 30);
    PlantFeet(f.rig, frames, 30);
    const double planted = FootSkating(f.rig, frames, 30);
    std::printf(
        "stride %.3f m (clip %.3f m); foot skating: clip %.4f, blend %.4f, after IK %.4f m/s\n",
        stride, clip_stride, clip_skating, skating, planted);
    // Measured: clip 0.041, blend 0.105, after IK 0.062 m/s (a 41% cut); the floors leave room.
    EXPECT_LT(planted, 0.7 * skating);
    EXPECT_LT(planted, 1.8 * clip_skating);
}

}  // namespace
}  // namespace mocapnav::synthesis

namespace mocapnav::synthesis {
namespace {
TEST(FootIk, AnkleReachesAReachableTargetAndTheFootKeepsItsOrientation) {
    MOCAPNAV_NEED_SHARED_DATA();
    const Fixture& f = Walk0201();
    for (int frame : {10, 60, 120}) {
        for (int side = 0; side < 2; ++side) {
            Pose pose = f.motion.poses[static_cast<size_t>(frame)];
            Eigen::Matrix3Xd p;
            std::vector<Eigen::Quaterniond> world;
            PoseJointPositions(*f.rig.skeleton, pose, p);
            PoseJointRotations(*f.rig.skeleton, pose, world);
            const int ankle = f.rig.ankle[static_cast<size_t>(side)];
            // Reachable: a little towards the hip and aside (soft IK stops short of full
            // extension).
            const Eigen::Vector3d hip = p.col(f.rig.hip[static_cast<size_t>(side)]);
            const Eigen::Vector3d target = p.col(ankle) + 0.06 * (hip - p.col(ankle)) +
                                           Eigen::Vector3d(0.02, 0, -0.03) / f.rig.unit_to_m;
            const Eigen::Quaterniond foot = world[static_cast<size_t>(ankle)];
            SolveLegIk(f.rig, pose, side, target, 1.0);
            PoseJointPositions(*f.rig.skeleton, pose, p);
            PoseJointRotations(*f.rig.skeleton, pose, world);
            EXPECT_LT((p.col(ankle) - target).norm() * f.rig.unit_to_m, 1e-3)
                << "frame " << frame << " side " << side;
            EXPECT_LT(world[static_cast<size_t>(ankle)].angularDistance(foot), 1e-6);
        }
    }
}
}  // namespace
}  // namespace mocapnav::synthesis
