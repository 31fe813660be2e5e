// mocapnav clip retarget and `run --skeleton`: the motion on a skeleton of another tool, its
// checks printed; a skeleton that cannot be retargeted onto fails before anything is planned,
// naming the file.

#include <fstream>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/cli_runner.h"
#include "core/build_info.h"
#include "core/error.h"
#include "mocap/humanoid_fixtures.h"
#include "support/test_data.h"

namespace mocapnav::testing {
namespace {
namespace fs = std::filesystem;

TEST(RetargetCli, AClipOntoAMixamoRigPrintsItsChecks) {
    MOCAPNAV_NEED_SHARED_DATA();
    const fs::path dir = ScratchDir("cli_retarget");
    std::ofstream(dir / "mixamo.bvh") << HumanoidBvh(HumanoidConventions().front());
    const CliResult r = RunCli({"clip", "retarget", (SharedCmuDir() / "02_01.bvh").string(),
                                "--skeleton", "mixamo.bvh", "-o", "walk_mixamo.bvh", "--json"},
                               dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
    EXPECT_LT(j["foot_error_contact_m"].get<double>(), 0.02);
    EXPECT_EQ(j["flipped_knee_frames"], 0);
    const CliResult info = RunCli({"clip", "info", "walk_mixamo.bvh", "--json"}, dir);
    ASSERT_EQ(info.exit_code, 0) << info.output;
    const auto ij = nlohmann::json::parse(info.output.substr(info.output.find('{')));
    EXPECT_EQ(ij["frames"], j["frames"]);
}

TEST(RetargetCli, RunWithASkeletonThatIsNoHumanoidFailsNamingIt) {
    MOCAPNAV_NEED_SHARED_DATA();
    const fs::path dir = ScratchDir("cli_retarget_bad");
    std::ofstream(dir / "chain.bvh") << "HIERARCHY\nROOT a\n{\n\tOFFSET 0 0 0\n\tCHANNELS 6 "
                                        "Xposition Yposition Zposition Zrotation Xrotation "
                                        "Yrotation\n\tEnd Site\n\t{\n\t\tOFFSET 0 1 0\n\t}\n}\n"
                                        "MOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0 0 0 0\n";
    const CliResult r =
        RunCli({"run", (core::SourceDir() / "scenes" / "walk-jump-walk.yaml").string(),
                "--no-render", "-o", "out", "--skeleton", "chain.bvh"},
               dir);
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("chain.bvh"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out" / "plan.json")) << "planned before checking the skeleton";
}

}  // namespace
}  // namespace mocapnav::testing
