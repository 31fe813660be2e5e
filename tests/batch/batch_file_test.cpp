// Batch files: strict parsing with file:line errors, and sharding that partitions a batch.

#include <fstream>
#include <set>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "batch/batch_file.h"
#include "core/error.h"
#include "support/test_data.h"

namespace mocapnav::batch {
namespace {

namespace fs = std::filesystem;

fs::path Batch(const std::string& name, const std::string& text) {
    const fs::path dir = testing::ScratchDir(name);
    std::ofstream(dir / "a.yaml") << "name: a\n";
    std::ofstream(dir / "b.yaml") << "name: b\n";
    std::ofstream(dir / "batch.yaml") << text;
    return dir / "batch.yaml";
}

std::string ErrorOf(const fs::path& file) {
    try {
        LoadBatch(file);
    } catch (const core::InputError& e) {
        return e.what();
    }
    return "";
}

TEST(BatchFile, ReadsScenariosWithRenderDefaultsAndOverrides) {
    const auto b = LoadBatch(
        Batch("batch_ok",
              "name: t\nrender: {size: [64, 36], spp: 2, strobe: 3}\nscenarios:\n"
              "  - scene: a.yaml\n  - {scene: b.yaml, name: second, seed: 9, render: {spp: 5}}\n"));
    EXPECT_EQ(b.name, "t");
    ASSERT_EQ(b.scenarios.size(), 2u);
    EXPECT_EQ(b.scenarios[0].name, "a");
    EXPECT_FALSE(b.scenarios[0].seed.has_value());
    EXPECT_EQ(*b.scenarios[0].render.spp, 2);
    EXPECT_EQ(b.scenarios[1].name, "second");
    EXPECT_EQ(*b.scenarios[1].seed, 9);
    EXPECT_EQ(*b.scenarios[1].render.spp, 5);
    EXPECT_EQ((*b.scenarios[1].render.size)[0], 64);
    EXPECT_EQ(b.scenarios[1].render.strobe, 3);
}

TEST(BatchFile, BadInputNamesTheFileLineAndKey) {
    EXPECT_NE(ErrorOf(Batch("batch_unknown", "scenarios:\n  - scene: a.yaml\n    sede: 3\n"))
                  .find("batch.yaml:3:5: scenarios[0].sede"),
              std::string::npos);
    EXPECT_NE(ErrorOf(Batch("batch_unknown2", "scenarios:\n  - scene: a.yaml\n    sede: 3\n"))
                  .find("sede"),
              std::string::npos);
    EXPECT_NE(ErrorOf(Batch("batch_missing", "scenarios:\n  - scene: nowhere.yaml\n"))
                  .find("nowhere.yaml"),
              std::string::npos);
    EXPECT_NE(ErrorOf(Batch("batch_dup", "scenarios:\n  - scene: a.yaml\n  - scene: a.yaml\n"))
                  .find("two scenarios"),
              std::string::npos);
    EXPECT_NE(ErrorOf(Batch("batch_spp", "render: {spp: 0}\nscenarios:\n  - scene: a.yaml\n"))
                  .find("render.spp"),
              std::string::npos);
    EXPECT_NE(ErrorOf(Batch("batch_empty", "scenarios: []\n")).find("no scenario"),
              std::string::npos);
    const std::string overlay = ErrorOf(Batch(
        "batch_overlay", "render: {overlays: [timeline, clock]}\nscenarios:\n  - scene: a.yaml\n"));
    EXPECT_NE(overlay.find("batch.yaml:1:"), std::string::npos) << overlay;
    EXPECT_NE(overlay.find("clock"), std::string::npos) << overlay;
}

// A seed of 1e300 was cast to long unchecked (undefined behaviour); sizes were truncated.
TEST(BatchFile, NumbersThatAreNotWholeOrInRangeAreRefusedWithTheRange) {
    const std::string seed =
        ErrorOf(Batch("batch_seed_huge", "scenarios:\n  - {scene: a.yaml, seed: 1e300}\n"));
    EXPECT_NE(seed.find("batch.yaml:2:"), std::string::npos) << seed;
    EXPECT_NE(seed.find("scenarios[0].seed: '1e300' is not a whole number of 0 or more"),
              std::string::npos)
        << seed;
    const std::string size = ErrorOf(Batch(
        "batch_size_fraction", "render: {size: [640.5, 360]}\nscenarios:\n  - scene: a.yaml\n"));
    EXPECT_NE(size.find("render.size[0]: '640.5' is not a whole number from 8 to 8192"),
              std::string::npos)
        << size;
    EXPECT_NE(
        ErrorOf(Batch("batch_strobe", "render: {strobe: -1}\nscenarios:\n  - scene: a.yaml\n"))
            .find("render.strobe"),
        std::string::npos);
    const auto b = LoadBatch(
        Batch("batch_seed_big", "scenarios:\n  - {scene: a.yaml, seed: 9007199254740993}\n"));
    EXPECT_EQ(b.scenarios[0].seed, 9007199254740993L) << "read from its digits, not a double";
}

TEST(BatchFile, DenoiseForAllOrPerScenarioButNotWithVariance) {
    const auto b = LoadBatch(Batch("batch_denoise",
                                   "render: {denoise: true}\nscenarios:\n  - scene: a.yaml\n"
                                   "  - {scene: b.yaml, render: {denoise: false}}\n"));
    EXPECT_TRUE(b.scenarios[0].render.denoise);
    EXPECT_FALSE(b.scenarios[1].render.denoise);
    const std::string e =
        ErrorOf(Batch("batch_denoise_variance",
                      "render: {variance: true, denoise: true}\nscenarios:\n  - scene: a.yaml\n"));
    EXPECT_NE(e.find("denoise"), std::string::npos) << e;
    EXPECT_NE(e.find("variance"), std::string::npos) << e;
}

TEST(BatchFile, BodyAndCutawayForAllOrPerScenarioAndCheckedByName) {
    const auto b = LoadBatch(Batch("batch_body",
                                   "render: {body: capsules, cutaway: on}\nscenarios:\n  - scene: "
                                   "a.yaml\n  - {scene: b.yaml, render: {body: skinned}}\n"));
    EXPECT_EQ(b.scenarios[0].render.body, "capsules");
    EXPECT_EQ(b.scenarios[0].render.cutaway, "on");
    EXPECT_EQ(b.scenarios[1].render.body, "skinned");
    for (const char* bad : {"render: {body: robot}", "render: {cutaway: sometimes}"}) {
        const std::string e = ErrorOf(
            Batch("batch_body_bad", std::string(bad) + "\nscenarios:\n  - scene: a.yaml\n"));
        EXPECT_NE(e.find("batch.yaml:1"), std::string::npos) << e;
        EXPECT_NE(e.find("expected"), std::string::npos) << e;
    }
}

TEST(BatchFile, OverlaysForAllOrPerScenario) {
    const auto b = LoadBatch(Batch("batch_overlays",
                                   "render: {overlays: [timeline, name]}\nscenarios:\n  - scene: "
                                   "a.yaml\n  - {scene: b.yaml, render: {overlays: [none]}}\n"));
    EXPECT_EQ(b.scenarios[0].render.overlays, (std::vector<std::string>{"timeline", "name"}));
    EXPECT_EQ(b.scenarios[1].render.overlays, (std::vector<std::string>{"none"}));
}

TEST(BatchFile, ASkeletonForAllOrPerScenarioRelativeToTheFile) {
    const fs::path file = Batch("batch_skeleton",
                                "skeleton: rig.bvh\nscenarios:\n  - scene: a.yaml\n"
                                "  - {scene: b.yaml, skeleton: other.bvh}\n");
    std::ofstream(file.parent_path() / "rig.bvh") << "x";
    std::ofstream(file.parent_path() / "other.bvh") << "x";
    const auto b = LoadBatch(file);
    EXPECT_EQ(b.scenarios[0].skeleton, file.parent_path() / "rig.bvh");
    EXPECT_EQ(b.scenarios[1].skeleton, file.parent_path() / "other.bvh");
    const std::string e = ErrorOf(
        Batch("batch_skeleton_missing", "scenarios:\n  - {scene: a.yaml, skeleton: gone.bvh}\n"));
    EXPECT_NE(e.find("batch.yaml:2"), std::string::npos) << e;
    EXPECT_NE(e.find("skeleton file not found"), std::string::npos) << e;
}

TEST(BatchFile, ShardsPartitionTheBatch) {
    std::vector<ScenarioSpec> all(7);
    for (size_t i = 0; i < all.size(); ++i) all[i].name = fmt::format("s{}", i);
    for (int n = 1; n <= 8; ++n) {
        std::multiset<std::string> seen;
        for (int i = 1; i <= n; ++i) {
            const auto part = Shard(all, i, n);
            EXPECT_LE(part.size(),
                      (all.size() + static_cast<size_t>(n) - 1) / static_cast<size_t>(n));
            for (const ScenarioSpec* s : part) seen.insert(s->name);
        }
        EXPECT_EQ(seen.size(), all.size());
        EXPECT_EQ(std::set<std::string>(seen.begin(), seen.end()).size(), all.size())
            << "each exactly once";
    }
    int i = 0, n = 0;
    ParseShard("2/3", i, n);
    EXPECT_EQ(i, 2);
    EXPECT_EQ(n, 3);
    for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0"})
        EXPECT_THROW(ParseShard(bad, i, n), core::InputError) << bad;
}

}  // namespace
}  // namespace mocapnav::batch
