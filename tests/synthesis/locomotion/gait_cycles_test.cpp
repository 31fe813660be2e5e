// Gait cycles cut from CMU 02_01 and their blending: cycles, blend weights and phases.

#include "synthesis/locomotion/gait_cycles.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "synthesis/locomotion/walk_fixture.h"

namespace mocapnav::synthesis {
namespace {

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

TEST(GaitCycles, EveryCycleLoopsWithoutAStep) {
    MOCAPNAV_NEED_SHARED_DATA();
    const Fixture& f = Walk0201();
    for (const SourceMotion& m : {f.motion, Mirror(f.rig, f.motion)}) {
        for (const GaitCycle& c : ExtractGaitCycles(f.rig, m)) {
            // Across the wrap (phase 63/64 -> 0 -> 1/64) the root moves as it does inside the
            // cycle: its step there differs from the steps on either side by no more than a
            // step inside the cycle differs from its neighbours.
            auto root = [&](int s) {
                return c.poses[static_cast<size_t>((s + kPhaseSamples) % kPhaseSamples)]
                           .root_position *
                       f.rig.unit_to_m;
            };
            auto kink = [&](int s) {
                return ((root(s) - root(s - 1)) - (root(s + 1) - root(s))).norm();
            };
            double inside = 0;
            for (int s = 2; s + 2 < kPhaseSamples; ++s) inside = std::max(inside, kink(s));
            EXPECT_LE(kink(0), inside + 1e-4) << c.ToString();
            // Every joint turns across the wrap by no more than it does in a phase step inside.
            double turn_inside = 0, turn_wrap = 0;
            for (size_t j = 1; j < c.poses[0].rotations.size(); ++j) {
                for (int s = 1; s < kPhaseSamples; ++s)
                    turn_inside = std::max(
                        turn_inside, c.poses[static_cast<size_t>(s)].rotations[j].angularDistance(
                                         c.poses[static_cast<size_t>(s - 1)].rotations[j]));
                turn_wrap = std::max(turn_wrap, c.poses.back().rotations[j].angularDistance(
                                                    c.poses.front().rotations[j]));
            }
            EXPECT_LE(turn_wrap, turn_inside) << c.ToString();
        }
    }
}

TEST(GaitCycles, CyclesEndOnTheFrameThatBestMatchesTheirStart) {
    MOCAPNAV_NEED_SHARED_DATA();
    // Walks, a turning walk and a run of the default motion library, and their mirrors.
    double strike_sum = 0, matched_sum = 0;
    int cycles = 0;
    for (const char* name : {"02_01", "07_01", "08_06", "09_01", "16_11"}) {
        const mocap::Clip clip =
            mocap::LoadClipAnywhere(testing::SharedCmuDir() / (std::string(name) + ".bvh"), 0);
        const CharacterRig rig = MakeRig(clip, name);
        const SourceMotion walk = Retarget(rig, clip, "walk");
        for (const SourceMotion& m : {walk, Mirror(rig, walk)}) {
            const auto at_strikes = ExtractGaitCycles(rig, m, 0.0);
            const auto matched = ExtractGaitCycles(rig, m);
            for (const GaitCycle& c : matched) {
                const auto same = std::find_if(
                    at_strikes.begin(), at_strikes.end(),
                    [&](const GaitCycle& s) { return s.first_frame == c.first_frame; });
                if (same == at_strikes.end()) continue;
                // The end moves by at most 0.1 s, and not to a worse match (the choice weighs
                // the frames 1/30 s either side too, so a pose alone may be a little further).
                EXPECT_LE(std::abs(c.last_frame - same->last_frame), std::lround(0.1 * m.fps))
                    << c.ToString();
                EXPECT_LE(c.loop_residual_rad, same->loop_residual_rad + 0.15) << c.ToString();
                strike_sum += same->loop_residual_rad;
                matched_sum += c.loop_residual_rad;
                ++cycles;
            }
        }
    }
    ASSERT_GE(cycles, 10);
    // Over the cycles, what the loop closure has to spread shrinks (measured: by 9%; most of
    // the residual is one stride differing from the next, which no cut frame removes).
    EXPECT_LT(matched_sum, 0.95 * strike_sum)
        << "mean residual " << strike_sum / cycles << " -> " << matched_sum / cycles << " rad";
    std::printf(
        "[ loop residual ] %d cycles: %.3f rad cut at the strikes, %.3f at the best match\n",
        cycles, strike_sum / cycles, matched_sum / cycles);
}

TEST(GaitCycles, BothHeelStrikesAreRegisteredSoBlendedCyclesAgreeOnContacts) {
    MOCAPNAV_NEED_SHARED_DATA();
    const Fixture& f = Walk0201();
    for (const SourceMotion& m : {f.motion, Mirror(f.rig, f.motion)}) {
        const auto cycles = ExtractGaitCycles(f.rig, m);
        ASSERT_FALSE(cycles.empty());
        for (const GaitCycle& c : cycles) {
            // The left heel strikes at phase 0 and the right at phase 1/2, wherever in the
            // cycle's time it struck: the right foot lands in the middle sample, not before.
            const size_t half = kPhaseSamples / 2;
            EXPECT_EQ(c.contact[half][1], 1.0) << c.ToString();
            EXPECT_EQ(c.contact[half - 2][1], 0.0) << c.ToString();
            // The warp keeps the cycle looping: time runs as fast at both ends (the wrap's root
            // step is checked in EveryCycleLoopsWithoutAStep).
        }
        // So any two cycles blend with flags that agree at the strikes.
        const LocomotionBlender blender(cycles);
        LocomotionBlender::Weights w;
        for (size_t i = 0; i < std::min<size_t>(cycles.size(), 3); ++i) {
            w.cycle.push_back(static_cast<int>(i));
            w.weight.push_back(1.0 / static_cast<double>(std::min<size_t>(cycles.size(), 3)));
        }
        EXPECT_EQ(blender.Contact(w, 0.5)[1], 1.0);
        EXPECT_EQ(blender.Contact(w, 0.0)[0], 1.0);
    }
}

TEST(LocomotionBlender, EasedWeightsSumToOneAndReachTheTarget) {
    LocomotionBlender::Weights state, target;
    state.cycle = {0, 1, 2};
    state.weight = {0.5, 0.3, 0.2};
    target.cycle = {2, 3, 4};
    target.weight = {0.1, 0.6, 0.3};
    for (int i = 0; i < 200; ++i) {
        LocomotionBlender::EaseToward(state, target, 0.2);
        double sum = 0;
        for (double w : state.weight) sum += w;
        ASSERT_NEAR(sum, 1.0, 1e-12);
    }
    // Cycles 0 and 1 have faded out; 2, 3 and 4 carry the target's weights.
    ASSERT_EQ(state.cycle.size(), 3u);
    for (size_t i = 0; i < 3; ++i) {
        const auto it = std::find(target.cycle.begin(), target.cycle.end(), state.cycle[i]);
        ASSERT_NE(it, target.cycle.end());
        EXPECT_NEAR(state.weight[i], target.weight[static_cast<size_t>(it - target.cycle.begin())],
                    1e-3);
    }
}

// The gait phase of a clip frame counts steps as the cycles do: 0 at a left heel strike, 0.5
// at the right one. Contacts made up: left down on frames 10-24 and 40-54, right on 25-39 and
// from 55 on, at 30 fps (a step every 0.5 s): the steps stop at frame 55.
TEST(GaitPhaseAt, CountsStepsFromTheHeelStrikes) {
    SourceMotion m;
    m.fps = 30;
    m.poses.resize(200);
    m.contacts.assign(200, {false, true});
    for (int f = 10; f < 55; ++f) {
        const bool left = ((f - 10) / 15) % 2 == 0;
        m.contacts[static_cast<size_t>(f)] = {left, !left};
    }
    EXPECT_FALSE(GaitPhaseAt(m, 5).has_value());  // before the first step
    EXPECT_NEAR(*GaitPhaseAt(m, 10), 0.0, 1e-12);
    EXPECT_NEAR(*GaitPhaseAt(m, 17.5), 0.25, 1e-12);
    EXPECT_NEAR(*GaitPhaseAt(m, 25), 0.5, 1e-12);
    EXPECT_NEAR(*GaitPhaseAt(m, 32.5), 0.75, 1e-12);
    EXPECT_NEAR(*GaitPhaseAt(m, 40), 0.0, 1e-12);
    // The last step, at frame 55, measured by the one before it, until the next would have come.
    EXPECT_NEAR(*GaitPhaseAt(m, 62.5), 0.75, 1e-12);
    EXPECT_NEAR(*GaitPhaseAt(m, 70), 1.0, 1e-12);
    EXPECT_FALSE(GaitPhaseAt(m, 71).has_value());  // standing

    // On CMU 02_01: 0 at every left strike the contacts show, 0.5 at every right one.
    MOCAPNAV_NEED_SHARED_DATA();
    const SourceMotion& walk = Walk0201().motion;
    int strikes = 0;
    for (int f = 1; f < walk.num_frames(); ++f) {
        for (int side = 0; side < 2; ++side) {
            if (!walk.contacts[static_cast<size_t>(f)][static_cast<size_t>(side)] ||
                walk.contacts[static_cast<size_t>(f - 1)][static_cast<size_t>(side)])
                continue;
            const std::optional<double> phase = GaitPhaseAt(walk, f);
            if (!phase) continue;
            EXPECT_NEAR(*phase, 0.5 * side, 1e-12) << "frame " << f;
            ++strikes;
        }
    }
    EXPECT_GE(strikes, 3);
}

}  // namespace
}  // namespace mocapnav::synthesis
