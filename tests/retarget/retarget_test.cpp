// Retargeting real clips (a CMU walk, the ACCAD prone crawl) onto skeletons in every tool
// convention of the fixtures: planted feet stay where the source's are (scaled), no knee bends
// backwards, the arms and spine point where the source's do whatever the rest pose (T or A),
// a Z-up rig moves as its Y-up twin, and a skeleton onto itself reproduces the motion.

#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "core/convention.h"
#include "core/error.h"
#include "mocap/clip_library.h"
#include "mocap/forward_kinematics.h"
#include "mocap/humanoid_fixtures.h"
#include "retarget/retarget_check.h"
#include "retarget/retargeter.h"
#include "support/test_data.h"

namespace mocapnav::retarget {
namespace {
namespace fs = std::filesystem;
using testing::HumanoidConvention;
using testing::HumanoidConventions;

mocap::Clip CmuWalk() { return mocap::LoadClipAnywhere(testing::SharedCmuDir() / "02_01.bvh", 0); }

HumanoidSkeleton Fixture(const HumanoidConvention& c) {
    const fs::path f = testing::ScratchDir("retarget_" + c.name) / (c.name + ".bvh");
    std::ofstream(f) << testing::HumanoidBvh(c);
    return LoadHumanoidSkeleton(f);
}

// The largest distance of a joint between two clips of one skeleton (scene metres), and where.
double LargestJointDistance(const mocap::Clip& a, const mocap::Clip& b, std::string* where) {
    const mocap::JointPositions pa = mocap::ComputeJointPositions(a);
    const mocap::JointPositions pb = mocap::ComputeJointPositions(b);
    double worst = 0;
    for (int f = 0; f < pa.num_frames(); ++f) {
        for (int j = 0; j < pa.num_joints(); ++j) {
            const double d = (pa.At(f, j) - pb.At(f, j)).norm();
            if (d <= worst) continue;
            worst = d;
            *where = fmt::format("{} in frame {}", a.skeleton->name(j), f);
        }
    }
    return worst;
}

double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 / M_PI;
}

// The largest angle between a target bone and its source bone over the clip: upper arms and
// forearms (matched joint for joint; the legs are the IK's), or with `spine` the line from
// pelvis to chest (its joints differ in number, so it bends a little otherwise).
double WorstBoneAngle(const Retargeter& r, const HumanoidSkeleton& src, const mocap::Clip& a,
                      const mocap::Clip& b, bool spine = false) {
    const auto axes = [](int up) {
        return up == 2 ? Eigen::Matrix3d::Identity() : core::SceneFromYUp();
    };
    const BodyChains cs = FindBodyChains(*src.skeleton, src.parts, axes(src.up_axis), "source");
    const BodyChains ct =
        FindBodyChains(*r.target().skeleton, r.target().parts, axes(r.target().up_axis), "target");
    std::vector<std::pair<std::array<int, 2>, std::array<int, 2>>> bones;
    for (size_t side = 0; side < 2 && !spine; ++side) {
        bones.push_back({{cs.arm[side].shoulder, cs.arm[side].elbow},
                         {ct.arm[side].shoulder, ct.arm[side].elbow}});
        bones.push_back(
            {{cs.arm[side].elbow, cs.arm[side].wrist}, {ct.arm[side].elbow, ct.arm[side].wrist}});
    }
    if (spine) {
        bones.push_back({{src.parts[mocap::BodyPart::kPelvis], src.parts[mocap::BodyPart::kSpine]},
                         {r.target().parts[mocap::BodyPart::kPelvis],
                          r.target().parts[mocap::BodyPart::kSpine]}});
    }
    const mocap::JointPositions pa = mocap::ComputeJointPositions(a);
    const mocap::JointPositions pb = mocap::ComputeJointPositions(b);
    double worst = 0;
    for (int f = 0; f < pa.num_frames(); ++f) {
        for (const auto& [s, t] : bones) {
            worst = std::max(
                worst, AngleDeg(pa.At(f, s[1]) - pa.At(f, s[0]), pb.At(f, t[1]) - pb.At(f, t[0])));
        }
    }
    return worst;
}

TEST(Retarget, OntoItsOwnSkeletonTheMotionIsUnchanged) {
    MOCAPNAV_NEED_SHARED_DATA();
    const mocap::Clip walk = CmuWalk();
    const HumanoidSkeleton s = SkeletonOfClip(walk, "02_01");
    const Retargeter r(s, s);
    EXPECT_DOUBLE_EQ(r.scale(), 1.0);
    const mocap::Clip out = r.Retarget(walk);
    std::string worst_at;
    EXPECT_LT(LargestJointDistance(walk, out, &worst_at), 1e-4)  // the leg IK's soft last 0.3%
        << worst_at;
}

TEST(Retarget, EveryConventionKeepsThePlantedFeetTheKneesAndTheBoneDirections) {
    MOCAPNAV_NEED_SHARED_DATA();
    const mocap::Clip walk = CmuWalk();
    const HumanoidSkeleton src = SkeletonOfClip(walk, "02_01");
    for (const HumanoidConvention& c : HumanoidConventions()) {
        SCOPED_TRACE(c.name);
        const HumanoidSkeleton target = Fixture(c);
        const Retargeter r(src, target);
        const mocap::Clip out = r.Retarget(walk);
        ASSERT_EQ(out.num_frames(), walk.num_frames());
        EXPECT_EQ(out.unit_to_m, c.unit_to_m);
        EXPECT_EQ(out.up_axis, c.z_up ? 2 : 1);
        const RetargetCheck check = CheckRetarget(r, src, walk, out);
        EXPECT_GT(check.contact_frames, walk.num_frames() / 2);
        EXPECT_LT(check.foot_error_contact_m, 0.02);
        EXPECT_EQ(check.flipped_knee_frames, 0);
        EXPECT_LT(WorstBoneAngle(r, src, walk, out), 1.0);
        EXPECT_LT(WorstBoneAngle(r, src, walk, out, true), 5.0);
    }
}

TEST(Retarget, AZUpRigMovesAsItsYUpTwin) {
    MOCAPNAV_NEED_SHARED_DATA();
    const mocap::Clip walk = CmuWalk();
    const HumanoidSkeleton src = SkeletonOfClip(walk, "02_01");
    HumanoidConvention z;
    for (const HumanoidConvention& c : HumanoidConventions())
        if (c.z_up) z = c;
    ASSERT_TRUE(z.z_up);
    HumanoidConvention y = z;
    y.z_up = false;
    y.name += "-as-y-up";
    const mocap::Clip a = Retargeter(src, Fixture(z)).Retarget(walk);
    const mocap::Clip b = Retargeter(src, Fixture(y)).Retarget(walk);
    std::string worst_at;
    EXPECT_LT(LargestJointDistance(a, b, &worst_at), 1e-6) << worst_at;
}

TEST(Retarget, TheProneCrawlKeepsItsKneesAndLimbsOnAnotherRig) {
    MOCAPNAV_NEED_SHARED_DATA();
    const fs::path crawl =
        testing::SharedCmuDir().parent_path() / "accad" / "accad_female1_a11_crawl_forward.bvh";
    if (!fs::exists(crawl)) GTEST_SKIP() << "no ACCAD crawl at " << crawl;
    const mocap::Clip clip = mocap::LoadClipAnywhere(crawl, 0);
    const HumanoidSkeleton src = SkeletonOfClip(clip, "crawl");
    const Retargeter r(src, Fixture(HumanoidConventions().front()));  // Mixamo
    const mocap::Clip out = r.Retarget(clip);
    const RetargetCheck check = CheckRetarget(r, src, clip, out);
    EXPECT_LT(check.foot_error_contact_m, 0.02);
    EXPECT_EQ(check.flipped_knee_frames, 0);
    EXPECT_LT(WorstBoneAngle(r, src, clip, out), 1.0);
}

TEST(Retarget, ASkeletonThatDoesNotStandUprightIsRefusedNamingTheFile) {
    // The Xsens fixture read with its Z axis taken as Y: it lies on its back.
    HumanoidConvention c;
    for (const HumanoidConvention& k : HumanoidConventions())
        if (k.z_up) c = k;
    const fs::path f = testing::ScratchDir("retarget_lying") / "lying.bvh";
    // Swap the X and Y offsets of every joint: the body then stands along +X.
    HumanoidConvention lying = c;
    lying.z_up = false;
    std::string upright = testing::HumanoidBvh(lying);
    std::string rotated;
    std::istringstream in(upright);
    for (std::string line; std::getline(in, line);) {
        const size_t at = line.find("OFFSET ");
        if (at != std::string::npos) {
            double x, y, z;
            std::istringstream(line.substr(at + 7)) >> x >> y >> z;
            line = line.substr(0, at) + fmt::format("OFFSET {} {} {}", y, x, z);
        }
        rotated += line + "\n";
    }
    std::ofstream(f) << rotated;
    try {
        LoadHumanoidSkeleton(f);
        FAIL() << "a skeleton lying along X was accepted";
    } catch (const core::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("lying.bvh"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("must stand along +Y or +Z"), std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace mocapnav::retarget
