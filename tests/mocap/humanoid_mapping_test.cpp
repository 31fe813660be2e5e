// Humanoid skeletons of other tools' conventions map by structure to the joints their roles
// name, with left and right right and the unit inferred from the rest pose; a one-frame rest
// pose maps too, and a skeleton that is not a humanoid says why.

#include <algorithm>
#include <iterator>
#include <sstream>

#include <gtest/gtest.h>

#include "mocap/body_parts.h"
#include "mocap/bvh.h"
#include "mocap/humanoid_fixtures.h"
#include "mocap/joint_names.h"
#include "mocap/structural_mapping.h"

namespace mocapnav::mocap {
namespace {

using testing::HumanoidConventions;
using testing::RoleName;

Skeleton Parse(const std::string& text, const std::string& name) {
    return Skeleton::FromRaw(ParseBvh(text, name).root);
}

TEST(HumanoidMapping, EveryConventionMapsToItsRoles) {
    for (const auto& c : HumanoidConventions()) {
        SCOPED_TRACE(c.name);
        const Skeleton s = Parse(testing::HumanoidBvh(c), c.name + ".bvh");
        const BodyPartMap m = MapBodyParts(s, c.name);
        const auto expect = [&](BodyPart part, const std::string& role, char side) {
            std::string want = RoleName(c, role, side);
            if (role == "toe" && want.empty()) want = RoleName(c, "foot", side) + "_End";
            EXPECT_EQ(s.name(m[part]), want)
                << BodyPartName(part) << ": " << m.match[static_cast<size_t>(part)].how;
        };
        expect(BodyPart::kPelvis, "pelvis", 0);
        expect(BodyPart::kHead, "head", 0);
        // A dialect of the shared data names its own spine joint; by structure it is where
        // the arms branch.
        if (m.dialect == "structure")
            expect(BodyPart::kSpine, RoleName(c, "spine2", 0).empty() ? "spine1" : "spine2", 0);
        for (char side : {'L', 'R'}) {
            const bool l = side == 'L';
            expect(l ? BodyPart::kLeftHip : BodyPart::kRightHip, "thigh", side);
            expect(l ? BodyPart::kLeftKnee : BodyPart::kRightKnee, "shin", side);
            expect(l ? BodyPart::kLeftFoot : BodyPart::kRightFoot, "foot", side);
            expect(l ? BodyPart::kLeftToe : BodyPart::kRightToe, "toe", side);
        }
        EXPECT_DOUBLE_EQ(GuessUnitFromSkeleton(s, m), c.unit_to_m);
        const RestGeometry g = MeasureRestPose(s, m);
        EXPECT_GT(g.stature * c.unit_to_m, 1.5);
        EXPECT_LT(g.stature * c.unit_to_m, 1.9);
        EXPECT_NEAR(g.up.norm(), 1.0, 1e-9);
        EXPECT_NEAR(std::abs(c.z_up ? g.up.z() : g.up.y()), 1.0, 1e-9);
    }
}

TEST(HumanoidMapping, SidesComeFromTheRestPoseWhenTheNamesLie) {
    // Left and right names swapped: the structure still knows which leg is on the left.
    auto c = HumanoidConventions().front();
    std::swap(c.left, c.right);
    const Skeleton s = Parse(testing::HumanoidBvh(c), "swapped.bvh");
    std::string why;
    const auto m = MapByStructure(s, &why);
    ASSERT_TRUE(m) << why;
    EXPECT_EQ(s.name((*m)[BodyPart::kLeftKnee]), "mixamorig:RightLeg");
    EXPECT_NE(m->match[static_cast<size_t>(BodyPart::kLeftKnee)].how.find("names say the other"),
              std::string::npos);
    EXPECT_LT(m->match[static_cast<size_t>(BodyPart::kLeftKnee)].confidence, 0.6);
}

TEST(HumanoidMapping, ANonHumanoidSaysWhatIsMissing) {
    const std::string snake =
        "HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation "
        "Xrotation Yrotation\n JOINT b\n {\n  OFFSET 0 0 10\n  CHANNELS 3 Zrotation Xrotation "
        "Yrotation\n  End Site\n  {\n   OFFSET 0 0 10\n  }\n }\n}\nMOTION\nFrames: 1\nFrame "
        "Time: 0.033\n0 0 0 0 0 0 0 0 0\n";
    const Skeleton s = Parse(snake, "snake.bvh");
    const MappingAttempt a = TryMapBodyParts(s);
    EXPECT_FALSE(a.map);
    EXPECT_NE(a.failure.find("no joint where the legs and the spine part"), std::string::npos)
        << a.failure;
    try {
        MapBodyParts(s, "snake.bvh");
        ADD_FAILURE() << "mapped a snake";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("snake.bvh"), std::string::npos) << e.what();
    }
}

// What other BVH writers do: CRLF line endings, the root's rotations before its positions, a
// frame time printed to full double precision.
TEST(HumanoidMapping, FilesOfOtherBvhWritersReadAndMap) {
    const std::string mixamo = testing::HumanoidBvh(HumanoidConventions().front());
    std::string crlf;
    for (char ch : mixamo) crlf += ch == '\n' ? std::string("\r\n") : std::string(1, ch);
    // The root's channels rotation first: the first three values of each frame row move back.
    std::string rotation_first;
    {
        const std::string from =
            "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
            "Yrotation";
        std::string text = mixamo;
        text.replace(text.find(from), from.size(),
                     "CHANNELS 6 Zrotation Xrotation Yrotation Xposition Yposition Zposition");
        const size_t motion = text.find("Frame Time:");
        rotation_first = text.substr(0, text.find('\n', motion) + 1);
        std::istringstream rows(text.substr(rotation_first.size()));
        for (std::string row; std::getline(rows, row);) {
            std::istringstream in(row);
            std::vector<std::string> v{std::istream_iterator<std::string>(in), {}};
            std::rotate(v.begin(), v.begin() + 3, v.begin() + 6);
            for (size_t i = 0; i < v.size(); ++i) rotation_first += (i ? " " : "") + v[i];
            rotation_first += "\n";
        }
    }
    std::string precise = mixamo;
    precise.replace(precise.find("Frame Time: 0.0333333"), 21, "Frame Time: 0.033333333333333333");
    for (const auto& [name, text] :
         {std::pair{"crlf", crlf}, std::pair{"rotation-first", rotation_first},
          std::pair{"full-precision", precise}}) {
        SCOPED_TRACE(name);
        const BvhDocument doc = ParseBvh(text, std::string(name) + ".bvh");
        EXPECT_EQ(doc.num_frames, 2);
        const Skeleton s = Skeleton::FromRaw(doc.root);
        const BodyPartMap m = MapBodyParts(s, name);
        EXPECT_EQ(s.name(m[BodyPart::kLeftKnee]), "mixamorig:LeftLeg");
        EXPECT_NEAR(doc.frame_time_s, 1.0 / 30, 1e-6);
        // The root's height in frame 0 is the same whichever order its channels come in.
        const Eigen::Vector3d root =
            s.channels(0).has_position()
                ? Eigen::Vector3d(doc.motion[static_cast<size_t>(s.channels(0).position[0])],
                                  doc.motion[static_cast<size_t>(s.channels(0).position[1])],
                                  doc.motion[static_cast<size_t>(s.channels(0).position[2])])
                : Eigen::Vector3d::Zero();
        EXPECT_NEAR(root.y(), 95.0, 1e-9);
    }
}

TEST(JointNames, SidesAndPartsWhateverTheConvention) {
    for (const char* n :
         {"LeftUpLeg", "left_up_leg", "L_Thigh", "thigh_l", "Bip01 L Thigh", "mixamorig:LeftUpLeg",
          "CC_Base_L_Thigh", "lThigh", "lfemur", "UpperLeg_L", "LeftUpperLeg"}) {
        EXPECT_EQ(NameSide(n), Side::kLeft) << n;
        EXPECT_EQ(NamePart(n), "thigh") << n;
    }
    for (const char* n : {"RightLeg", "calf_r", "Bip01 R Calf", "rtibia", "RShin"}) {
        EXPECT_EQ(NameSide(n), Side::kRight) << n;
        EXPECT_EQ(NamePart(n), "shin") << n;
    }
    EXPECT_EQ(NamePart("LeftToeBase"), "toe");
    EXPECT_EQ(NamePart("ball_l"), "toe");
    EXPECT_EQ(NamePart("Head"), "head");
    EXPECT_EQ(NameSide("Spine1"), Side::kNone);
    EXPECT_EQ(NameSide("root"), Side::kNone);
    EXPECT_EQ(NameSide("LowerBack"), Side::kNone);
}

}  // namespace
}  // namespace mocapnav::mocap
