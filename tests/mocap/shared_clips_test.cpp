// Every clip of the shared data loads, maps to body parts, and measures plausibly.

#include <gtest/gtest.h>

#include <cmath>

#include "mocap/body_parts.h"
#include "mocap/clip_library.h"
#include "mocap/clip_stats.h"
#include "mocap/forward_kinematics.h"
#include "mocap/manifest.h"
#include "support/test_data.h"

namespace mocapnav::mocap {
namespace {

// Every clip of a folder, with the expectations taken from its manifest: the clip count, the
// real frame rate, and a stature that fits the label (the highest head position of a clip:
// a standing adult's for upright motion, well under a metre for a crawl).
void CheckCollection(const std::filesystem::path& dir, const std::string& name) {
    const Manifest manifest = ReadManifest(dir / "MANIFEST.tsv");
    const auto clips = LoadCollection(dir, name);
    ASSERT_EQ(clips.size(), manifest.entries.size());
    for (const LibraryClip& c : clips) {
        SCOPED_TRACE(c.entry.file);
        const BodyPartMap parts = MapBodyParts(*c.clip.skeleton, c.path.string());
        const JointPositions pos = ComputeJointPositions(c.clip);
        const ClipStats st = ComputeClipStats(c.clip, pos, parts);
        if (c.entry.label == "crawl") {
            EXPECT_GE(st.stature_m, 0.3);
            EXPECT_LE(st.stature_m, 1.0);
        } else {
            EXPECT_GE(st.stature_m, 1.4);
            EXPECT_LE(st.stature_m, 2.0);
        }
        // The manifest's true rate wins over a wrong header (16_01/16_02).
        EXPECT_NEAR(c.clip.fps(), c.entry.effective_fps, 0.5);
        // The manifest's author measured the median hips height and mean ground speed with
        // another FK pass; ours must agree roughly (their floor and smoothing differ).
        if (std::isfinite(c.entry.ref_hips_height_m)) {
            EXPECT_NEAR(st.pelvis_height_median_m, c.entry.ref_hips_height_m, 0.15);
        }
        if (c.entry.label == "walk" || c.entry.label == "run") {
            EXPECT_NEAR(st.mean_ground_speed_mps, c.entry.ref_ground_speed_mps,
                        0.25 * c.entry.ref_ground_speed_mps + 0.15);
        }
    }
}

TEST(SharedClips, AllCmuClipsLoadWithPlausibleStatureAndSpeed) {
    MOCAPNAV_NEED_SHARED_DATA();
    CheckCollection(testing::SharedCmuDir(), "cmu");
}

TEST(SharedClips, AllExtraClipsLoadWithPlausibleStatureAndSpeed) {
    MOCAPNAV_NEED_SHARED_DATA();
    if (testing::SharedExtraDir().empty()) GTEST_SKIP() << "no extra folder";
    CheckCollection(testing::SharedExtraDir(), "extra");
}

TEST(SharedClips, DialectsOfTheSharedDataAreRecognised) {
    MOCAPNAV_NEED_SHARED_DATA();
    const std::pair<const char*, const char*> expected[] = {{"02_01.bvh", "cmu-motionbuilder"},
                                                            {"131_01.bvh", "cmu-3dsmax"},
                                                            {"16_01.bvh", "cmu-asf"},
                                                            {"13_11.bvh", "daz-poser"},
                                                            {"16_11.bvh", "cmu-motionbuilder"}};
    for (const auto& [file, dialect] : expected) {
        const Clip clip = LoadClipAnywhere(testing::SharedCmuDir() / file, 0);
        EXPECT_EQ(MapBodyParts(*clip.skeleton, file).dialect, dialect) << file;
    }
}

TEST(SharedClips, WrongHeaderFrameTimeIsOverriddenAndDropoutSkipped) {
    MOCAPNAV_NEED_SHARED_DATA();
    const Clip jump = LoadClipAnywhere(testing::SharedCmuDir() / "16_01.bvh", 0);
    EXPECT_NEAR(jump.frame_time_s, 1.0 / 120, 1e-9);
    EXPECT_NEAR(jump.duration_s(), 321.0 / 120, 1e-6);
    const Clip brisk = LoadClipAnywhere(testing::SharedCmuDir() / "07_12.bvh", 0);
    EXPECT_EQ(brisk.num_frames(), 262);  // 264 minus T-pose and the all-zero frame
    for (int f = 0; f < brisk.num_frames(); ++f)
        EXPECT_GT(brisk.channels().row(f).cwiseAbs().sum(), 1.0) << f;
}

}  // namespace
}  // namespace mocapnav::mocap
