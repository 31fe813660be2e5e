// Humanoid skeletons of other tools' conventions map by structure to the joints their roles
// name, with left and right right and the unit inferred from the rest pose; a one-frame rest
// pose maps too, and a skeleton that is not a humanoid says why.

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
