// mocapnav db ...: end to end through the binary.

#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "app/cli_runner.h"
#include "core/atomic_file.h"
#include "support/test_data.h"

namespace mocapnav::testing {
namespace {

TEST(DbCli, BuildThenClassifyAClipAndAHeightsCsv) {
    MOCAPNAV_NEED_SHARED_DATA();
    const auto dir = ScratchDir("cli_db");
    const CliResult built = RunCli({"db", "build", "-o", "db.bin", "--figures", "figs"}, dir);
    ASSERT_EQ(built.exit_code, 0) << built.output;
    EXPECT_NE(built.output.find("explained variance per component"), std::string::npos);
    EXPECT_NE(built.output.find("CMU Graphics Lab"), std::string::npos);  // says which data it used
    for (const char* f : {"fig07_database.png", "fig12_query.png", "fig13_reconstruction.png"}) {
        EXPECT_GT(PngSize(dir / "figs" / f).first, 0) << f;
    }
    const CliResult clip = RunCli(
        {"db", "classify", "db.bin", (SharedCmuDir() / "16_02.bvh").string(), "--json"}, dir);
    ASSERT_EQ(clip.exit_code, 0) << clip.output;
    EXPECT_EQ(nlohmann::json::parse(clip.output)["label"], "jump");

    ASSERT_EQ(RunCli({"clip", "heights", (SharedCmuDir() / "07_05.bvh").string(), "--raw", "-o",
                      "walk.csv"},
                     dir)
                  .exit_code,
              0);
    const CliResult csv = RunCli({"db", "classify", "db.bin", "walk.csv", "--json"}, dir);
    ASSERT_EQ(csv.exit_code, 0) << csv.output;
    EXPECT_EQ(nlohmann::json::parse(csv.output)["label"], "walk");
}

TEST(DbCli, CorruptDatabaseIsAnErrorNamingTheFile) {
    const auto dir = ScratchDir("cli_db_bad");
    core::WriteFileAtomic(dir / "db.bin", "MNAVMDB");
    std::ofstream(dir / "h.csv")
        << "sample,t_norm,feet_m,knees_m,pelvis_m,spine_m,head_m\n0,0,1,1,1,1,1\n1,1,1,1,1,1,1\n";
    const CliResult r = RunCli({"db", "classify", "db.bin", "h.csv"}, dir);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("db.bin"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace mocapnav::testing
