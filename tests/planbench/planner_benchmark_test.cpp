// The planner benchmark on the paper's jump scene: the paper's planner finds the jump every
// time, the plain 2-D PRM never passes the wall, the runs repeat for the same seeds, and the
// log has OMPL's structure for several planners and runs.

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "planbench/planner_benchmark.h"
#include "report/reproduction_report.h"
#include "scenario/pipeline.h"
#include "support/test_data.h"

namespace mocapnav::planbench {
namespace {

using planner::PlannerKind;

const scenario::SharedResources& Shared() {
    static const std::unique_ptr<scenario::SharedResources> shared = [] {
        scenario::DataOptions data;
        data.mocap = testing::SharedCmuDir().string();
        return scenario::BuildSharedResources(data, motiondb::DatabaseConfig{});
    }();
    return *shared;
}

const std::filesystem::path kScene =
    std::filesystem::path(MOCAPNAV_SOURCE_DIR) / "scenes" / "walk-jump-walk.yaml";

BenchOptions Options() {
    BenchOptions o;
    o.planners = {PlannerKind::kChainmailPrm, PlannerKind::kPrm2d, PlannerKind::kRrtConnect,
                  PlannerKind::kRrtStar};
    o.runs = 3;
    o.first_seed = 5;
    return o;
}

class PlannerBenchmark : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        if (!std::filesystem::exists(testing::SharedCmuDir() / "MANIFEST.tsv")) {
            if (testing::DataRequired()) FAIL() << "shared CMU data missing";
            GTEST_SKIP() << "CMU clips not found";
        }
    }
};

TEST_F(PlannerBenchmark, ThePapersPlannerJumpsWhereThe2dPrmCannotPass) {
    const scene::Scene scene = scene::LoadScene(kScene);
    const SceneBenchmark b = BenchmarkScene(Shared(), scene, kScene, Options());
    ASSERT_EQ(b.runs.size(), 12u);
    std::map<std::string, int> solved, matching;
    for (const PlannerRun& r : b.runs) {
        solved[r.planner] += r.solved;
        matching[r.planner] += r.matches_expected;
        EXPECT_GE(r.seed, 5u);
        EXPECT_LE(r.seed, 7u);
        EXPECT_GT(r.collision_checks, 0) << r.planner;
        if (r.solved) {
            EXPECT_GT(r.length_m, 7.9) << r.planner;  // start and goal are 8 m apart
            EXPECT_GE(r.clearance_m, 0.0);
        }
    }
    EXPECT_EQ(matching["chainmail-prm"], 3);
    // The files: every run in runs.csv, the figures the page shows exist.
    const std::filesystem::path dir = testing::ScratchDir("bench_planners");
    WriteBenchmark({b}, Options(), "test data", dir);
    std::ifstream csv(dir / "runs.csv");
    int rows = 0;
    for (std::string row; std::getline(csv, row);) ++rows;
    EXPECT_EQ(rows, 13);
    std::ifstream page(dir / "index.html");
    const std::string html((std::istreambuf_iterator<char>(page)),
                           std::istreambuf_iterator<char>());
    const auto files = report::ReferencedFiles(html);
    EXPECT_GE(files.size(), 4u);
    for (const std::string& f : files) EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
    EXPECT_EQ(solved["prm2d"], 0);  // the wall spans the room
    EXPECT_EQ(solved["rrtconnect"], 3);
    for (const PlannerRun& r : b.runs) {
        if (r.planner == "chainmail-prm") {
            EXPECT_GT(r.chainmail_repairs, 0);
        }
    }
}

TEST_F(PlannerBenchmark, RunsRepeatForTheSameSeeds) {
    const scene::Scene scene = scene::LoadScene(kScene);
    BenchOptions o = Options();
    o.planners = {PlannerKind::kChainmailPrm, PlannerKind::kRrtConnect, PlannerKind::kRrt,
                  PlannerKind::kRrtStar};
    o.runs = 2;
    const SceneBenchmark a = BenchmarkScene(Shared(), scene, kScene, o);
    const SceneBenchmark b = BenchmarkScene(Shared(), scene, kScene, o);
    ASSERT_EQ(a.runs.size(), b.runs.size());
    for (size_t i = 0; i < a.runs.size(); ++i) {
        EXPECT_EQ(a.runs[i].length_m, b.runs[i].length_m) << a.runs[i].planner;
        EXPECT_EQ(a.runs[i].labels, b.runs[i].labels) << a.runs[i].planner;
        EXPECT_EQ(a.runs[i].collision_checks, b.runs[i].collision_checks) << a.runs[i].planner;
    }
    // Different seeds give different roadmaps.
    EXPECT_NE(a.runs[0].collision_checks, a.runs[1].collision_checks);
}

// What ompl_benchmark_statistics.py reads: per planner its name, the common and per-run
// property declarations (name then type), the run count, one line of "; "-separated values a
// run, and a closing dot.
TEST_F(PlannerBenchmark, LogHasOmplsStructureForEveryPlannerAndRun) {
    const scene::Scene scene = scene::LoadScene(kScene);
    const BenchOptions o = Options();
    const SceneBenchmark b = BenchmarkScene(Shared(), scene, kScene, o);
    std::istringstream in(OmplLog(b, o, "test CPU"));
    std::string line;
    auto next = [&] {
        EXPECT_TRUE(std::getline(in, line));
        return line;
    };
    EXPECT_EQ(next().rfind("OMPL version ", 0), 0u);
    EXPECT_EQ(next(), "Experiment walk-jump-walk");
    while (next().find(" runs per planner") == std::string::npos && in) {
    }
    EXPECT_EQ(line, "3 runs per planner");
    next();  // seconds spent
    EXPECT_EQ(next(), "1 enum type");
    EXPECT_EQ(next().rfind("status|", 0), 0u);
    EXPECT_EQ(next(), "4 planners");
    for (const char* name : {"chainmail-prm", "prm2d", "rrtconnect", "rrtstar"}) {
        EXPECT_EQ(next(), std::string("geometric_") + name);
        EXPECT_EQ(next(), "0 common properties");
        const int props = std::stoi(next());
        ASSERT_GT(props, 10);
        for (int i = 0; i < props; ++i) {
            const std::string decl = next();
            const std::string type = decl.substr(decl.rfind(' ') + 1);
            EXPECT_TRUE(type == "REAL" || type == "INTEGER" || type == "BOOLEAN" ||
                        type == "ENUM" || type == "STRING")
                << decl;
        }
        EXPECT_EQ(next(), "3 runs");
        for (int r = 0; r < 3; ++r) {
            const std::string values = next();
            size_t count = 0;
            for (size_t p = values.find("; "); p != std::string::npos; p = values.find("; ", p + 2))
                ++count;
            EXPECT_EQ(count, static_cast<size_t>(props)) << values;
        }
        EXPECT_EQ(next(), ".");
    }
}

}  // namespace
}  // namespace mocapnav::planbench
