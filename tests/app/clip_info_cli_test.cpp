// mocapnav clip info on humanoid files of other tools' conventions: it always describes a
// well-formed file (the mapping table, or what could not be mapped and why), a rest pose of
// one frame included; --joint-map overrides entries with file:line errors.

#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/cli_runner.h"
#include "mocap/humanoid_fixtures.h"
#include "support/test_data.h"

namespace mocapnav::testing {
namespace {
namespace fs = std::filesystem;

HumanoidConvention Mixamo() { return HumanoidConventions().front(); }

// The same file with only its first frame.
std::string OneFrame(std::string bvh) {
    bvh.replace(bvh.find("Frames: 2"), 9, "Frames: 1");
    return bvh.substr(0, bvh.rfind('\n', bvh.size() - 2) + 1);
}

TEST(ClipInfoCli, AMixamoFileShowsItsMappingAndItsUnitFromTheSkeleton) {
    const fs::path dir = ScratchDir("cli_info_mixamo");
    std::ofstream(dir / "mixamo.bvh") << HumanoidBvh(Mixamo());
    CliResult r = RunCli({"clip", "info", "mixamo.bvh"}, dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("mapping       structure"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("left_knee   mixamorig:LeftLeg"), std::string::npos) << r.output;
    r = RunCli({"clip", "info", "mixamo.bvh", "--json"}, dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
    EXPECT_EQ(j["mapping"].size(), 11u);
    EXPECT_EQ(j["unit_to_m"], 0.01);
    EXPECT_EQ(j["unit_source"], "guessed from the leg length in the rest pose");
    EXPECT_GT(j["rest_stature_m"].get<double>(), 1.5);
}

TEST(ClipInfoCli, AOneFrameRestPoseIsAClip) {
    const fs::path dir = ScratchDir("cli_info_rest");
    std::ofstream(dir / "rest.bvh") << OneFrame(HumanoidBvh(Mixamo()));
    const CliResult r = RunCli({"clip", "info", "rest.bvh", "--json"}, dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
    EXPECT_EQ(j["frames"], 1);
    EXPECT_EQ(j["mapping"].size(), 11u);
}

TEST(ClipInfoCli, AnUnmappableSkeletonIsDescribedAndOtherCommandsRefuseIt) {
    const fs::path dir = ScratchDir("cli_info_snake");
    std::ofstream(dir / "snake.bvh")
        << "HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition "
           "Zrotation Xrotation Yrotation\n JOINT b\n {\n  OFFSET 0 0 10\n  CHANNELS 3 Zrotation "
           "Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 0 10\n  }\n }\n}\nMOTION\nFrames: "
           "2\nFrame Time: 0.033\n0 0 0 0 0 0 0 0 0\n0 0 1 0 0 0 0 0 0\n";
    CliResult r = RunCli({"clip", "info", "snake.bvh", "--unit-to-m", "0.01"}, dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("joints        2"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("mapping       none: no joint where the legs and the spine part"),
              std::string::npos)
        << r.output;
    r = RunCli({"clip", "heights", "snake.bvh", "--unit-to-m", "0.01"}, dir);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("snake.bvh"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("no joint where the legs and the spine part"), std::string::npos)
        << r.output;
}

TEST(ClipInfoCli, AJointMapOverridesAndNamesItsMistakes) {
    const fs::path dir = ScratchDir("cli_info_jointmap");
    std::ofstream(dir / "mixamo.bvh") << HumanoidBvh(Mixamo());
    std::ofstream(dir / "map.yaml") << "left_toe: mixamorig:LeftFoot\n";
    CliResult r = RunCli({"clip", "info", "mixamo.bvh", "--joint-map", "map.yaml", "--json"}, dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
    bool overridden = false;
    for (const auto& m : j["mapping"])
        if (m["part"] == "left_toe")
            overridden = m["joint"] == "mixamorig:LeftFoot" &&
                         m["how"].get<std::string>().find("joint map") != std::string::npos;
    EXPECT_TRUE(overridden) << j.dump(1);
    std::ofstream(dir / "bad.yaml") << "left_toe: mixamorig:LeftFoot\nleft_tail: Tail\n";
    r = RunCli({"clip", "info", "mixamo.bvh", "--joint-map", "bad.yaml"}, dir);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("bad.yaml:2:1"), std::string::npos) << r.output;
    std::ofstream(dir / "nojoint.yaml") << "head: Skull\n";
    r = RunCli({"clip", "info", "mixamo.bvh", "--joint-map", "nojoint.yaml"}, dir);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("no joint named 'Skull'"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace mocapnav::testing
