// The crawl's supports planted on the real ACCAD prone crawl, retargeted onto CMU 02_01 as the
// scenario does: the performer's knees and arms reach under this character's floor. (Here, not
// in the synthesis tests, for the retargeting.)

#include "synthesis/crawl/crawl_support_planting.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "anim/body_capsules.h"
#include "mocap/clip_library.h"
#include "retarget/retargeter.h"
#include "support/test_data.h"
#include "synthesis/quality_metrics.h"

namespace mocapnav::synthesis {
namespace {

struct Crawl {
    CharacterRig rig;
    std::vector<SynthFrame> frames;
};

// The crawl in place, as the crawl controller plays it (30 fps), or nothing without the data.
const Crawl* RetargetedCrawl() {
    static const Crawl* c = []() -> const Crawl* {
        const auto accad = testing::SharedCmuDir().parent_path() / "accad";
        const auto path = accad / "accad_female1_a11_crawl_forward.bvh";
        if (testing::SharedCmuDir().empty() || !std::filesystem::exists(path)) return nullptr;
        auto* out = new Crawl;
        const mocap::Clip character =
            mocap::LoadClipAnywhere(testing::SharedCmuDir() / "02_01.bvh", 0);
        out->rig = MakeRig(character, "02_01.bvh");
        const mocap::Clip crawl = mocap::LoadClipAnywhere(path, 0);
        const mocap::Clip onto =
            retarget::Retargeter(retarget::SkeletonOfClip(crawl, path.string()),
                                 retarget::SkeletonOfClip(character, "02_01.bvh"))
                .Retarget(crawl);
        const SourceMotion m = Retarget(out->rig, onto, "crawl");
        for (const Pose& p : m.poses) out->frames.push_back({p, {0.0, 0.0}});
        return out;
    }();
    return c;
}

// The lowest knee-capsule surface over the crawling frames (pelvis under 0.45 m), metres.
double LowestKnee(const CharacterRig& rig, const std::vector<SynthFrame>& frames) {
    double lowest = 1e300;
    Eigen::Matrix3Xd p;
    for (const SynthFrame& f : frames) {
        PoseJointPositions(*rig.skeleton, f.pose, p);
        if (p(1, 0) * rig.unit_to_m >= 0.45) continue;
        for (int knee : rig.knee) lowest = std::min(lowest, p(1, knee) * rig.unit_to_m - 0.055);
    }
    return lowest;
}

TEST(PlantCrawlSupports, KneesStayOnTheFloorNotUnderItAndTheHipsRiseForThem) {
    const Crawl* c = RetargetedCrawl();
    if (!c) {
        if (testing::DataRequired()) FAIL() << "shared ACCAD data missing";
        GTEST_SKIP() << "ACCAD crawl not found beside the CMU folder";
    }
    const CharacterRig& rig = c->rig;
    // The retargeted performer's knees go under the floor (3.8 cm at their deepest).
    ASSERT_LT(LowestKnee(rig, c->frames), -0.02);
    std::vector<SynthFrame> frames = c->frames;
    const int last = static_cast<int>(frames.size()) - 1;
    PlantCrawlSupports(rig, frames, 0, last, 30);
    EXPECT_GE(LowestKnee(rig, frames), -0.01);
    // The hips are raised where a resting knee needs it, never lowered, by at most 12 cm, and
    // smoothly: no one-frame change of the raise over 1 cm.
    double most = 0, prev = 0;
    for (size_t f = 0; f < frames.size(); ++f) {
        const double raise =
            (frames[f].pose.root_position.y() - c->frames[f].pose.root_position.y()) *
            rig.unit_to_m;
        EXPECT_GE(raise, -1e-12) << "frame " << f;
        EXPECT_LE(std::abs(raise - prev), 0.01) << "frame " << f;
        most = std::max(most, raise);
        prev = raise;
    }
    EXPECT_GT(most, 0.01);
    EXPECT_LT(most, 0.12);
    // The feet stay where the clip put them, the trunk rising above them: an ankle moves less
    // than 5 cm (the shin, of fixed length, is only aimed back at it from the moved knee).
    Eigen::Matrix3Xd before, after;
    for (size_t f = 0; f < frames.size(); ++f) {
        PoseJointPositions(*rig.skeleton, c->frames[f].pose, before);
        PoseJointPositions(*rig.skeleton, frames[f].pose, after);
        if (before(1, 0) * rig.unit_to_m >= 0.45) continue;
        for (int ankle : rig.ankle)
            EXPECT_LT((after.col(ankle) - before.col(ankle)).norm() * rig.unit_to_m, 0.05)
                << "frame " << f;
    }
    // Held where they rest: the knees and arms slide less than the clip's own in-place frames
    // (measured: knees 0.0014 against 0.024 m/s, arms 0.0089 against 0.025). Before the hips were
    // lifted, the knees stayed under the floor and the ankles moved more than 5 cm.
    const CrawlSupport held = MeasureCrawlSupport(rig, frames, 0, last, 30);
    const CrawlSupport loose = MeasureCrawlSupport(rig, c->frames, 0, last, 30);
    EXPECT_GT(held.frames, 300);
    EXPECT_LT(held.knee_slide_mps, 0.5 * loose.knee_slide_mps);
    EXPECT_LT(held.arm_slide_mps, 0.6 * loose.arm_slide_mps);
}

// Planted, no joint of the arms (elbow, wrist, fingers, thumb: the metric's arm capsules,
// 4.5 cm) goes more than 1 cm under the floor while the character crawls on its forearms:
// the retargeted performer's reach 15 cm under it, and 4.8 cm with the hand's turn held from
// a rest's first frame and the elbow left where the IK put it. Lying flat (the
// clip's rest at each end, pelvis under 0.2 m) with the hands under the shoulders, this
// character's longer arm cannot fold between shoulder and floor: the elbow stays under it
// there (12 cm), as the clip has it. The scenes' crawls do not lie down.
TEST(PlantCrawlSupports, NoArmJointGoesUnderTheFloorOnTheForearms) {
    const Crawl* c = RetargetedCrawl();
    if (!c) {
        if (testing::DataRequired()) FAIL() << "shared ACCAD data missing";
        GTEST_SKIP() << "ACCAD crawl not found beside the CMU folder";
    }
    const CharacterRig& rig = c->rig;
    std::vector<SynthFrame> frames = c->frames;
    const int last = static_cast<int>(frames.size()) - 1;
    PlantCrawlSupports(rig, frames, 0, last, 30);
    std::vector<int> arm;  // the arms' capsule ends, as MeasureCrawlSupport takes them
    for (const BodyCapsule& b : BodyCapsules(rig)) {
        const auto& u = rig.upper_body;
        if (std::find(u.begin(), u.end(), b.to) != u.end() && b.radius_m < 0.05)
            arm.push_back(b.to);
    }
    ASSERT_GE(arm.size(), 6u);
    auto deepest = [&](const std::vector<SynthFrame>& motion) {
        double most = 0;
        int on_forearms = 0;
        Eigen::Matrix3Xd q;
        for (const SynthFrame& f : motion) {
            PoseJointPositions(*rig.skeleton, f.pose, q);
            const double pelvis = q(1, 0) * rig.unit_to_m;
            if (pelvis >= 0.45 || pelvis < 0.2) continue;
            ++on_forearms;
            for (int j : arm) most = std::max(most, 0.045 - q(1, j) * rig.unit_to_m);
        }
        EXPECT_GT(on_forearms, 300);
        return most;
    };
    EXPECT_GT(deepest(c->frames), 0.04);
    EXPECT_LE(deepest(frames), 0.01);
    // The hands still rest on the floor (within 3 cm of it) through most crawling frames.
    const CrawlSupport planted = MeasureCrawlSupport(rig, frames, 0, last, 30);
    EXPECT_GE(planted.arms_on_floor, planted.frames * 9 / 10);
}

// The crawl's slide counts only successive frames: a crawl interrupted by frames that are not
// crawling (a squat, the character standing) and resumed elsewhere does not slide across the
// gap. Here the second half resumes 0.5 m along after a second stood up.
TEST(MeasureCrawlSupport, SlideSkipsTheFramesThatAreNotCrawling) {
    const Crawl* c = RetargetedCrawl();
    if (!c) {
        if (testing::DataRequired()) FAIL() << "shared ACCAD data missing";
        GTEST_SKIP() << "ACCAD crawl not found beside the CMU folder";
    }
    const CharacterRig& rig = c->rig;
    const std::vector<SynthFrame>& whole = c->frames;
    const size_t half = whole.size() / 2;
    std::vector<SynthFrame> split(whole.begin(), whole.begin() + static_cast<long>(half) + 1);
    for (int k = 0; k < 30; ++k) {
        SynthFrame up = whole[half];
        up.pose.root_position.y() += 1.0 / rig.unit_to_m;  // out of the crawl
        split.push_back(up);
    }
    for (size_t f = half + 1; f < whole.size(); ++f) {
        SynthFrame moved = whole[f];
        moved.pose.root_position.x() += 0.5 / rig.unit_to_m;
        split.push_back(moved);
    }
    const CrawlSupport a =
        MeasureCrawlSupport(rig, whole, 0, static_cast<int>(whole.size()) - 1, 30);
    const CrawlSupport b =
        MeasureCrawlSupport(rig, split, 0, static_cast<int>(split.size()) - 1, 30);
    ASSERT_EQ(a.frames, b.frames);
    ASSERT_GT(a.arm_slide_mps, 0.0);
    // One pair of frames fewer: within 5%. Counted, the 0.5 m in one frame (15 m/s) would add
    // about 15 / 300 m/s to each joint.
    EXPECT_NEAR(b.arm_slide_mps, a.arm_slide_mps, 0.05 * a.arm_slide_mps);
    EXPECT_NEAR(b.knee_slide_mps, a.knee_slide_mps, 0.05 * a.knee_slide_mps + 1e-4);
}

}  // namespace
}  // namespace mocapnav::synthesis
