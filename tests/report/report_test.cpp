// The report of a batch: small batches inline every scenario, large ones (generated
// families) summarise by family and give each scenario a page; scenarios of a batch that no
// folder holds are reported as missing.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "report/batch_summary.h"
#include "report/figure.h"
#include "report/reproduction_report.h"
#include "support/test_data.h"

namespace mocapnav::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string Read(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// A scenario record as a batch writes it, in its own folder under `root`.
ScenarioRecord Record(const fs::path& root, const std::string& name, int index, const json& labels,
                      const json& expected, const std::string& status = "ok",
                      const std::string& expected_status = "") {
    ScenarioRecord r;
    r.dir = root / name;
    fs::create_directories(r.dir);
    r.metrics = {
        {"format", "mocapnav-scenario-metrics/1"},
        {"name", name},
        {"scene", name},
        {"status", status},
        {"expected_status", expected_status},
        {"batch_index", index},
        {"labels", labels},
        {"expected_labels", expected},
        {"matches_paper",
         labels == expected && status == (expected_status.empty() ? "ok" : expected_status)},
        {"wall_s", 1.0 + 0.01 * index}};
    std::ofstream(r.dir / "metrics.json") << r.metrics.dump();
    return r;
}

// 12 walls (all jump), 12 beams (two found walk instead of bend), 6 refused as expected.
std::vector<ScenarioRecord> GeneratedBatch(const fs::path& root) {
    std::vector<ScenarioRecord> v;
    const json jump = {"walk", "jump", "walk"}, bend = {"walk", "bend", "walk"};
    int i = 0;
    for (int k = 0; k < 12; ++k, ++i)
        v.push_back(Record(root, fmt::format("walls-{:04d}", k), i, jump, jump));
    for (int k = 0; k < 12; ++k, ++i)
        v.push_back(Record(root, fmt::format("beams-{:04d}", k), i,
                           k == 3 || k == 7 ? json{"walk"} : bend, bend));
    for (int k = 0; k < 6; ++k, ++i)
        v.push_back(Record(root, fmt::format("refused-{:04d}", k), i, json::array(), json::array(),
                           "no_connection", "no_connection"));
    return v;
}

TEST(Report, LargeBatchIsSummarisedByFamilyWithAPagePerScenario) {
    const fs::path root = testing::ScratchDir("report_large");
    const auto scenarios = GeneratedBatch(root);
    WriteReport(scenarios, root);
    const std::string index = Read(root / "index.html");
    // Counts by family, matching share: beams 10 of 12, walls and refused all.
    EXPECT_NE(index.find("<td>beams</td><td class=n>12</td><td class=n>10</td>"),
              std::string::npos);
    EXPECT_NE(index.find("<td>walls</td><td class=n>12</td><td class=n>12</td>"),
              std::string::npos);
    EXPECT_NE(index.find("<td>refused</td><td class=n>6</td><td class=n>6</td>"),
              std::string::npos);
    EXPECT_NE(index.find("2 scenarios not as expected"), std::string::npos);
    EXPECT_NE(index.find("href=\"scenarios/beams-0003.html\""), std::string::npos);
    EXPECT_NE(index.find("table class=sortable"), std::string::npos);
    // No scenario's section on the index; each on its own page, linking back.
    for (const auto& s : scenarios) {
        const std::string name = s.metrics.value("name", "");
        EXPECT_EQ(index.find(fmt::format("<h2 id=\"{}\"", name)), std::string::npos) << name;
        const std::string page = Read(root / "scenarios" / (name + ".html"));
        EXPECT_NE(page.find(fmt::format("<h2 id=\"{}\"", name)), std::string::npos) << name;
        for (const std::string& f : ReferencedFiles(page))
            EXPECT_TRUE(fs::exists(root / "scenarios" / f)) << name << ": " << f;
    }
    for (const std::string& f : ReferencedFiles(index)) EXPECT_TRUE(fs::exists(root / f)) << f;
    const std::string md = Read(root / "report.md");
    EXPECT_NE(md.find("| beams | 12 | 10 | 83.3% |"), std::string::npos) << md;
}

// The report of a large batch reads each scenario's metrics.json when it comes to it, so
// FindScenarios keeps only what orders and names them; the report is the same either way.
TEST(Report, BriefRecordsGiveTheSameReportAsFullOnes) {
    const fs::path root = testing::ScratchDir("report_brief");
    auto full = GeneratedBatch(root);
    full[5].metrics["quality"] = {{"root_deviation_max_m", 0.02}, {"penetrating_frames", 3}};
    std::ofstream(full[5].dir / "metrics.json") << full[5].metrics.dump();
    WriteReport(full, root);
    const std::string index = Read(root / "index.html"), md = Read(root / "report.md"),
                      csv = Read(root / "metrics.csv");
    const std::string page = Read(root / "scenarios" / "walls-0005.html");
    const auto brief = FindScenarios({root});
    ASSERT_EQ(brief.size(), full.size());
    for (const auto& r : brief) {
        EXPECT_TRUE(r.brief);
        EXPECT_FALSE(r.metrics.contains("labels")) << r.metrics.dump();
        // Enough to tell a refusal the scene expects (`mocapnav report --batch` does).
        EXPECT_EQ(r.metrics.value("expected_status", "?"),
                  WithAllMetrics(r).metrics.value("expected_status", "!"));
    }
    EXPECT_EQ(brief.back().metrics.value("expected_status", ""), "no_connection");
    EXPECT_EQ(WithAllMetrics(brief[5]).metrics, full[5].metrics);
    fs::remove_all(root / "scenarios");
    WriteReport(brief, root);
    EXPECT_EQ(Read(root / "index.html"), index);
    EXPECT_EQ(Read(root / "report.md"), md);
    EXPECT_NE(md.find("| walls-0005 | 0.020 | 3 |"), std::string::npos) << md;
    EXPECT_EQ(Read(root / "metrics.csv"), csv);
    EXPECT_EQ(MetricsCsv(brief), csv);
    EXPECT_EQ(Read(root / "scenarios" / "walls-0005.html"), page);
}

TEST(Report, FamilyIsTheNameWithoutItsNumber) {
    EXPECT_EQ(FamilyOf("walls-0012"), "walls");
    EXPECT_EQ(FamilyOf("walk-crawl-walk"), "walk-crawl-walk");
    EXPECT_EQ(FamilyOf("room-2b"), "room-2b");
    EXPECT_EQ(FamilyOf("scene-"), "scene-");
    EXPECT_EQ(FamilyOf("-12"), "-12");
}

TEST(Report, SmallBatchInlinesEveryScenario) {
    const fs::path root = testing::ScratchDir("report_small");
    const json jump = {"walk", "jump", "walk"};
    std::vector<ScenarioRecord> v = {Record(root, "walk-jump-walk", 0, jump, jump),
                                     Record(root, "walk-around", 1, {"walk"}, {"walk"})};
    WriteReport(v, root);
    const std::string index = Read(root / "index.html");
    EXPECT_NE(index.find("<h2 id=\"walk-jump-walk\""), std::string::npos);
    EXPECT_NE(index.find("href=\"#walk-around\""), std::string::npos);
    EXPECT_EQ(index.find("By family"), std::string::npos);  // one scene a family
    EXPECT_FALSE(fs::exists(root / "scenarios"));
}

// A batch whose figures were written as scripts (--figures script): a figure is shown once
// it is drawn and as new as its script, the section says how many are left, and a scenario
// that has only some of the figures (a refused one has no contact figure) is reported too.
TEST(Report, FiguresLeftAsScriptsAreShownOnceDrawn) {
    const fs::path root = testing::ScratchDir("report_figures");
    const json walk = {"walk"};
    ScenarioRecord drawn = Record(root, "drawn", 0, walk, walk);
    ScenarioRecord scripted = Record(root, "scripted", 1, walk, walk);
    for (ScenarioRecord* r : {&drawn, &scripted}) {
        r->metrics["outputs"] = {{"top_view", "fig_top_view.png"}, {"box_heights", 3}};
        std::ofstream(r->dir / "fig_top_view.gp") << "set terminal pngcairo\n";
    }
    // Drawn after its script was written.
    std::ofstream(drawn.dir / "fig_top_view.png") << "png";
    fs::last_write_time(
        drawn.dir / "fig_top_view.png",
        fs::last_write_time(drawn.dir / "fig_top_view.gp") + std::chrono::seconds(1));
    WriteReport({drawn, scripted}, root);
    const std::string index = Read(root / "index.html");
    const size_t at = index.find("<h2 id=\"scripted\"");
    ASSERT_NE(at, std::string::npos);
    EXPECT_NE(index.substr(0, at).find("drawn/fig_top_view.png"), std::string::npos);
    EXPECT_EQ(index.find("scripted/fig_top_view.png"), std::string::npos) << "not drawn yet";
    EXPECT_NE(index.find("1 figures are written as data and scripts", at), std::string::npos);
    EXPECT_EQ(UndrawnFigures(scripted.dir),
              std::vector<fs::path>{scripted.dir / "fig_top_view.png"});
    EXPECT_TRUE(UndrawnFigures(drawn.dir).empty());
}

// A crawl's supports are shown beside its quality: how often a knee and a forearm or hand are
// down, how fast they slide, how far they go under the floor.
TEST(Report, ACrawlShowsHowItsSupportsRestOnTheFloor) {
    const fs::path root = testing::ScratchDir("report_crawl");
    const json crawl = {"walk", "crawl", "walk"};
    std::vector<ScenarioRecord> v = {Record(root, "walk-crawl-walk", 0, crawl, crawl),
                                     Record(root, "walk-around", 1, {"walk"}, {"walk"})};
    v[0].metrics["crawl_support"] = json::array({{{"crawling_frames", 606},
                                                  {"knees_on_floor_frames", 508},
                                                  {"forearms_or_hands_on_floor_frames", 600},
                                                  {"knee_slide_mps", 0.0074},
                                                  {"forearm_or_hand_slide_mps", 0.0099},
                                                  {"knee_slide_max_mps", 0.0081},
                                                  {"forearm_or_hand_slide_max_mps", 0.0335},
                                                  {"arm_speed_max_mps", 14.5},
                                                  {"under_floor_max_m", 0.075},
                                                  {"under_floor_frames", 12}}});
    WriteReport(v, root);
    const std::string index = Read(root / "index.html");
    const size_t table = index.find("<th>crawl supports</th>");
    ASSERT_NE(table, std::string::npos);
    EXPECT_LT(index.find("<h2 id=\"walk-crawl-walk\""), table);
    EXPECT_GT(index.find("<h2 id=\"walk-around\""), table);  // in the crawl's section only
    for (const char* value : {"508 of 606 frames", "600 of 606 frames", "0.0074; 0.0081 m/s",
                              "0.0099; 0.0335 m/s", "14.5 m/s", "0.075 m, 12 frames over 1 cm"})
        EXPECT_NE(index.find(value, table), std::string::npos) << value;
    EXPECT_EQ(index.find("<th>crawl supports</th>", table + 1), std::string::npos);
}

TEST(Report, ScenariosNoFolderHoldsAreMissingInTheBatchOrder) {
    const fs::path root = testing::ScratchDir("report_missing");
    const json walk = {"walk"};
    std::vector<ScenarioRecord> v = {Record(root, "c", 2, walk, walk),
                                     Record(root, "a", 0, walk, walk)};
    AddMissingScenarios(v, {"a", "b", "c", "d"}, root);
    ASSERT_EQ(v.size(), 4u);
    EXPECT_EQ(v[0].metrics.value("name", ""), "a");
    EXPECT_EQ(v[1].metrics.value("name", ""), "b");
    EXPECT_EQ(v[1].metrics.value("status", ""), "missing");
    EXPECT_EQ(v[2].metrics.value("name", ""), "c");
    EXPECT_EQ(v[3].metrics.value("status", ""), "missing");
    EXPECT_FALSE(v[3].metrics.value("matches_paper", false));
    WriteReport(v, root);
    EXPECT_NE(Read(root / "metrics.csv").find("\nb,,missing,"), std::string::npos);
}

}  // namespace
}  // namespace mocapnav::report
