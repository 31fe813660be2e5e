// mocapnav batch and mocapnav report, end to end through the binary, on tiny scenes.

#include <signal.h>

#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/cli_runner.h"
#include "core/atomic_file.h"
#include "core/build_info.h"
#include "report/reproduction_report.h"
#include "support/test_data.h"

namespace mocapnav::testing {
namespace {
namespace fs = std::filesystem;

constexpr const char* kOpenScene = R"(name: open-walk
description: "A short walk across an empty room"
floor: {min: [-2.5, -1.5], max: [2.5, 1.5]}
start: {x: -1.8, y: 0, heading_deg: 0}
goal: {x: 1.8, y: 0, heading_deg: 0}
obstacles: []
seed: 3
planner: {milestones: 60}
expected: {behaviours: [walk]}
)";

constexpr const char* kWallScene = R"(name: low-wall
description: "A low wall across a short room: jumped"
floor: {min: [-2.5, -1.5], max: [2.5, 1.5]}
start: {x: -2.0, y: 0, heading_deg: 0}
goal: {x: 2.0, y: 0, heading_deg: 0}
obstacles:
  - box: {center: [0, 0, 0.125], size: [0.2, 3.0, 0.25]}
seed: 1
planner: {milestones: 80}
expected: {behaviours: [walk, jump, walk]}
)";

void Write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// A batch folder with two tiny scenes (and optionally a broken third) rendered small.
fs::path MakeBatch(const std::string& name, bool broken = false, const std::string& render = "") {
    const fs::path dir = ScratchDir(name);
    Write(dir / "open-walk.yaml", kOpenScene);
    Write(dir / "low-wall.yaml", kWallScene);
    std::string batch = "name: tiny\nrender: {size: [64, 36], spp: 1, strobe: 3, video: true" +
                        render +
                        "}\nscenarios:\n  - scene: open-walk.yaml\n  - scene: low-wall.yaml\n";
    if (broken) {
        Write(dir / "broken.yaml", std::string(kOpenScene) + "colour: blue\n");
        batch += "  - scene: broken.yaml\n";
    }
    Write(dir / "tiny.yaml", batch);
    return dir;
}

nlohmann::json Metrics(const fs::path& dir) {
    return nlohmann::json::parse(core::ReadFile(dir / "metrics.json"));
}

// metrics.csv without the columns that are timings (or depend on them).
std::string CsvWithoutTimings(const fs::path& csv) {
    std::istringstream in(core::ReadFile(csv));
    std::string header, out;
    std::getline(in, header);
    std::vector<std::string> names;
    std::stringstream h(header);
    for (std::string c; std::getline(h, c, ',');) names.push_back(c);
    for (std::string line; std::getline(in, line);) {
        // The data column is quoted and last: split it off first.
        const size_t quote = line.find(",\"");
        std::stringstream row(line.substr(0, quote));
        size_t k = 0;
        for (std::string cell; std::getline(row, cell, ','); ++k) {
            const std::string& n = names[k];
            const bool timing =
                n.size() > 2 && (n.substr(n.size() - 2) == "_s" || n == "mrays_per_s");
            if (!timing) out += cell + ",";
        }
        out += line.substr(quote) + "\n";
    }
    return out;
}

TEST(BatchCli, TwoTinyScenesEndToEnd) {
    MOCAPNAV_NEED_SHARED_DATA();
    const fs::path dir = MakeBatch("batch_tiny");
    const CliResult r = RunCli({"batch", "tiny.yaml", "-o", "out", "--jobs", "2"}, dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* name : {"open-walk", "low-wall"}) {
        const fs::path s = dir / "out" / name;
        for (const char* f : {"plan.json", "path.csv", "roadmap.vtp", "path.vtp", "motion.bvh",
                              "motion.json", "synthesis.json", "video.mp4", "strobe.png",
                              "fig_top_view.png", "fig_box_heights.png", "fig_segments_pca.png",
                              "metrics.json", "ompl_benchmark.log"}) {
            EXPECT_TRUE(fs::exists(s / f)) << s / f;
        }
        const auto m = Metrics(s);
        EXPECT_EQ(m["status"], "ok");
        EXPECT_EQ(m["labels"], m["expected_labels"]) << name;
        EXPECT_EQ(m["counts"]["frames"].get<long>(),
                  std::distance(fs::directory_iterator(s / "frames"), fs::directory_iterator()));
        for (const char* stage : {"roadmap", "query", "smoothing", "segmentation", "classification",
                                  "synthesis", "render", "encode"}) {
            EXPECT_TRUE(m["stages_s"].contains(stage)) << stage;
        }
        EXPECT_GT(m["stages_s"]["render"].get<double>(), 0);
        for (const char* key : {"cpu", "git_revision", "build_type"})
            EXPECT_FALSE(m["machine"][key].get<std::string>().empty()) << key;
        EXPECT_EQ(m["seed"], std::string(name) == "open-walk" ? 3 : 1);
        // The planning log reads as OMPL's benchmark format.
        const std::string log = core::ReadFile(s / "ompl_benchmark.log");
        EXPECT_EQ(log.rfind("OMPL version 1.5", 0), 0u);
        EXPECT_NE(log.find("1 planners\ngeometric_chainmail-prm\n"), std::string::npos);
        EXPECT_NE(log.find("graph states INTEGER"), std::string::npos);
        EXPECT_EQ(log.substr(log.size() - 3), "\n.\n");
    }
    for (const char* f : {"index.html", "report.md", "metrics.csv"})
        EXPECT_TRUE(fs::exists(dir / "out" / f));
    // The HTML refers only to files that exist.
    const std::string html = core::ReadFile(dir / "out" / "index.html");
    const auto links = report::ReferencedFiles(html);
    for (const std::string& link : links) EXPECT_TRUE(fs::exists(dir / "out" / link)) << link;
    EXPECT_GE(links.size(), 2u * 8u);  // video, strobe, 3 figures and file links per scenario
    EXPECT_NE(html.find("<video"), std::string::npos);
}

TEST(BatchCli, ABrokenSceneIsReportedAndTheOthersFinish) {
    MOCAPNAV_NEED_SHARED_DATA();
    const fs::path dir = MakeBatch("batch_broken", true);
    const CliResult r = RunCli({"batch", "tiny.yaml", "-o", "out", "--no-render"}, dir);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_EQ(Metrics(dir / "out" / "open-walk")["status"], "ok");
    EXPECT_EQ(Metrics(dir / "out" / "low-wall")["status"], "ok");
    const auto broken = Metrics(dir / "out" / "broken");
    EXPECT_EQ(broken["status"], "failed");
    EXPECT_NE(broken["error"].get<std::string>().find("broken.yaml:10"), std::string::npos)
        << broken["error"];
    EXPECT_NE(broken["error"].get<std::string>().find("colour"), std::string::npos);
    const std::string repro = broken["repro"].get<std::string>();
    EXPECT_NE(repro.find("--only broken"), std::string::npos);
    EXPECT_NE(r.output.find(repro), std::string::npos) << "the repro command is printed";
    // Running that command reproduces the failure alone.
    const CliResult again =
        RunCli({"batch", "tiny.yaml", "-o", "out", "--no-render", "--only", "broken"}, dir);
    EXPECT_EQ(again.exit_code, 1);
    EXPECT_NE(again.output.find("colour"), std::string::npos) << again.output;
    const std::string md = core::ReadFile(dir / "out" / "report.md");
    EXPECT_NE(md.find("| broken | failed |"), std::string::npos) << md;
}

TEST(BatchCli, ARerunSkipsWhatIsUpToDateAndRedoesWhatChanged) {
    MOCAPNAV_NEED_SHARED_DATA();
    const fs::path dir = MakeBatch("batch_rerun");
    ASSERT_EQ(RunCli({"batch", "tiny.yaml", "-o", "out", "--no-render"}, dir).exit_code, 0);
    const auto stamp = [&](const char* s) {
        return Metrics(dir / "out" / s)["finished_utc"].get<std::string>() +
               Metrics(dir / "out" / s)["inputs_fingerprint"].get<std::string>();
    };
    const auto t_open = fs::last_write_time(dir / "out" / "open-walk" / "metrics.json");
    const auto t_wall = fs::last_write_time(dir / "out" / "low-wall" / "metrics.json");
    CliResult r = RunCli({"batch", "tiny.yaml", "-o", "out", "--no-render"}, dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("open-walk          up to date"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("low-wall           up to date"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("database and character 0.0 s"), std::string::npos)
        << "nothing rebuilt: " << r.output;
    EXPECT_EQ(fs::last_write_time(dir / "out" / "open-walk" / "metrics.json"), t_open);
    // Change one scene: exactly that scenario reruns.
    const std::string before = stamp("open-walk");
    Write(dir / "low-wall.yaml", std::string(kWallScene) + "# a comment changes the file\n");
    r = RunCli({"batch", "tiny.yaml", "-o", "out", "--no-render"}, dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("open-walk          up to date"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("low-wall           up to date"), std::string::npos) << r.output;
    EXPECT_EQ(fs::last_write_time(dir / "out" / "open-walk" / "metrics.json"), t_open);
    EXPECT_NE(fs::last_write_time(dir / "out" / "low-wall" / "metrics.json"), t_wall);
    EXPECT_EQ(stamp("open-walk"), before);
    // Other settings (rendering now) make both out of date.
    r = RunCli({"batch", "tiny.yaml", "-o", "out"}, dir);
    EXPECT_EQ(r.output.find("up to date"), std::string::npos) << r.output;
    // So does the other renderer from the command line, over the file's.
    r = RunCli({"batch", "tiny.yaml", "-o", "out", "--render-mode", "full"}, dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output.find("up to date"), std::string::npos) << r.output;
    EXPECT_EQ(Metrics(dir / "out" / "open-walk")["render"]["render_mode"], "full");
}

TEST(BatchCli, ShardsCoverTheBatchOnceAndMergeIntoTheSameReport) {
    MOCAPNAV_NEED_SHARED_DATA();
    const fs::path dir = MakeBatch("batch_shards");
    ASSERT_EQ(RunCli({"batch", "tiny.yaml", "-o", "whole", "--no-render"}, dir).exit_code, 0);
    ASSERT_EQ(
        RunCli({"batch", "tiny.yaml", "-o", "s1", "--no-render", "--shard", "1/2"}, dir).exit_code,
        0);
    ASSERT_EQ(
        RunCli({"batch", "tiny.yaml", "-o", "s2", "--no-render", "--shard", "2/2"}, dir).exit_code,
        0);
    std::multiset<std::string> seen;
    for (const char* s : {"s1", "s2"}) {
        for (const auto& e : fs::directory_iterator(dir / s))
            if (e.is_directory()) seen.insert(e.path().filename().string());
    }
    EXPECT_EQ(seen, (std::multiset<std::string>{"low-wall", "open-walk"}));
    const CliResult merged = RunCli({"report", "s1", "s2", "-o", "merged"}, dir);
    ASSERT_EQ(merged.exit_code, 0) << merged.output;
    EXPECT_EQ(CsvWithoutTimings(dir / "merged" / "metrics.csv"),
              CsvWithoutTimings(dir / "whole" / "metrics.csv"));
    const std::string html = core::ReadFile(dir / "merged" / "index.html");
    EXPECT_NE(html.find("../s1/open-walk/fig_top_view.png"), std::string::npos);
    EXPECT_NE(html.find("../s2/low-wall/fig_top_view.png"), std::string::npos);
    EXPECT_EQ(RunCli({"batch", "tiny.yaml", "-o", "x", "--shard", "3/2"}, dir).exit_code, 2);
    EXPECT_EQ(RunCli({"batch", "tiny.yaml", "-o", "x", "--only", "nope"}, dir).exit_code, 2);
}

TEST(BatchCli, CtrlCLeavesNothingHalfWritten) {
    MOCAPNAV_NEED_SHARED_DATA();
    const fs::path dir = MakeBatch("batch_interrupt", false, ", frames: true");
    // Larger frames so the render is still running when the signal comes.
    Write(
        dir / "slow.yaml",
        "name: slow\nrender: {size: [320, 180], spp: 2}\nscenarios:\n  - scene: open-walk.yaml\n");
    const fs::path frames = dir / "out" / "open-walk" / "frames";
    const SignalledRun r = RunCliUntil(
        {"batch", (dir / "slow.yaml").string(), "-o", (dir / "out").string()},
        [&](int) {
            return fs::exists(frames) &&
                   std::distance(fs::directory_iterator(frames), fs::directory_iterator()) >= 5;
        },
        SIGINT);
    ASSERT_TRUE(r.exited);
    EXPECT_EQ(r.exit_code, 130);
    EXPECT_LT(r.seconds_after_signal, 1.0) << "its workers stopped too";
    for (const auto& e : fs::recursive_directory_iterator(dir / "out"))
        EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
    EXPECT_FALSE(fs::exists(dir / "out" / "open-walk" / "metrics.json")) << "not taken for done";
    EXPECT_FALSE(fs::exists(dir / "out" / "open-walk" / "video.mp4"));
    // A rerun finishes it.
    EXPECT_EQ(RunCli({"batch", "slow.yaml", "-o", "out"}, dir).exit_code, 0);
    EXPECT_EQ(Metrics(dir / "out" / "open-walk")["status"], "ok");
}

TEST(BatchCli, ReportOpensInHeadlessChromiumWithoutConsoleErrors) {
    MOCAPNAV_NEED_SHARED_DATA();
    if (RunCli({"--help"}).exit_code != 0 || !ChromiumInstalled()) {
        if (BrowserRequired())
            FAIL() << "chromium is not installed (ci/install-deps with MOCAPNAV_WITH_BROWSER=1)";
        GTEST_SKIP() << "chromium not installed";
    }
    const fs::path dir = MakeBatch("batch_browser");
    ASSERT_EQ(RunCli({"batch", "tiny.yaml", "-o", "out"}, dir).exit_code, 0);
    const auto open = OpenInChromium;
    const auto console_errors = ConsoleErrors;
    // The check can fail: the report with one picture's file missing logs a console error.
    std::string html = core::ReadFile(dir / "out" / "index.html");
    const size_t strobe = html.find("strobe.png");
    ASSERT_NE(strobe, std::string::npos);
    Write(dir / "out" / "broken.html", html.replace(strobe, 10, "missing.png"));
    const std::string broken =
        console_errors(open(dir / "out" / "broken.html", dir / "broken.png"));
    EXPECT_NE(broken.find("cannot load"), std::string::npos) << broken;
    const fs::path shot = core::SourceDir() / "renders" / "report_screenshot_test.png";
    fs::create_directories(shot.parent_path());
    const std::string log = open(dir / "out" / "index.html", shot);
    EXPECT_EQ(console_errors(log), "") << log;
    EXPECT_GT(PngSize(shot).first, 0) << log;
}

}  // namespace
}  // namespace mocapnav::testing
