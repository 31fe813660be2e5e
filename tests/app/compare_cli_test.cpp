// mocapnav compare end to end: real renders and batch outputs against each other, with the
// verdicts a CI acts on (exit status 0, 1 or 2) and the files it publishes.

#include <fstream>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/cli_runner.h"
#include "app/wall_scene.h"
#include "core/atomic_file.h"
#include "core/build_info.h"
#include "render/embree_isa.h"
#include "support/test_data.h"

namespace mocapnav::testing {
namespace {
namespace fs = std::filesystem;

std::string Scene(const std::string& center, const std::string& color) {
    return WallScene(center, color);
}

nlohmann::json Json(const fs::path& p) { return ReadJson(p); }

// A batch of the wall scene, and renders of its motion in variants of the scene.
class CompareCli : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        if (SharedCmuDir().empty()) return;
        dir_ = new fs::path(ScratchDir("cli_compare"));
        const fs::path& d = *dir_;
        std::ofstream(d / "low-wall.yaml") << Scene("[0, 0, 0.125]", "");
        std::ofstream(d / "moved.yaml") << Scene("[0.1, 0, 0.125]", "");
        std::ofstream(d / "blue.yaml") << Scene("[0, 0, 0.125]", "[0.2, 0.35, 0.8]");
        std::ofstream(d / "tiny.yaml")
            << "name: tiny\nrender: {size: [64, 36], spp: 1, strobe: "
               "0, video: false}\nscenarios:\n  - scene: low-wall.yaml\n";
        ASSERT_EQ(RunCli({"batch", "tiny.yaml", "-o", "base"}, d).exit_code, 0);
        const auto render = [&](const char* scene, const char* out, const char* size,
                                std::vector<std::string> extra) {
            std::vector<std::string> args = {
                "render", scene,   "--motion", "base/low-wall/motion.bvh", "-o", out, "--size",
                size,     "--spp", "2"};
            args.insert(args.end(), extra.begin(), extra.end());
            const CliResult r = RunCli(args, d);
            ASSERT_EQ(r.exit_code, 0) << r.output;
        };
        render("low-wall.yaml", "r_auto", "96x54", {"--video"});
        render("low-wall.yaml", "r_sse", "96x54", {"--embree-isa", "sse4.2", "--video"});
        render("low-wall.yaml", "r_again", "96x54", {"--video"});
        render("moved.yaml", "r_moved", "96x54", {"--video"});
        render("blue.yaml", "r_blue", "96x54", {});
        render("low-wall.yaml", "r_small", "64x36", {});
    }
    static void TearDownTestSuite() { delete dir_; }
    void SetUp() override {
        MOCAPNAV_NEED_SHARED_DATA();
        ASSERT_NE(dir_, nullptr);
    }
    CliResult Compare(const std::string& a, const std::string& b, const std::string& out,
                      std::vector<std::string> extra = {}) {
        std::vector<std::string> args = {"compare", a, b, "-o", out};
        args.insert(args.end(), extra.begin(), extra.end());
        return RunCli(args, *dir_);
    }
    static fs::path* dir_;
};
fs::path* CompareCli::dir_ = nullptr;

TEST_F(CompareCli, IdenticalOutputsPassAndThePublishedFilesSaySo) {
    const CliResult r = Compare("base", "base", "same");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const auto j = Json(*dir_ / "same" / "compare.json");
    EXPECT_EQ(j["status"], "pass");
    ASSERT_EQ(j["scenarios"].size(), 1u);
    EXPECT_EQ(j["scenarios"][0]["name"], "low-wall");
    EXPECT_GT(j["scenarios"][0]["frames"].size(), 10u);
    for (const char* key :
         {"index", "status", "psnr_db", "ssim", "max_abs", "fail_fraction", "flip"})
        EXPECT_TRUE(j["scenarios"][0]["frames"][0].contains(key)) << key;
    const std::string junit = core::ReadFile(*dir_ / "same" / "junit.xml");
    EXPECT_NE(junit.find("failures=\"0\""), std::string::npos) << junit;
    EXPECT_NE(junit.find("<testcase classname=\"low-wall\" name=\"behaviours\">"),
              std::string::npos);
}

TEST_F(CompareCli, TheSameSceneUnderAnotherEmbreeIsaPasses) {
    const CliResult r = Compare("r_auto/frames", "r_sse/frames", "isa");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(Json(*dir_ / "isa" / "compare.json")["status"], "fail");
}

TEST_F(CompareCli, AMovedObstacleAndAChangedColourFail) {
    for (const char* variant : {"r_moved", "r_blue"}) {
        const CliResult r =
            Compare("r_auto/frames", std::string(variant) + "/frames", std::string("c_") + variant);
        EXPECT_EQ(r.exit_code, 1) << variant << "\n" << r.output;
        const auto j = Json(*dir_ / (std::string("c_") + variant) / "compare.json");
        EXPECT_EQ(j["status"], "fail") << variant;
        bool map = false;
        for (const auto& f : j["scenarios"][0]["frames"])
            map |=
                f.contains("difference_map") && fs::exists(*dir_ / (std::string("c_") + variant) /
                                                           f["difference_map"].get<std::string>());
        EXPECT_TRUE(map) << "a heat map of a failing frame is written";
    }
}

TEST_F(CompareCli, MissingFramesSizesAndCorruptFilesAreBadInput) {
    const fs::path& d = *dir_;
    fs::copy(d / "r_auto" / "frames", d / "missing", fs::copy_options::recursive);
    fs::remove(d / "missing" / "frame_00004.png");
    CliResult r = Compare("r_auto/frames", "missing", "c_missing");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("missing in the candidate: [frame_00004.png]"), std::string::npos)
        << r.output;
    r = Compare("r_auto/frames", "r_small/frames", "c_small");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("64x36"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("96x54"), std::string::npos) << r.output;
    fs::copy(d / "r_auto" / "frames", d / "corrupt", fs::copy_options::recursive);
    std::ofstream(d / "corrupt" / "frame_00003.png", std::ios::trunc) << "\x89PNG\r\n\x1a\n junk";
    r = Compare("r_auto/frames", "corrupt", "c_corrupt");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("corrupt/frame_00003.png"), std::string::npos) << r.output;
    r = Compare("r_auto/frames", "nowhere", "c_nowhere");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("nowhere"), std::string::npos) << r.output;
}

TEST_F(CompareCli, AChangedBehaviourSequenceFailsThoughThePixelsPass) {
    const fs::path& d = *dir_;
    fs::copy(d / "base", d / "relabelled", fs::copy_options::recursive);
    auto m = Json(d / "relabelled" / "low-wall" / "metrics.json");
    m["labels"] = {"walk", "bend", "walk"};
    core::WriteFileAtomic(d / "relabelled" / "low-wall" / "metrics.json", m.dump());
    const CliResult r = Compare("base", "relabelled", "c_relabelled");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    const auto j = Json(d / "c_relabelled" / "compare.json");
    for (const auto& c : j["scenarios"][0]["checks"]) {
        if (c["name"] == "behaviours") {
            EXPECT_EQ(c["status"], "fail");
        }
        if (c["name"] == "frames.ssim") {
            EXPECT_EQ(c["status"], "pass");
        }
    }
    EXPECT_NE(core::ReadFile(d / "c_relabelled" / "junit.xml").find("failures=\"1\""),
              std::string::npos);
}

TEST_F(CompareCli, ATwiceSlowerStageWarnsWithoutFailing) {
    const fs::path& d = *dir_;
    fs::copy(d / "base", d / "slow", fs::copy_options::recursive);
    auto m = Json(d / "slow" / "low-wall" / "metrics.json");
    m["stages_s"]["synthesis"] = 2 * m["stages_s"]["synthesis"].get<double>() + 1e-3;
    core::WriteFileAtomic(d / "slow" / "low-wall" / "metrics.json", m.dump());
    std::ofstream(d / "timing.yaml") << "defaults:\n  timing_floor_s: 0\n";
    const CliResult r = Compare("base", "slow", "c_slow", {"--tolerance", "timing.yaml"});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(Json(d / "c_slow" / "compare.json")["status"], "warn") << r.output;
    EXPECT_NE(r.output.find("timing.synthesis"), std::string::npos) << r.output;
}

TEST_F(CompareCli, TheTriagePageShowsFailuresFirstAndOpensInChromiumCleanly) {
    const fs::path& d = *dir_;
    for (const char* side : {"tri_a", "tri_b"}) {
        fs::create_directories(d / side);
        fs::copy(d / "r_auto", d / side / "a-passes", fs::copy_options::recursive);
        fs::copy(d / (std::string(side) == "tri_a" ? "r_auto" : "r_moved"), d / side / "z-fails",
                 fs::copy_options::recursive);
    }
    const CliResult r = Compare("tri_a", "tri_b", "c_tri");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    const std::string html = core::ReadFile(d / "c_tri" / "index.html");
    const size_t fails = html.find("data-name=\"z-fails\""),
                 passes = html.find("data-name=\"a-passes\"");
    ASSERT_NE(fails, std::string::npos);
    ASSERT_NE(passes, std::string::npos);
    EXPECT_LT(fails, passes) << "failures first";
    EXPECT_NE(html.find("mocapnav compare tri_a tri_b --accept"), std::string::npos);
    EXPECT_NE(html.find("<svg"), std::string::npos) << "a per-frame chart";
    EXPECT_NE(html.find("type=\"range\""), std::string::npos) << "a slider swap";
    // Every picture it shows is beside it.
    int images = 0;
    for (size_t at = 0; (at = html.find("<img src=\"", at)) != std::string::npos; ++images) {
        at += 10;
        const std::string src = html.substr(at, html.find('"', at) - at);
        EXPECT_TRUE(fs::exists(d / "c_tri" / src)) << src;
    }
    EXPECT_GT(images, 6);
    if (!ChromiumInstalled()) {
        if (BrowserRequired()) FAIL() << "chromium is not installed";
        GTEST_SKIP() << "chromium not installed";
    }
    const fs::path shot = core::SourceDir() / "renders" / "compare_screenshot_test.png";
    fs::create_directories(shot.parent_path());
    const std::string log = OpenInChromium(d / "c_tri" / "index.html", shot);
    EXPECT_EQ(ConsoleErrors(log), "") << log;
    EXPECT_GT(PngSize(shot).first, 0) << log;
    // The check can fail: a picture removed is a console error.
    fs::remove(
        d / "c_tri" /
        html.substr(html.find("<img src=\"") + 10,
                    html.find('"', html.find("<img src=\"") + 10) - html.find("<img src=\"") - 10));
    EXPECT_NE(ConsoleErrors(OpenInChromium(d / "c_tri" / "index.html", d / "broken.png"))
                  .find("cannot load"),
              std::string::npos);
}

TEST_F(CompareCli, AcceptMakesTheCandidateTheBaselineAndKeepsTheBaselinesShape) {
    const fs::path& d = *dir_;
    fs::copy(d / "r_auto", d / "acc", fs::copy_options::recursive);
    CliResult r = Compare("acc", "r_moved", "c_acc", {"--accept"});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("update"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("acc/frames/frame_00000.png"), std::string::npos) << r.output;
    r = Compare("acc", "r_moved", "c_acc2");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(Json(d / "c_acc2" / "compare.json")["status"], "pass");
    // A baseline kept without motion.bvh stays without one; its metrics follow.
    fs::copy(d / "base", d / "slim", fs::copy_options::recursive);
    fs::remove(d / "slim" / "low-wall" / "motion.bvh");
    fs::copy(d / "base", d / "cand", fs::copy_options::recursive);
    auto m = Json(d / "cand" / "low-wall" / "metrics.json");
    m["labels"] = {"walk", "bend", "walk"};
    core::WriteFileAtomic(d / "cand" / "low-wall" / "metrics.json", m.dump());
    r = Compare("slim", "cand", "c_slim", {"--accept"});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_FALSE(fs::exists(d / "slim" / "low-wall" / "motion.bvh"));
    EXPECT_EQ(Json(d / "slim" / "low-wall" / "metrics.json")["labels"], m["labels"]);
    // No baseline yet: the candidate is copied whole.
    r = Compare("fresh", "cand", "c_fresh", {"--accept"});
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(fs::exists(d / "fresh" / "low-wall" / "motion.bvh"));
    EXPECT_TRUE(fs::exists(d / "fresh" / "low-wall" / "frames" / "frame_00000.png"));
    EXPECT_EQ(Compare("fresh", "cand", "c_fresh2").exit_code, 0);
}

TEST_F(CompareCli, VideosCompareFrameByFrame) {
    const fs::path& d = *dir_;
    // The same render encoded twice passes. (Across ISAs the frames are compared above: H.264
    // at 96x54 turns AVX-512's 1/255 differences from SSE into another macroblock, 4.5% of a
    // frame's pixels.)
    CliResult r = Compare("r_auto/video.mp4", "r_again/video.mp4", "v_isa");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const auto j = Json(d / "v_isa" / "compare.json");
    EXPECT_GT(j["scenarios"][0]["frames"].size(), 10u);
    r = Compare("r_auto/video.mp4", "r_moved/video.mp4", "v_moved");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    // A scenario folder without frame files compares its videos.
    fs::create_directories(d / "vid_a");
    fs::create_directories(d / "vid_b");
    fs::copy_file(d / "r_auto" / "video.mp4", d / "vid_a" / "video.mp4");
    fs::copy_file(d / "r_moved" / "video.mp4", d / "vid_b" / "video.mp4");
    r = Compare("vid_a", "vid_b", "v_folders");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_GT(Json(d / "v_folders" / "compare.json")["scenarios"][0]["frames"].size(), 10u);
    // A shorter video is bad input that says how many frames are missing.
    const std::string cut = "ffmpeg -v error -y -i '" + (d / "r_auto" / "video.mp4").string() +
                            "' -frames:v 7 -c copy '" + (d / "short.mp4").string() + "'";
    ASSERT_EQ(std::system(cut.c_str()), 0);
    r = Compare("r_auto/video.mp4", "short.mp4", "v_short");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("the candidate 7"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("missing in the candidate"), std::string::npos) << r.output;
    // A file that is not a video names itself.
    std::ofstream(d / "junk.mp4") << "not a video";
    r = Compare("r_auto/video.mp4", "junk.mp4", "v_junk");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("junk.mp4"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace mocapnav::testing
