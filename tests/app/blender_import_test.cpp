// motion.bvh as most users open it: imported into Blender headlessly (tests/blender/
// blender_bvh.py), the character's and one retargeted onto a Mixamo rig and onto a Z-up Xsens
// rig. Blender must see every joint as a bone, every frame, and put each joint where our own
// forward kinematics does (within 1 mm); its re-export must read back with the same joints
// and frames. Skipped without Blender unless MOCAPNAV_REQUIRE_BLENDER=1 (as in ci/test).

#include <cstdlib>
#include <fstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/cli_runner.h"
#include "core/build_info.h"
#include "core/error.h"
#include "mocap/bvh.h"
#include "mocap/clip.h"
#include "mocap/forward_kinematics.h"
#include "mocap/humanoid_fixtures.h"
#include "support/test_data.h"

namespace mocapnav::testing {
namespace {
namespace fs = std::filesystem;

bool BlenderInstalled() { return std::system("command -v blender >/dev/null 2>&1") == 0; }

HumanoidConvention Convention(const std::string& name) {
    for (const HumanoidConvention& c : HumanoidConventions())
        if (c.name == name) return c;
    throw core::InternalError("no convention " + name);
}

class BlenderImport : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        if (!BlenderInstalled()) return;
        dir_ = new fs::path(ScratchDir("blender_import"));
        const fs::path scene = core::SourceDir() / "scenes" / "walk-jump-walk.yaml";
        for (const char* rig : {"mixamo", "xsens-mvn-z-up"})
            std::ofstream(*dir_ / (std::string(rig) + ".bvh")) << HumanoidBvh(Convention(rig));
        for (const std::string out : {"character", "mixamo", "xsens-mvn-z-up"}) {
            std::vector<std::string> args = {"run", scene.string(), "--no-render", "-o", out};
            if (out != "character") args.insert(args.end(), {"--skeleton", out + ".bvh"});
            const CliResult r = RunCli(args, *dir_);
            ASSERT_EQ(r.exit_code, 0) << r.output;
        }
    }
    void SetUp() override {
        if (BlenderInstalled()) return;
        const char* required = std::getenv("MOCAPNAV_REQUIRE_BLENDER");
        if (required && std::string(required) == "1") FAIL() << "blender is not installed";
        GTEST_SKIP() << "blender is not installed (apt-get install blender)";
    }

    void ImportAndCheck(const std::string& run) {
        const fs::path d = *dir_ / run;
        const nlohmann::json motion = nlohmann::json::parse(std::ifstream(d / "motion.json"));
        const double unit = motion["bvh_unit_to_m"].get<double>();
        const std::string up = motion["bvh_up_axis"].get<std::string>();
        const std::string cmd = fmt::format(
            "blender -b --factory-startup --python '{}' -- '{}' {} {} '{}' '{}' > '{}' 2>&1",
            (core::SourceDir() / "tests" / "blender" / "blender_bvh.py").string(),
            (d / "motion.bvh").string(), unit, up, (d / "blender.json").string(),
            (d / "blender_export.bvh").string(), (d / "blender.log").string());
        ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
        const nlohmann::json b = nlohmann::json::parse(std::ifstream(d / "blender.json"));

        mocap::Clip clip = mocap::ClipFromDocument(mocap::ReadBvhFile(d / "motion.bvh"), run, unit);
        clip.up_axis = up == "z" ? 2 : 1;
        const mocap::Skeleton& s = *clip.skeleton;
        EXPECT_EQ(b["bones"].get<int>(), s.num_real_joints());
        ASSERT_EQ(static_cast<int>(b["heads"].size()), clip.num_frames());
        const mocap::JointPositions fk = mocap::ComputeJointPositions(clip);
        double worst = 0;
        std::string worst_at;
        for (int f = 0; f < clip.num_frames(); ++f) {
            const auto& heads = b["heads"][static_cast<size_t>(f)];
            for (int j = 0; j < s.num_joints(); ++j) {
                if (s.is_end_site(j)) continue;
                ASSERT_TRUE(heads.contains(s.name(j))) << s.name(j);
                const auto& h = heads[s.name(j)];
                const Eigen::Vector3d p(h[0].get<double>(), h[1].get<double>(), h[2].get<double>());
                const double e = (p - fk.At(f, j)).norm();
                if (e > worst) {
                    worst = e;
                    worst_at = fmt::format("{} in frame {}", s.name(j), f);
                }
            }
        }
        EXPECT_LT(worst, 1e-3) << "largest difference at " << worst_at;
        // Blender's own export reads back with the same joints and frames.
        const mocap::BvhDocument back = mocap::ReadBvhFile(d / "blender_export.bvh");
        const mocap::Skeleton bs = mocap::Skeleton::FromRaw(back.root);
        EXPECT_EQ(bs.num_real_joints(), s.num_real_joints());
        EXPECT_EQ(back.num_frames, clip.num_frames());
    }

    static fs::path* dir_;
};
fs::path* BlenderImport::dir_ = nullptr;

TEST_F(BlenderImport, TheCharactersMotionMatchesOurForwardKinematics) {
    ImportAndCheck("character");
}

TEST_F(BlenderImport, AMotionRetargetedOntoAMixamoRigMatchesOurForwardKinematics) {
    ImportAndCheck("mixamo");
}

TEST_F(BlenderImport, AMotionRetargetedOntoAZUpRigMatchesOurForwardKinematics) {
    ImportAndCheck("xsens-mvn-z-up");
}

}  // namespace
}  // namespace mocapnav::testing
