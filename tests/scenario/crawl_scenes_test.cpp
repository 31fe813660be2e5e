// The crawl end to end on the default data (CMU and ACCAD): a slab too low to bend under is
// crawled under with the ACCAD chain, a table at 1.0 m is bent under, and a composite scene
// jumps, bends and crawls, with no body part in an obstacle and the crawl resting on knees
// and forearms.

#include <gtest/gtest.h>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <functional>

#include "body/body_checks.h"
#include "body/skinned_body.h"
#include "core/build_info.h"
#include "mocap/clip_library.h"
#include "motiondb/clip_analysis.h"
#include "motiondb/database_config.h"
#include "planner/box_model.h"
#include "scenario/scenario.h"
#include "scenario/scenario_metrics.h"
#include "scenegen/scene_families.h"
#include "support/test_data.h"
#include "synthesis/crawl/crawl_support_planting.h"
#include "synthesis/locomotion/locomotion_controller.h"
#include "synthesis/motion_synthesizer.h"
#include "synthesis/quality_metrics.h"

namespace mocapnav::scenario {
namespace {

#define NEED_ACCAD()                                                                     \
    do {                                                                                 \
        MOCAPNAV_NEED_SHARED_DATA();                                                     \
        if (!std::filesystem::exists(testing::SharedCmuDir().parent_path() / "accad")) { \
            if (testing::DataRequired()) FAIL() << "shared ACCAD data missing";          \
            GTEST_SKIP() << "ACCAD clips not found beside the CMU folder";               \
        }                                                                                \
    } while (false)

// The default data (CMU and ACCAD), and with the extra clips (--with-extra).
std::unique_ptr<SharedResources> BuildShared(bool with_extra) {
    DataOptions data;
    data.mocap = testing::SharedCmuDir().string();
    if (with_extra) {
        data.with_extra = true;
        data.extra = testing::SharedExtraDir().string();
    }
    return BuildSharedResources(data, motiondb::DatabaseConfig{});
}
const SharedResources& Shared() {
    static const std::unique_ptr<SharedResources> shared = BuildShared(false);
    return *shared;
}
const SharedResources& SharedWithExtra() {
    static const std::unique_ptr<SharedResources> shared = BuildShared(true);
    return *shared;
}

// The motion targets: no body capsule over 1 cm inside an obstacle; at every switch
// (walk, crouch, crawl and back), IK included, an angular-speed jump of at most 3 rad/s;
// one-frame pelvis steps of at most 5 mm, where the character crouches and lies down too (the
// ACCAD clips' own are 7.3-8.5 mm at 30 fps: SmoothPelvisJolts takes them out); foot skating
// at most 0.05 m/s, and at least halved by the IK.
void ExpectMotionTargets(const ScenarioResult& r, const std::string& name) {
    const auto& q = r.synthesis_metrics["quality"];
    EXPECT_EQ(q["penetrating_frames"].get<int>(), 0) << name;
    EXPECT_LE(q["transition_speed_jump_rad_per_s"].get<double>(), 3.0) << name;
    EXPECT_LE(q["pelvis_step_max_m"].get<double>(), 0.005) << name;
    EXPECT_LE(q["foot_skating_mps"].get<double>(), 0.05) << name;
    EXPECT_GE(r.synthesis_metrics["comparisons"]["foot_skating_reduction"].get<double>(), 0.5)
        << name;
}

scene::Scene LoadSceneNamed(const std::string& name) {
    return scene::LoadScene(core::SourceDir() / "scenes" / (name + ".yaml"));
}

// Plans and synthesizes `scene` (no rendering) in scratch folder `dir`: it plans, and its
// behaviours are the ones it expects.
ScenarioResult RunSceneOn(const SharedResources& shared, const scene::Scene& scene,
                          const std::string& dir) {
    ScenarioSettings settings;
    settings.render = false;
    ScenarioResult r = RunScenario(shared, scene, settings, testing::ScratchDir(dir));
    EXPECT_EQ(r.status, core::ScenarioStatus::kOk) << scene.name << ": " << r.error;
    EXPECT_EQ(r.labels(), scene.expected_behaviours) << scene.name;
    return r;
}

// The skinned body over the whole motion (render/ draws it): closed and 2-manifold, its volume
// within 5% of the bind pose's, and its lowest point at most 1 cm under the floor, the crawl
// included.
void ExpectBodyHolds(const SharedResources& shared, const ScenarioResult& r,
                     const std::string& name) {
    const synthesis::MotionLibrary& lib = *shared.library;
    const mocap::Clip motion =
        mocap::ClipFromDocument(synthesis::ToBvh(lib, r.motion), name, lib.rig.unit_to_m);
    const mocap::BodyPartMap parts = mocap::MapBodyParts(*motion.skeleton, motion.name);
    const body::SkinnedBody body = body::SkinnedBody::Of(motion, parts);
    EXPECT_TRUE(body::CheckTopology(body.mesh().triangles).closed_manifold()) << name;
    const body::BodyMotionCheck check = body::CheckBodyMotion(body, motion);
    EXPECT_LE(check.volume_deviation_max, 0.05) << name;
    EXPECT_GE(check.lowest_point_m, -0.01)
        << name << ": " << check.lowest_part << " at frame " << check.lowest_frame;
}

ScenarioResult RunScene(const std::string& name) {
    ScenarioResult r = RunSceneOn(Shared(), LoadSceneNamed(name), "crawl_" + name);
    ExpectMotionTargets(r, name);
    if (r.status == core::ScenarioStatus::kOk) ExpectBodyHolds(Shared(), r, name);
    return r;
}

#define NEED_SFU_CRAWL()                                                                   \
    do {                                                                                   \
        NEED_ACCAD();                                                                      \
        if (!std::filesystem::exists(testing::SharedExtraDir() / "sfu_Crawling001.bvh")) { \
            if (testing::DataRequired()) FAIL() << "shared extra data missing";            \
            GTEST_SKIP() << "the SFU crawl (extra clips) not found";                       \
        }                                                                                  \
    } while (false)

bool HasNoteStartingWith(const synthesis::SegmentSynthesis& s, const std::string& start) {
    return std::any_of(s.report.notes.begin(), s.report.notes.end(),
                       [&](const std::string& n) { return n.rfind(start, 0) == 0; });
}

// The fastest any knee, ankle or toe moves about the pelvis (m/s) from one frame to the next
// in frames [first, last], over steps where the pelvis is under `pelvis_under_m`.
double FastestLegAboutPelvis(const anim::CharacterRig& rig, const synthesis::SynthesisResult& m,
                             int first, int last, double pelvis_under_m) {
    double fastest = 0;
    Eigen::Matrix3Xd q0, q1;
    const int from = std::max(1, first + 1);
    if (from > last) return 0;
    PoseJointPositions(*rig.skeleton, m.frames[static_cast<size_t>(from - 1)].pose, q1);
    for (int f = from; f <= last; ++f) {
        std::swap(q0, q1);  // the frame before's joints
        PoseJointPositions(*rig.skeleton, m.frames[static_cast<size_t>(f)].pose, q1);
        if (q0(1, 0) * rig.unit_to_m >= pelvis_under_m ||
            q1(1, 0) * rig.unit_to_m >= pelvis_under_m)
            continue;
        for (size_t side = 0; side < 2; ++side)
            for (const int j : {rig.knee[side], rig.ankle[side], rig.toe[side]})
                fastest =
                    std::max(fastest, ((q1.col(j) - q1.col(0)) - (q0.col(j) - q0.col(0))).norm() *
                                          rig.unit_to_m * m.fps);
    }
    return fastest;
}

// Median of each point's height over the frames where `keep` holds.
std::array<double, 5> MedianHeights(const Eigen::MatrixXd& h,
                                    const std::function<bool(int)>& keep) {
    std::array<double, 5> out{};
    for (int p = 0; p < 5; ++p) {
        std::vector<double> v;
        for (int f = 0; f < h.cols(); ++f)
            if (keep(f)) v.push_back(h(p, f));
        std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
        out[static_cast<size_t>(p)] = v[v.size() / 2];
    }
    return out;
}

TEST(CrawlPosture, TheBoxModelLiesDownAsTheCrawlClipDoes) {
    NEED_ACCAD();
    const auto dir = testing::SharedCmuDir().parent_path() / "accad";
    auto heights = [&](const char* name) {
        const auto path = dir / name;
        return motiondb::AnalyseClip(mocap::LoadClipAnywhere(path, 0), path.string()).heights;
    };
    const Eigen::MatrixXd crawl = heights("accad_female1_a11_crawl_forward.bvh");
    const Eigen::MatrixXd walk = heights("accad_female1_b03_walk1.bvh");
    // Crawling frames: the pelvis above the middle of its lying and median heights.
    const double low = crawl.row(2).minCoeff();
    const auto all = MedianHeights(crawl, [](int) { return true; });
    const double off_floor = 0.5 * (low + all[2]);
    const auto crawling = MedianHeights(crawl, [&](int f) { return crawl(2, f) > off_floor; });
    const auto walking = MedianHeights(walk, [](int) { return true; });
    const planner::BoxModelParams p = planner::BoxModelParams::FromStature(1.57);
    for (int i = 1; i < 5; ++i) {
        const auto k = static_cast<size_t>(i);
        EXPECT_NEAR(p.boxes[k].crawl_m / p.boxes[k].neutral_m, crawling[k] / walking[k], 0.02)
            << "point " << i;
    }
    // The feet stay at their walking height (the crawl's toes rest on the floor).
    EXPECT_NEAR(crawling[0] / walking[0], 1.0, 0.1);
    EXPECT_EQ(p.boxes[0].crawl_m, p.boxes[0].neutral_m);
}

// The ACCAD crawl cut into cycles as the locomotion's gait cycles are, to blend for speed and
// turning (crawl_cycles.h), on the character the library drives.
TEST(CrawlCycles, TheAccadCrawlIsCutIntoPhaseAlignedCyclesThatTurnBothWays) {
    NEED_ACCAD();
    const synthesis::CrawlSources& crawl = Shared().library->crawl;
    const synthesis::CrawlCycles& cc = crawl.cycles;
    // Its period: the clip's Euler channels, autocorrelated over 3-16.7 s by a separate script,
    // repeat best at a lag of 2.90 s (the next best 2.87 and 2.93).
    EXPECT_NEAR(cc.period_s, 2.9, 0.2);
    ASSERT_NE(cc.blender, nullptr);
    const auto& cycles = cc.blender->cycles();
    const auto mirrored = std::count_if(cycles.begin(), cycles.end(),
                                        [](const synthesis::GaitCycle& c) { return c.mirrored; });
    EXPECT_GE(cycles.size() - static_cast<size_t>(mirrored), 3u);
    EXPECT_GE(mirrored, 3);
    for (const synthesis::GaitCycle& c : cycles) {
        EXPECT_NEAR(c.duration_s, cc.period_s, 0.2 * cc.period_s + 1e-9) << c.ToString();
        EXPECT_GE(c.first_frame, crawl.crawl_from) << c.ToString();
        EXPECT_LE(c.last_frame, crawl.crawl_to) << c.ToString();
        // The manifest: ~0.19 m/s, 2.7 m in 14.5 s.
        EXPECT_GT(c.speed_mps, 0.12) << c.ToString();
        EXPECT_LT(c.speed_mps, 0.28) << c.ToString();
        // More phases than a gait cycle's 64: at least 60 a second.
        EXPECT_GE(static_cast<double>(c.poses.size()), 60 * c.duration_s - 1) << c.ToString();
    }
    // The blend replaces the clip's own frames between its first cycle's start and its last's
    // end, both frames of the clip itself.
    int first = crawl.crawl_to, last = crawl.crawl_from;
    for (const synthesis::GaitCycle& c : cycles) {
        if (c.mirrored) continue;
        first = std::min(first, c.first_frame);
        last = std::max(last, c.last_frame);
    }
    EXPECT_EQ(cc.first, first);
    EXPECT_EQ(cc.last, last);
    // Phase-aligned, the mirror images too: every cycle's pose at each phase is nearer the
    // others' at that phase than their poses half a cycle on.
    const double unit = Shared().library->rig.unit_to_m;
    double same = 0, half = 0;
    int pairs = 0;
    for (size_t i = 0; i < cycles.size(); ++i) {
        for (size_t j = i + 1; j < cycles.size(); ++j) {
            for (double phase : {0.0, 0.25, 0.5, 0.75}) {
                auto at = [](const synthesis::GaitCycle& c, double ph) -> const anim::Pose& {
                    const double x = ph - std::floor(ph);
                    return c.poses[static_cast<size_t>(x * static_cast<double>(c.poses.size()))];
                };
                same += anim::PoseDistance(at(cycles[i], phase), at(cycles[j], phase), unit);
                half += anim::PoseDistance(at(cycles[i], phase), at(cycles[j], phase + 0.5), unit);
                ++pairs;
            }
        }
    }
    // (Measured 2026-12-22: 6.1 against 9.9 rad; with the mirror image's cycles cut from the
    // reference frame's number instead of the frame matching it, 7.1 against 9.5.)
    EXPECT_LT(same / pairs, 0.7 * half / pairs) << same / pairs << " vs " << half / pairs;
    // Turning either way, and going straight within the data (unclamped): the blend follows a
    // path that bends under the obstacle, as the walk does.
    double left = 0, right = 0;
    for (const synthesis::GaitCycle& c : cycles) {
        left = std::max(left, c.turn_rate_rps);
        right = std::min(right, c.turn_rate_rps);
    }
    EXPECT_GT(left, 0.01);
    EXPECT_LT(right, -0.01);
    EXPECT_GE(cc.straight_speed_mps, cc.blender->min_speed());
    EXPECT_LE(cc.straight_speed_mps, cc.blender->max_speed());
    EXPECT_FALSE(cc.blender->Query(cc.straight_speed_mps, 0).clamped) << cc.straight_speed_mps;
    // Nothing to cut loops at: that is for a crawl with too few cycles.
    EXPECT_EQ(crawl.match_count, 0);
}

// The crawl's blend follows a path that bends: the cycles that turn the path's way weigh
// more, as far as the data turns, and beyond that the report says the turning was clamped.
TEST(CrawlCycles, TheBlendTurnsWithThePathAsFarAsTheCrawlerDid) {
    NEED_ACCAD();
    const synthesis::MotionLibrary& lib = *Shared().library;
    const synthesis::LocomotionBlender& blender = *lib.crawl.cycles.blender;
    // The speed it is crawled at going straight (unclamped), and how far either way it turns
    // there within the data: the crawler's speed and turning go together, so not far (0.7
    // deg/s left and 2.3 right at 0.19 m/s, 2026-12-22; the cycles, the clip's and its mirror
    // image's, turn -3.1 to +1.2 deg/s).
    auto inside = [&](double v, double rate) { return !blender.Query(v, rate).clamped; };
    const double speed = lib.crawl.cycles.straight_speed_mps;
    ASSERT_TRUE(inside(speed, 0)) << speed;
    double left = 0, right = 0;
    while (inside(speed, left + 0.0005)) left += 0.0005;
    while (inside(speed, right - 0.0005)) right -= 0.0005;
    EXPECT_GT(left, 0.002) << "at " << speed << " m/s";
    EXPECT_LT(right, -0.002) << "at " << speed << " m/s";
    // The blend's own turning rate (rad/s) where the path turns at `rate`: its cycles' rates,
    // weighted.
    auto blended_turn = [&](double rate) {
        const synthesis::LocomotionBlender::Weights w = blender.Query(speed, rate);
        double turn = 0;
        for (size_t k = 0; k < w.cycle.size(); ++k)
            turn += w.weight[k] * blender.cycles()[static_cast<size_t>(w.cycle[k])].turn_rate_rps;
        return turn;
    };
    // Whether crawling 1.4 m of a circle turning at `rate` (left positive) is reported clamped.
    auto clamped_round = [&](double rate) {
        std::vector<planner::PathSample> path;
        for (int i = 0; i <= 200; ++i) {
            planner::PathSample p;
            p.s_m = 0.01 * i;
            p.t_s = p.s_m / speed;
            p.heading_rad = rate / speed * p.s_m;
            p.position = std::abs(rate) < 1e-12 ? Eigen::Vector2d(p.s_m, 0)
                                                : Eigen::Vector2d(std::sin(p.heading_rad),
                                                                  1 - std::cos(p.heading_rad)) *
                                                      (speed / rate);
            path.push_back(p);
        }
        const synthesis::FilePath file_path(lib.rig, path);
        std::vector<synthesis::SynthFrame> frames;
        synthesis::ControllerReport report;
        double phase = 0;
        synthesis::RunLocomotion(blender, file_path, 0.3, 1.7, speed, 30, phase, frames, report);
        return !report.notes.empty();
    };
    const double straight = blended_turn(0);
    EXPECT_GT(blended_turn(left), straight + 0.5 * left);
    EXPECT_LT(blended_turn(right), straight + 0.5 * right);
    for (double rate : {0.0, 0.5 * left, 0.5 * right}) EXPECT_FALSE(clamped_round(rate)) << rate;
    // Five times the most the crawler turned is clamped, and said.
    EXPECT_TRUE(clamped_round(5 * blender.max_turn_rate()));
}

TEST(CrawlScenes, SlabTooLowToBendUnderIsCrawledUnderOnKneesAndForearms) {
    NEED_ACCAD();
    const ScenarioResult r = RunScene("walk-crawl-walk");
    ASSERT_EQ(r.motion.segments.size(), 3u);
    const synthesis::SegmentSynthesis& crawl = r.motion.segments[1];
    // Every step of the chain is a real clip: down to the floor, crawl, up again.
    for (const char* clip : {"accad_female1_b24_walk_to_crouch", "accad_female1_a08_crouch_to_lie",
                             "accad_female1_a11_crawl_forward", "accad_female1_a10_lie_to_crouch",
                             "accad_female1_b25_crouch_to_walk"})
        EXPECT_EQ(crawl.report.clips.count(clip), 1u) << clip;
    // The crawl's cycles blended, the clip's and its mirror image's, as the walk's are.
    EXPECT_TRUE(HasNoteStartingWith(crawl, "crawl 4 cycles blended from 6"));
    EXPECT_GT(crawl.report.clips.at("accad_female1_a11_crawl_forward:mirrored"), 0.05);
    double weights = 0;
    for (const auto& [clip, w] : crawl.report.clips) weights += w;
    EXPECT_NEAR(weights, 1.0, 1e-9);
    // Under the slab (x in [-0.8, 0.8] m) the pelvis is low in every frame: nobody walks there.
    const anim::CharacterRig& rig = Shared().library->rig;
    int under = 0;
    for (const synthesis::SynthFrame& f : r.motion.frames) {
        const Eigen::Vector3d root = f.pose.root_position * rig.unit_to_m;  // file frame: x, y up
        if (std::abs(root.x()) > 0.8) continue;
        ++under;
        EXPECT_LT(root.y(), 0.45) << "pelvis up under the slab";
    }
    EXPECT_GT(under, 60);  // 1.6 m at a crawl takes seconds, not a few frames
    // Under the slab the crawl sways about the path, not beside it: the performer drifted up to
    // 24 cm sideways within a stretch of the clip, which only its sway about its own smoothed
    // track now follows (the path runs along x at z = 0).
    double side_sum = 0, side_max = 0;
    for (const synthesis::SynthFrame& f : r.motion.frames) {
        const Eigen::Vector3d root = f.pose.root_position * rig.unit_to_m;
        if (std::abs(root.x()) > 0.8) continue;
        side_sum += root.z();
        side_max = std::max(side_max, std::abs(root.z()));
    }
    EXPECT_LT(std::abs(side_sum / under), 0.03);
    EXPECT_LT(side_max, 0.15);
    EXPECT_LE(r.synthesis_metrics["quality"]["root_deviation_max_m"].get<double>(), 0.15);
    const auto& behaviours = r.synthesis_metrics["behaviours"];
    EXPECT_GE(behaviours["crawl"]["clearance_min_m"].get<double>(), 0.0);
    const auto& support = behaviours["crawl"]["support"][0];
    const int frames = support["crawling_frames"].get<int>();
    EXPECT_GT(frames, 300);
    EXPECT_GE(support["knees_on_floor_frames"].get<int>(), frames * 8 / 10);
    EXPECT_GE(support["forearms_or_hands_on_floor_frames"].get<int>(), frames * 95 / 100);
    // The knees and the forearms or hands slide no more than the feet do in walking
    // (walk-around, same metric), nor does any one of them: PlantCrawlSupports holds each
    // where it rests, a resting hand's orientation and elbow too. Without it they slid as the
    // clip's placement on the path made them (measured 2026-12-22 over the crawling frames,
    // the squat left out: knees 0.0037, arms 0.0039 m/s, the worst knee 0.0054 and arm joint
    // 0.0052; walking 0.0118; the elbows 0.02-0.03 while only the wrists were held, the knees
    // 0.0059 and 0.0083 while a resting knee was put anywhere on the thigh's sphere, the worst
    // arm joint 0.034 with the blended cycles each centred on its own line).
    const double walking = RunScene("walk-around").synthesis_metrics["quality"]["foot_skating_mps"];
    const double knees = support["knee_slide_mps"].get<double>(),
                 arms = support["forearm_or_hand_slide_mps"].get<double>();
    EXPECT_LE(knees, walking);
    EXPECT_LE(arms, walking);
    EXPECT_LE(support["knee_slide_max_mps"].get<double>(), walking);
    EXPECT_LE(support["forearm_or_hand_slide_max_mps"].get<double>(), walking);
    // No arm jumps in a frame: the ACCAD crawl's own arms move at most 3.3 m/s about the
    // pelvis, 3.4 planted (2026-12-21). A hand held through a drag along the floor, 0.9 m
    // from the clip's when let go, moved at 14.5 m/s; planting began where the pelvis came
    // under the crawl's height, no easing in, 12 m/s; an elbow swung under a low shoulder the
    // other way round from the frame before, 11.4 m/s (the blended cycles, 2026-12-22).
    EXPECT_LT(support["arm_speed_max_mps"].get<double>(), 5.0);
    // Nor a leg: while crawling (the pelvis under 0.45 m) no knee, ankle or toe moves faster
    // than 5 m/s about the pelvis (the clip's own at most 4.3, 4.45 planted). A foot dragged
    // on its top, planted where it lay flat, swept in 4 frames at 6.6 m/s where the clip takes
    // 8 (frames 207-210), the knee with it.
    const double leg_speed = FastestLegAboutPelvis(
        rig, r.motion, 0, static_cast<int>(r.motion.frames.size()) - 1, anim::kCrawlingPelvisM);
    EXPECT_LT(leg_speed, 5.0);
    // Nothing goes under the floor by more than the 1 cm an obstacle's penetration counts: no
    // knee (the performer's went 14 cm under while drawn up lying down), no finger (7.4 cm
    // under, the hand held at the clip's turn while the wrist sank onto the floor), no elbow
    // (5 cm, both ends of the arm low).
    EXPECT_EQ(support["under_floor_frames"].get<int>(), 0);
    EXPECT_LE(support["under_floor_max_m"].get<double>(), 0.01);
    synthesis::SynthesisParams no_ik;
    no_ik.foot_ik = false;
    const synthesis::SynthesisResult loose = synthesis::Synthesize(
        *Shared().library, r.plan.samples, r.segments, Shared().character.box_model, no_ik);
    const synthesis::CrawlSupport before =
        synthesis::MeasureCrawlSupport(rig, loose.frames, crawl.first_frame, crawl.last_frame, 30);
    EXPECT_LE(knees, 0.6 * before.knee_slide_mps);
    EXPECT_LE(arms, 0.6 * before.arm_slide_mps);
    // The wrists rest on the floor, not under it: on this character the performer's arms
    // reach 7-12 cm under it. Within 1 cm, beside the crawl's cuts too (2.4 cm under there
    // while the boundary smoothing came after the planting). The knees are never under it by
    // more than 1 cm.
    const auto chains = synthesis::CrawlSupportChains(rig);
    ASSERT_EQ(std::count_if(chains.begin(), chains.end(), [](const auto& c) { return c.arm; }), 2);
    for (const auto& c : chains) {  // shoulder, elbow, wrist; hip, knee, ankle
        const std::string end = rig.skeleton->name(c.joints[2]);
        EXPECT_NE(end.find(c.arm ? "Hand" : "Foot"), std::string::npos) << end;
    }
    Eigen::Matrix3Xd p;
    for (int f = crawl.first_frame; f <= crawl.last_frame; ++f) {
        PoseJointPositions(*rig.skeleton, r.motion.frames[static_cast<size_t>(f)].pose, p);
        for (const synthesis::SupportChain& c : chains) {
            if (!c.arm) {
                EXPECT_GE(p(1, c.joints[1]) * rig.unit_to_m, 0.055 - 0.01) << "knee, frame " << f;
                continue;
            }
            EXPECT_GE(p(1, c.joints.back()) * rig.unit_to_m, 0.045 - 0.01) << "frame " << f;
        }
    }
}

// The fastest an ankle moves (m/s, horizontally) over frames [from, to] while within 2 cm of
// its planted height (its lowest in the first walk): a foot sliding along the floor.
double FastestSkid(const anim::CharacterRig& rig, const synthesis::SynthesisResult& m, int from,
                   int to) {
    Eigen::Matrix3Xd p, q;
    std::array<double, 2> planted = {1e300, 1e300};
    for (int f = m.segments[0].first_frame; f <= m.segments[0].last_frame; ++f) {
        PoseJointPositions(*rig.skeleton, m.frames[static_cast<size_t>(f)].pose, p);
        for (size_t side = 0; side < 2; ++side)
            planted[side] = std::min(planted[side], p(1, rig.ankle[side]) * rig.unit_to_m);
    }
    double fastest = 0;
    for (int f = std::max(1, from); f <= to; ++f) {
        PoseJointPositions(*rig.skeleton, m.frames[static_cast<size_t>(f - 1)].pose, p);
        PoseJointPositions(*rig.skeleton, m.frames[static_cast<size_t>(f)].pose, q);
        for (size_t side = 0; side < 2; ++side) {
            const int a = rig.ankle[side];
            if (q(1, a) * rig.unit_to_m > planted[side] + 0.02) continue;
            const Eigen::Vector3d d = q.col(a) - p.col(a);
            fastest = std::max(fastest, std::hypot(d.x(), d.z()) * rig.unit_to_m * 30);
        }
    }
    return fastest;
}

// The walks either side of the crawl keep step with the chain's walking clips: the first walk
// starts at the phase that ends on the walk-into-the-crouch clip's, the last goes on from the
// phase the walk out of it reached. Out of step, the switch blended a planted foot into a
// swinging one, which slid along the floor (measured 2026-12-18: 6.7 m/s into the crouch, 3.9
// out of it; now 0.13 and 0.88).
TEST(CrawlScenes, TheWalksKeepStepWithTheCrouchClips) {
    NEED_ACCAD();
    const ScenarioResult r = RunScene("walk-crawl-walk");
    ASSERT_EQ(r.motion.segments.size(), 3u);
    const anim::CharacterRig& rig = Shared().library->rig;
    const int in = r.motion.segments[1].first_frame, out = r.motion.segments[2].first_frame;
    EXPECT_LT(FastestSkid(rig, r.motion, in - 6, in + 12), 1.0);
    EXPECT_LT(FastestSkid(rig, r.motion, out, out + 12), 1.0);
}

// With the extra clips, a slab at 0.75 m (room for the SFU crawl, 0.65 m at its highest) is
// crawled under on hands and knees: the ACCAD walk into the crouch, a bridge onto all fours
// (no clip has that step: crawl_bridge.h), the SFU crawl, a bridge back onto the feet, the
// ACCAD crouch to walk. Switched by inertialization alone, squat to all fours put the feet
// 10-27 cm under the floor and skidded them at 8.8 m/s: foot skating 0.059 m/s, more with the
// IK than without.
TEST(CrawlScenes, WithTheExtraClipsALowSlabIsCrawledUnderOnHandsAndKnees) {
    NEED_SFU_CRAWL();
    const ScenarioResult r =
        RunSceneOn(SharedWithExtra(), LoadSceneNamed("crawl-on-hands"), "extra_crawl-on-hands");
    ASSERT_EQ(r.motion.segments.size(), 3u);
    const synthesis::SegmentSynthesis& crawl = r.motion.segments[1];
    EXPECT_TRUE(HasNoteStartingWith(crawl, "on hands and knees: the obstacle leaves 0.75 m"));
    for (const char* clip : {"accad_female1_b24_walk_to_crouch", "sfu_Crawling001",
                             "accad_female1_b25_crouch_to_walk"})
        EXPECT_EQ(crawl.report.clips.count(clip), 1u) << clip;
    EXPECT_EQ(crawl.report.clips.count("accad_female1_a08_crouch_to_lie"), 0u);
    // Every frame is some clip's, the bridges' too (half to each end's): the weights sum to 1.
    double weights = 0;
    for (const auto& [clip, w] : crawl.report.clips) weights += w;
    EXPECT_NEAR(weights, 1.0, 1e-9);
    // Its run on all fours holds one whole cycle (2.7 s) from the frame where it loops best:
    // nothing to blend, so it is looped between its best-matching frames.
    EXPECT_TRUE(HasNoteStartingWith(crawl, "1 cycle of sfu_Crawling001 loops well enough"));
    // The motion targets (foot skating 0.0108 m/s, cut 66% by the IK; largest switch jump 1.30
    // rad/s; 2026-12-22), and the supports slide no more than walking's feet skate (hands
    // 0.0023, worst 0.0114; knees 0.0094, worst 0.0109; walking 0.0118).
    ExpectMotionTargets(r, "crawl-on-hands");
    // The IK's cut is measured against this scene's own motion without the IK (0.0316 m/s),
    // on hands and knees too: it was against the prone crawl's (0.0348, a cut of 69%, and
    // 0.0404 once the prone crawl was blended), the comparison run having no scene to choose by.
    ScenarioSettings no_ik;
    no_ik.render = false;
    no_ik.synthesis.foot_ik = false;
    const ScenarioResult without =
        RunScenario(SharedWithExtra(), LoadSceneNamed("crawl-on-hands"), no_ik,
                    testing::ScratchDir("extra_crawl-on-hands_no_ik"));
    EXPECT_NEAR(r.synthesis_metrics["comparisons"]["foot_skating_without_ik_mps"].get<double>(),
                without.synthesis_metrics["quality"]["foot_skating_mps"].get<double>(), 1e-12);
    const double walking = RunScene("walk-around").synthesis_metrics["quality"]["foot_skating_mps"];
    const auto& support = r.synthesis_metrics["behaviours"]["crawl"]["support"][0];
    for (const char* slide : {"knee_slide_mps", "forearm_or_hand_slide_mps", "knee_slide_max_mps",
                              "forearm_or_hand_slide_max_mps"})
        EXPECT_LE(support[slide].get<double>(), walking) << slide;
    EXPECT_EQ(support["under_floor_frames"].get<int>(), 0);
    // No leg joint under the floor anywhere in the chain by more than 2 cm (the foot IK holds
    // the squat's toe 1.2 cm under as the bridge begins).
    const anim::CharacterRig& rig = SharedWithExtra().library->rig;
    Eigen::Matrix3Xd p;
    double lowest = 0;
    for (int f = crawl.first_frame; f <= crawl.last_frame; ++f) {
        PoseJointPositions(*rig.skeleton, r.motion.frames[static_cast<size_t>(f)].pose, p);
        for (size_t side = 0; side < 2; ++side)
            for (const int j : {rig.knee[side], rig.ankle[side], rig.toe[side]})
                lowest = std::min(lowest, p(1, j) * rig.unit_to_m);
    }
    EXPECT_GE(lowest, -0.02);
    // No leg joint jumps, in the bridges either: at most 3.7 m/s about the pelvis (2026-12-21).
    // Carrying the ankle straight between the bridge's ends, not the toes, the foot IK let a
    // foot go 13 cm in a frame where the contacts switched (5.2 m/s).
    EXPECT_LT(FastestLegAboutPelvis(rig, r.motion, crawl.first_frame, crawl.last_frame, 10.0), 5.0);
}

// Under walk-crawl-walk's slab lowered to 0.65 m there is no room for the crawl on hands and
// knees (0.65 m and 5 cm): it is crawled prone on the forearms, as without the extra clips,
// and the report says why. (At 0.70 m, as the scene has it, it goes on hands and knees.)
TEST(CrawlScenes, WithTheExtraClipsASlabTooLowForHandsAndKneesIsCrawledProne) {
    NEED_SFU_CRAWL();
    scene::Scene scene = LoadSceneNamed("walk-crawl-walk");
    ASSERT_FALSE(scene.obstacles.empty());
    scene::Obstacle& slab = scene.obstacles[0];
    slab.center.z() -= 0.05;  // underside 0.70 -> 0.65 m
    slab.mesh = scene::BoxMesh(slab.center, slab.size, slab.yaw_rad);
    const ScenarioResult r = RunSceneOn(SharedWithExtra(), scene, "extra_slab_065");
    ASSERT_EQ(r.motion.segments.size(), 3u);
    const synthesis::SegmentSynthesis& crawl = r.motion.segments[1];
    EXPECT_TRUE(HasNoteStartingWith(crawl, "prone: the obstacle leaves 0.65 m"));
    EXPECT_EQ(crawl.report.clips.count("accad_female1_a11_crawl_forward"), 1u);
    EXPECT_EQ(crawl.report.clips.count("sfu_Crawling001"), 0u);
    ExpectMotionTargets(r, "walk-crawl-walk at 0.65 m");
}

TEST(CrawlScenes, TableAtOneMetreIsBentUnderNotCrawled) {
    NEED_ACCAD();
    const ScenarioResult r = RunScene("bend-under-table");
    EXPECT_EQ(r.synthesis_metrics["behaviours"].count("crawl"), 0u);
}

TEST(CrawlScenes, CompositeJumpsBendsAndCrawls) {
    NEED_ACCAD();
    const ScenarioResult r = RunScene("composite-crawl");
    for (const char* label : {"jump", "bend", "crawl"})
        EXPECT_GE(r.synthesis_metrics["behaviours"][label]["clearance_min_m"].get<double>(), 0.0)
            << label;
    // The walk into the crawl follows the bend, so it starts at the phase the bend left: the
    // chain moves back along the path (0.37 m) until the walk steps into the crouch in step.
    // Out of step, a foot slid 3.55 m/s along the floor into the switch; 0.61 now.
    const auto& segs = r.motion.segments;
    const auto crawl =
        std::find_if(segs.begin(), segs.end(), [](const auto& s) { return s.label == "crawl"; });
    ASSERT_NE(crawl, segs.end());
    EXPECT_LT(FastestSkid(Shared().library->rig, r.motion, crawl->first_frame - 12,
                          crawl->first_frame + 12),
              1.0);
}

// Two generated scenes of every family, planned, classified and synthesized: each matches the
// expectation its geometry implies (the behaviours, or the refusal), and meets the motion
// targets; events too close for any clip sequence (spacing) are refused, never shown through
// an obstacle. (Two missed them: slabs-0001's IK cut the skating by 49.9%, its walk skidding into
// the crouch; mazes-0001 had two frames with a hand 2.8 cm inside a box.)
TEST(GeneratedScenes, EveryFamilyMatchesWhatItsGeometryImplies) {
    NEED_ACCAD();
    const auto dir = testing::ScratchDir("generated_scenes");
    for (const std::string& family : scenegen::FamilyNames()) {
        const auto specs = scenegen::GenerateFamily(family, 2, 5, Shared().character.box_model);
        scenegen::WriteFamily(specs, family, dir / family);
        for (const scenegen::SceneSpec& spec : specs) {
            const scene::Scene scene = scene::LoadScene(dir / family / (spec.name + ".yaml"));
            ScenarioSettings settings;
            settings.render = false;
            const ScenarioResult r =
                RunScenario(Shared(), scene, settings, dir / "out" / spec.name);
            if (spec.expected_status) {
                EXPECT_EQ(r.status, *spec.expected_status) << spec.name;
            } else if (family == "spacing" && r.status == core::ScenarioStatus::kNoMotion) {
                // Events too close for any clip sequence (a jump, then a crawl whose legs
                // would lie on the wall: spacing-0023 of seed 1): refused, naming them and the
                // room missing.
                EXPECT_NE(r.error.find("more path between their obstacles"), std::string::npos)
                    << r.error;
                EXPECT_FALSE(r.motion.conflicts.empty());
            } else {
                EXPECT_EQ(r.status, core::ScenarioStatus::kOk) << spec.name << ": " << r.error;
                EXPECT_TRUE(BehavioursMatch(r.labels(), spec.expected_behaviours))
                    << spec.name << ": " << fmt::format("{}", fmt::join(r.labels(), "-"));
                ExpectMotionTargets(r, spec.name);
            }
        }
    }
}

// A slab near the goal (slabs seed 7, the fifth): the crawl's walk out of the crouch ended
// 1 cm short of the goal, and the walk after it, one frame long, jumped 30.8 rad/s. A last
// walk shorter than a transition is now left out.
TEST(GeneratedScenes, ACrawlEndingAtTheGoalNeedsNoOneFrameWalk) {
    NEED_ACCAD();
    const auto dir = testing::ScratchDir("slab_at_goal");
    const auto specs = scenegen::GenerateFamily("slabs", 6, 7, Shared().character.box_model);
    ASSERT_EQ(specs.size(), 6u);
    scenegen::WriteFamily(specs, "slabs", dir);
    const scene::Scene scene = scene::LoadScene(dir / (specs[4].name + ".yaml"));
    ScenarioSettings settings;
    settings.render = false;
    const ScenarioResult r = RunScenario(Shared(), scene, settings, dir / "out");
    ASSERT_EQ(r.status, core::ScenarioStatus::kOk) << r.error;
    ASSERT_EQ(r.motion.segments.size(), 3u);
    const synthesis::SegmentSynthesis& last = r.motion.segments.back();
    EXPECT_TRUE(last.last_frame < last.first_frame || last.last_frame - last.first_frame >= 10)
        << last.first_frame << "-" << last.last_frame;
    ExpectMotionTargets(r, specs[4].name);
}

}  // namespace
}  // namespace mocapnav::scenario
