// The crawl's supports planted on the real ACCAD prone crawl, retargeted onto CMU 02_01 as the
// scenario does: the performer's knees and arms reach under this character's floor. (Here, not
// in the synthesis tests, for the retargeting.)

#include "synthesis/support_planting.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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
    // (measured: knees 0.0014 against 0.024 m/s, arms 0.011 against 0.025). Before the hips were
    // lifted, the knees stayed under the floor and the ankles moved more than 5 cm.
    const CrawlSupport held = MeasureCrawlSupport(rig, frames, 0, last, 30);
    const CrawlSupport loose = MeasureCrawlSupport(rig, c->frames, 0, last, 30);
    EXPECT_GT(held.frames, 300);
    EXPECT_LT(held.knee_slide_mps, 0.5 * loose.knee_slide_mps);
    EXPECT_LT(held.arm_slide_mps, 0.6 * loose.arm_slide_mps);
}

}  // namespace
}  // namespace mocapnav::synthesis
