// The locomotion controller on CMU 02_01: a straight walk at the clip's speed and a turning one.

#include "synthesis/locomotion/locomotion_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "synthesis/locomotion/walk_fixture.h"
#include "synthesis/passes/foot_ik.h"
#include "synthesis/passes/pelvis_smoothing.h"
#include "synthesis/quality_metrics.h"

namespace mocapnav::synthesis {
namespace {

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
    const double swing_before = FastestAnkle(f.rig, frames);
    PlantFeet(f.rig, frames, 30);
    const double planted = FootSkating(f.rig, frames, 30);
    const double swing_after = FastestAnkle(f.rig, frames);
    std::printf(
        "stride %.3f m (clip %.3f m); foot skating: clip %.4f, blend %.4f, after IK %.4f m/s; "
        "fastest ankle %.2f -> %.2f m/s\n",
        stride, clip_stride, clip_skating, skating, planted, swing_before, swing_after);
    // Measured 2026-12-17: clip 0.041, blend 0.103, after IK 0.014 m/s. The blend's heels glide
    // in low and fast; the IK brings each foot down on its spot, and carries a plant's
    // correction across the swing (it was 0.075 when it caught up in the last four frames).
    EXPECT_LT(planted, 0.5 * skating);
    EXPECT_LT(planted, clip_skating);
    // The catch-up is spread over the swing: the foot swings faster, but not by half again
    // (3.7 -> 4.1 m/s here; 23.8 m/s when a foot was caught up in one frame after a turn).
    EXPECT_LT(swing_after, 1.5 * swing_before);
}

TEST(Locomotion, WalkingAPathThatTurnsHasNoPelvisStep) {
    MOCAPNAV_NEED_SHARED_DATA();
    const Fixture& f = Walk0201();
    std::vector<GaitCycle> all = ExtractGaitCycles(f.rig, f.motion);
    for (auto& c : ExtractGaitCycles(f.rig, Mirror(f.rig, f.motion))) all.push_back(c);
    const LocomotionBlender blender(all);
    const double speed = all.front().speed_mps;
    for (double turn : {0.0, 0.3, -0.5}) {
        const auto path = CurvedPath(speed, turn, 8);
        const FilePath file_path(f.rig, path);
        std::vector<SynthFrame> frames;
        ControllerReport report;
        double phase = 0;
        RunLocomotion(blender, file_path, 0, path.back().s_m, speed, 30, phase, frames, report);
        const PelvisStepResult step = PelvisStep(f.rig, frames);
        // Several cycle wraps: 5.1 mm at most, where the clip itself scores 7.5 mm at 30 fps
        // (its heel strikes) and the wrap stepped 2 cm before the loops were closed.
        EXPECT_LT(step.max_m, 0.006) << "turn " << turn << " at frame " << step.frame;
        // A 2 cm step in one frame is found where it is.
        std::vector<SynthFrame> stepped = frames;
        for (size_t i = 100; i < stepped.size(); ++i)
            stepped[i].pose.root_position.y() += 0.02 / f.rig.unit_to_m;
        const PelvisStepResult found = PelvisStep(f.rig, stepped);
        EXPECT_GT(found.max_m, 0.015);
        EXPECT_EQ(found.frame, 100);
    }
}

}  // namespace
}  // namespace mocapnav::synthesis
