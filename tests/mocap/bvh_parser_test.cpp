#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "mocap/body_parts.h"
#include "mocap/bvh.h"
#include "support/bvh_fixtures.h"
#include "mocap/clip.h"
#include "mocap/forward_kinematics.h"

namespace mocapnav::mocap {
namespace {
using testing::FixtureBvh;
using testing::FixtureSkeleton;
using testing::FixtureStyle;

// ---- validity first: every malformed input gives its error at the right line ----------

const char* kValid =
    "HIERARCHY\n"                                                                 // 1
    "ROOT Hips\n"                                                                 // 2
    "{\n"                                                                         // 3
    "\tOFFSET 0 0 0\n"                                                            // 4
    "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"  // 5
    "\tJOINT Chest\n"                                                             // 6
    "\t{\n"                                                                       // 7
    "\t\tOFFSET 0 1 0\n"                                                          // 8
    "\t\tCHANNELS 3 Zrotation Yrotation Xrotation\n"                              // 9
    "\t\tEnd Site\n"                                                              // 10
    "\t\t{\n"                                                                     // 11
    "\t\t\tOFFSET 0 1 0\n"                                                        // 12
    "\t\t}\n"                                                                     // 13
    "\t}\n"                                                                       // 14
    "}\n"                                                                         // 15
    "MOTION\n"                                                                    // 16
    "Frames: 2\n"                                                                 // 17
    "Frame Time: 0.0083333\n"                                                     // 18
    "0 1 2 3 4 5 6 7 8\n"                                                         // 19
    "0 1 2 3 4 5 6 7 8\n";                                                        // 20

std::string ReplaceLine(const std::string& text, int line, const std::string& with) {
    size_t start = 0;
    for (int l = 1; l < line; ++l) start = text.find('\n', start) + 1;
    const size_t end = text.find('\n', start);
    return text.substr(0, start) + with + text.substr(end);
}

std::string DropLine(const std::string& text, int line) {
    size_t start = 0;
    for (int l = 1; l < line; ++l) start = text.find('\n', start) + 1;
    return text.substr(0, start) + text.substr(text.find('\n', start) + 1);
}

struct BadCase {
    const char* name;
    std::string text;
    const char* message;
    int line;
};

class MalformedBvh : public ::testing::TestWithParam<BadCase> {};

TEST_P(MalformedBvh, ThrowsInputErrorWithLocation) {
    const BadCase& c = GetParam();
    try {
        ParseBvh(c.text, "bad.bvh");
        FAIL() << "no error for " << c.name;
    } catch (const core::InputError& e) {
        EXPECT_NE(e.message().find(c.message), std::string::npos) << c.name << ": " << e.what();
        EXPECT_EQ(e.where().file, "bad.bvh");
        EXPECT_EQ(e.where().line, c.line) << c.name << ": " << e.what();
        EXPECT_GE(e.where().column, 1) << c.name;
    }
}

std::string Deep(int depth) {
    std::string s = "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 0\n";
    for (int i = 0; i < depth; ++i) s += "JOINT j\n{\nOFFSET 0 0 0\nCHANNELS 0\n";
    for (int i = 0; i <= depth; ++i) s += "}\n";
    return s + "MOTION\nFrames: 0\nFrame Time: 0.01\n";
}

INSTANTIATE_TEST_SUITE_P(
    AllCases, MalformedBvh,
    ::testing::Values(
        BadCase{"empty", "", "empty file", 1},
        BadCase{"binary", std::string("BVH\0\x01\x02", 6), "binary", 1},
        BadCase{"truncated_motion", DropLine(kValid, 20), "file ends after 1 of 2 frames", 20},
        BadCase{"truncated_hierarchy", std::string(kValid).substr(0, 150), "file ends", 9},
        BadCase{"too_few_values", ReplaceLine(kValid, 20, "0 1 2"),
                "frame 1 has 3 values, expected 9", 20},
        BadCase{"too_many_values", ReplaceLine(kValid, 19, "0 1 2 3 4 5 6 7 8 9"),
                "more than 9 values", 19},
        BadCase{"non_numeric", ReplaceLine(kValid, 19, "0 1 x 3 4 5 6 7 8"), "'x' is not a number",
                19},
        BadCase{"nan", ReplaceLine(kValid, 20, "0 1 2 nan 4 5 6 7 8"), "not finite", 20},
        BadCase{"inf", ReplaceLine(kValid, 19, "0 1 2 3 4 5 inf 7 8"), "not finite", 19},
        BadCase{"negative_frames", ReplaceLine(kValid, 17, "Frames: -3"), "negative frame count",
                17},
        BadCase{"absurd_frames", ReplaceLine(kValid, 17, "Frames: 99999999"), "impossible", 17},
        BadCase{"frames_not_a_number", ReplaceLine(kValid, 17, "Frames: many"), "whole number", 17},
        BadCase{"bad_frame_time", ReplaceLine(kValid, 18, "Frame Time: -1"), "frame time", 18},
        BadCase{"missing_end_site_brace", DropLine(kValid, 13), "missing '}'", 15},
        BadCase{"unknown_channel",
                ReplaceLine(kValid, 9, "\t\tCHANNELS 3 Zrotation Wrotation Xrotation"),
                "unknown channel name 'Wrotation'", 9},
        BadCase{"bad_offset", ReplaceLine(kValid, 8, "\t\tOFFSET 0 one 0"), "OFFSET", 8},
        BadCase{"unexpected_keyword", ReplaceLine(kValid, 10, "\t\tBONE x"), "unexpected 'BONE'",
                10},
        BadCase{"extra_frames", std::string(kValid) + "0 1 2 3 4 5 6 7 8\n",
                "text after the last of 2 frames", 21},
        BadCase{"too_deep", Deep(300), "deeper than 256", 1026}),
    [](const ::testing::TestParamInfo<BadCase>& p) { return std::string(p.param.name); });

// ---- behaviour -------------------------------------------------------------------------

TEST(BvhParser, ReadsTheValidBaseCase) {
    const BvhDocument doc = ParseBvh(kValid, "ok.bvh");
    EXPECT_EQ(doc.num_channels, 9);
    EXPECT_EQ(doc.num_frames, 2);
    EXPECT_DOUBLE_EQ(doc.frame_time_s, 0.0083333);
    EXPECT_EQ(doc.root.children.size(), 1u);
    EXPECT_EQ(doc.root.children[0].children[0].name, "Chest_End");
    EXPECT_EQ(doc.root.children[0].line, 6);
    EXPECT_EQ(doc.motion_first_line, 19);
    EXPECT_DOUBLE_EQ(doc.motion[9 + 8], 8.0);
}

class DialectFixture : public ::testing::TestWithParam<const char*> {};

TEST_P(DialectFixture, ParsesAndMapsBodyParts) {
    const std::string dialect = GetParam();
    FixtureStyle style;
    if (dialect == "cmu-3dsmax") style.mixed_eol = true;
    if (dialect == "daz-poser") style.rotation = "ZXY";
    if (dialect == "sfu") {
        style.eol = "\r\n";
        style.rotation = style.root_rotation = "XYZ";
    }
    if (dialect == "bandai-namco") {
        style.six_channels_everywhere = true;
        style.header_sep = "\t";
        style.rotation = style.root_rotation = "ZXY";
        style.indent = "  ";
    }
    const auto joints = FixtureSkeleton(dialect);
    const BvhDocument doc = ParseBvh(FixtureBvh(joints, style), dialect + ".bvh");
    const Clip clip = ClipFromDocument(doc, dialect, 1.0);
    const BodyPartMap parts = MapBodyParts(*clip.skeleton, dialect + ".bvh");
    EXPECT_EQ(parts.dialect, dialect);
    EXPECT_EQ(clip.num_frames(), style.frames);

    // The shank is 7.3 units long in every fixture: position channels that repeat the OFFSET
    // (Bandai) must replace it, not add to it.
    const JointPositions pos = ComputeJointPositions(clip);
    for (int f = 0; f < clip.num_frames(); ++f) {
        const double shank =
            (pos.At(f, parts[BodyPart::kLeftFoot]) - pos.At(f, parts[BodyPart::kLeftKnee])).norm();
        EXPECT_NEAR(shank, 7.3, 1e-9) << dialect << " frame " << f;
    }
    // +Y up in the file is +Z up in the scene: the head is above the feet.
    EXPECT_GT(pos.Height(0, parts[BodyPart::kHead]),
              pos.Height(0, parts[BodyPart::kLeftFoot]) + 10);
}

INSTANTIATE_TEST_SUITE_P(AllDialects, DialectFixture,
                         ::testing::Values("cmu-motionbuilder", "cmu-3dsmax", "cmu-asf",
                                           "daz-poser", "bandai-namco", "sfu"),
                         [](const auto& p) {
                             std::string n = p.param;
                             for (char& c : n) c = (c == '-') ? '_' : c;
                             return n;
                         });

TEST(BvhParser, ChildlessJointWithChannelsIsAJointWithoutEndSite) {
    FixtureStyle style;
    const BvhDocument doc = ParseBvh(FixtureBvh(FixtureSkeleton("sfu"), style), "sfu.bvh");
    const Skeleton s = Skeleton::FromRaw(doc.root);
    const int wrist = s.Find("L_Wrist_End");
    ASSERT_GE(wrist, 0);
    EXPECT_FALSE(s.is_end_site(wrist));
    EXPECT_EQ(s.channels(wrist).num_rotations, 3);
    EXPECT_TRUE(s.Children(wrist).empty());
}

TEST(BvhParser, UnmappableSkeletonNamesTheMissingPart) {
    auto joints = FixtureSkeleton("cmu-motionbuilder");
    for (auto& j : joints) {
        if (j.name == "Head") j.name = "Skull";
        if (j.parent == "Head") j.parent = "Skull";
    }
    const BvhDocument doc = ParseBvh(FixtureBvh(joints, FixtureStyle{}), "odd.bvh");
    try {
        MapBodyParts(Skeleton::FromRaw(doc.root), "odd.bvh");
        FAIL();
    } catch (const core::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("head (joint 'Head')"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("odd.bvh"), std::string::npos);
    }
}

TEST(BvhParser, SpacesTabsAndHeaderSeparatorsAreEquivalent) {
    FixtureStyle a, b;
    b.indent = "    ";
    b.header_sep = "\t";
    b.eol = "\r\n";
    const auto joints = FixtureSkeleton("cmu-motionbuilder");
    const BvhDocument da = ParseBvh(FixtureBvh(joints, a), "a.bvh");
    const BvhDocument db = ParseBvh(FixtureBvh(joints, b), "b.bvh");
    EXPECT_EQ(da.motion, db.motion);
    EXPECT_EQ(da.num_channels, db.num_channels);
}

TEST(BvhRoundTrip, ReadWriteReadReproducesChannels) {
    FixtureStyle style;
    style.frames = 7;
    for (const char* d : {"cmu-motionbuilder", "bandai-namco", "sfu", "daz-poser"}) {
        style.six_channels_everywhere = std::string(d) == "bandai-namco";
        const BvhDocument first = ParseBvh(FixtureBvh(FixtureSkeleton(d), style), "a.bvh");
        const Clip clip = ClipFromDocument(first, d, 1.0);
        const BvhDocument second = ParseBvh(WriteBvh(clip.ToDocument()), "b.bvh");
        ASSERT_EQ(second.num_channels, first.num_channels) << d;
        ASSERT_EQ(second.num_frames, first.num_frames) << d;
        for (size_t i = 0; i < first.motion.size(); ++i)
            EXPECT_NEAR(second.motion[i], first.motion[i], 1e-4);
        const Skeleton s1 = Skeleton::FromRaw(first.root), s2 = Skeleton::FromRaw(second.root);
        ASSERT_EQ(s1.num_joints(), s2.num_joints());
        for (int j = 0; j < s1.num_joints(); ++j) {
            EXPECT_EQ(s1.name(j), s2.name(j));
            EXPECT_EQ(s1.parent(j), s2.parent(j));
            EXPECT_TRUE(s1.offset(j).isApprox(s2.offset(j)));
        }
    }
}

}  // namespace
}  // namespace mocapnav::mocap
