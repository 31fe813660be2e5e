// Structural body-part mapping on the real data: every skeleton of the shared folders maps by
// structure alone to the joints its dialect names (the spine part may be another joint of the
// upper spine), and its rest pose gives the manifest's unit.

#include "mocap/structural_mapping.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include "mocap/bvh.h"
#include "mocap/clip.h"
#include "mocap/forward_kinematics.h"
#include "mocap/manifest.h"
#include "support/test_data.h"

namespace mocapnav::mocap {
namespace {

void CheckFolder(const std::filesystem::path& dir) {
    const Manifest manifest = ReadManifest(dir / "MANIFEST.tsv");
    ASSERT_FALSE(manifest.entries.empty());
    for (const ManifestEntry& e : manifest.entries) {
        SCOPED_TRACE(e.file);
        const Clip clip = ClipFromDocument(ReadBvhFile(dir / e.file), e.file, e.unit_to_m);
        const Skeleton& s = *clip.skeleton;
        const BodyPartMap by_name = MapBodyParts(s, e.file);
        const JointPositions fk = ComputeJointPositions(clip);
        // Frame 0 in file units and axes (FK gives scene metres): for bone-axis rigs.
        std::vector<Eigen::Vector3d> frame0;
        for (int j = 0; j < s.num_joints(); ++j) frame0.push_back(fk.At(0, j));
        std::string why;
        const std::optional<BodyPartMap> by_structure = MapByStructure(s, &why, &frame0);
        ASSERT_TRUE(by_structure) << why;
        for (int p = 0; p < kBodyPartCount; ++p) {
            const BodyPart part = static_cast<BodyPart>(p);
            if (part == BodyPart::kSpine) continue;
            EXPECT_EQ(s.name((*by_structure)[part]), s.name(by_name[part]))
                << BodyPartName(part) << ": " << by_structure->match[static_cast<size_t>(p)].how;
        }
        // The spine part is of the upper spine: above the pelvis, below the head.
        const auto& sp = *by_structure;
        EXPECT_NE(sp[BodyPart::kSpine], sp[BodyPart::kPelvis]);
        EXPECT_NE(sp[BodyPart::kSpine], sp[BodyPart::kHead]);
        EXPECT_NEAR(GuessUnitFromSkeleton(s, sp), e.unit_to_m, 1e-9)
            << "leg " << MeasureRestPose(s, sp).leg_length;
    }
}

TEST(StructuralMapping, EveryCmuSkeletonMapsAsItsDialectSays) {
    MOCAPNAV_NEED_SHARED_DATA();
    CheckFolder(testing::SharedCmuDir());
}

TEST(StructuralMapping, EveryAccadSkeletonMapsAsItsDialectSays) {
    MOCAPNAV_NEED_SHARED_DATA();
    const auto accad = testing::SharedCmuDir().parent_path() / "accad";
    if (!std::filesystem::exists(accad / "MANIFEST.tsv")) GTEST_SKIP() << "no accad folder";
    CheckFolder(accad);
}

TEST(StructuralMapping, EveryExtraSkeletonMapsAsItsDialectSays) {
    MOCAPNAV_NEED_SHARED_DATA();
    if (testing::SharedExtraDir().empty()) GTEST_SKIP() << "no extra folder";
    CheckFolder(testing::SharedExtraDir());
}

}  // namespace
}  // namespace mocapnav::mocap

namespace mocapnav::mocap {
namespace {

// A Reallusion Character Creator rig's names (RL_BoneRoot, CC_Base_*), its head leaning
// forward so that a breast's End Site stands higher than the top of the head: the structure's
// highest chain runs to the breast, and the joint named the head must win.
constexpr const char* kCcRig = R"(HIERARCHY
ROOT RL_BoneRoot
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT CC_Base_Hip
  {
    OFFSET 0 95 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    JOINT CC_Base_Pelvis
    {
      OFFSET 0 0 0
      CHANNELS 3 Zrotation Xrotation Yrotation
      JOINT CC_Base_L_Thigh
      { OFFSET 9 -3 0
        CHANNELS 3 Zrotation Xrotation Yrotation
        JOINT CC_Base_L_Calf
        { OFFSET 0 -42 0
          CHANNELS 3 Zrotation Xrotation Yrotation
          JOINT CC_Base_L_Foot
          { OFFSET 0 -42 0
            CHANNELS 3 Zrotation Xrotation Yrotation
            JOINT CC_Base_L_ToeBase
            { OFFSET 0 -6 12
              CHANNELS 3 Zrotation Xrotation Yrotation
              End Site { OFFSET 0 0 5 } } } } }
      JOINT CC_Base_R_Thigh
      { OFFSET -9 -3 0
        CHANNELS 3 Zrotation Xrotation Yrotation
        JOINT CC_Base_R_Calf
        { OFFSET 0 -42 0
          CHANNELS 3 Zrotation Xrotation Yrotation
          JOINT CC_Base_R_Foot
          { OFFSET 0 -42 0
            CHANNELS 3 Zrotation Xrotation Yrotation
            JOINT CC_Base_R_ToeBase
            { OFFSET 0 -6 12
              CHANNELS 3 Zrotation Xrotation Yrotation
              End Site { OFFSET 0 0 5 } } } } }
    }
    JOINT CC_Base_Waist
    { OFFSET 0 5 0
      CHANNELS 3 Zrotation Xrotation Yrotation
      JOINT CC_Base_Spine01
      { OFFSET 0 12 0
        CHANNELS 3 Zrotation Xrotation Yrotation
        JOINT CC_Base_Spine02
        { OFFSET 0 16 0
          CHANNELS 3 Zrotation Xrotation Yrotation
          JOINT CC_Base_NeckTwist01
          { OFFSET 0 10 6
            CHANNELS 3 Zrotation Xrotation Yrotation
            JOINT CC_Base_Head
            { OFFSET 0 3 8
              CHANNELS 3 Zrotation Xrotation Yrotation
              End Site { OFFSET 0 1 12 } } }
          JOINT CC_Base_L_Breast
          { OFFSET 8 15 10
            CHANNELS 3 Zrotation Xrotation Yrotation
            End Site { OFFSET 0 2 4 } }
          JOINT CC_Base_R_Breast
          { OFFSET -8 15 10
            CHANNELS 3 Zrotation Xrotation Yrotation
            End Site { OFFSET 0 2 4 } }
          JOINT CC_Base_L_Clavicle
          { OFFSET 3 10 0
            CHANNELS 3 Zrotation Xrotation Yrotation
            JOINT CC_Base_L_Upperarm
            { OFFSET 15 0 0
              CHANNELS 3 Zrotation Xrotation Yrotation
              JOINT CC_Base_L_Forearm
              { OFFSET 28 0 0
                CHANNELS 3 Zrotation Xrotation Yrotation
                JOINT CC_Base_L_Hand
                { OFFSET 25 0 0
                  CHANNELS 3 Zrotation Xrotation Yrotation
                  End Site { OFFSET 8 0 0 } } } } }
          JOINT CC_Base_R_Clavicle
          { OFFSET -3 10 0
            CHANNELS 3 Zrotation Xrotation Yrotation
            JOINT CC_Base_R_Upperarm
            { OFFSET -15 0 0
              CHANNELS 3 Zrotation Xrotation Yrotation
              JOINT CC_Base_R_Forearm
              { OFFSET -28 0 0
                CHANNELS 3 Zrotation Xrotation Yrotation
                JOINT CC_Base_R_Hand
                { OFFSET -25 0 0
                  CHANNELS 3 Zrotation Xrotation Yrotation
                  End Site { OFFSET -8 0 0 } } } } }
        }
      }
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.0333333
)";

TEST(StructuralMapping, ACharacterCreatorRigsHeadIsTheJointNamedTheHead) {
    std::string text = kCcRig;
    const int channels = 6 + 3 * 25;
    for (int f = 0; f < 2; ++f) {
        for (int c = 0; c < channels; ++c) text += c ? " 0" : "0";
        text += "\n";
    }
    const Clip clip = ClipFromDocument(ParseBvh(text, "cc_rig.bvh"), "cc_rig", 0.01);
    const Skeleton& s = *clip.skeleton;
    ASSERT_EQ(s.num_channels(), channels);
    std::string why;
    const std::optional<BodyPartMap> map = MapByStructure(s, &why);
    ASSERT_TRUE(map) << why;
    EXPECT_EQ(s.name((*map)[BodyPart::kHead]), "CC_Base_Head")
        << (*map).match[static_cast<size_t>(BodyPart::kHead)].how;
    EXPECT_EQ(s.name((*map)[BodyPart::kLeftFoot]), "CC_Base_L_Foot");
    EXPECT_EQ(s.name((*map)[BodyPart::kRightFoot]), "CC_Base_R_Foot");
    // Its head stands above its shoulders.
    const JointPositions fk = ComputeJointPositions(clip);
    EXPECT_GT(fk.Height(0, (*map)[BodyPart::kHead]), fk.Height(0, s.Find("CC_Base_L_Upperarm")));
    EXPECT_GE(map->head_top, 0);
}

}  // namespace
}  // namespace mocapnav::mocap
