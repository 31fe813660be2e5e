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
