// mocapnav run (with rendering) and mocapnav render, through the binary.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/cli_runner.h"
#include "core/atomic_file.h"
#include "core/build_info.h"
#include "render/embree_isa.h"
#include "support/test_data.h"

namespace mocapnav::testing {
namespace {
namespace fs = std::filesystem;

std::string Scene(const char* name) {
    return (core::SourceDir() / "scenes" / (std::string(name) + ".yaml")).string();
}

long CountFiles(const fs::path& dir) {
    return fs::exists(dir) ? std::distance(fs::directory_iterator(dir), fs::directory_iterator())
                           : 0;
}

TEST(RenderCli, RunRendersFramesVideoAndStrobeThenRenderRedrawsThem) {
    MOCAPNAV_NEED_SHARED_DATA();
    const fs::path dir = ScratchDir("cli_render");
    const CliResult run = RunCli({"run", Scene("walk-jump-walk"), "-o", "out", "--size", "96x54",
                                  "--spp", "1", "--strobe", "4"},
                                 dir);
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const auto motion = nlohmann::json::parse(core::ReadFile(dir / "out" / "motion.json"));
    const long frames = motion["frames"].get<long>();
    EXPECT_EQ(CountFiles(dir / "out" / "frames"), frames);
    EXPECT_EQ(PngSize(dir / "out" / "frames" / "frame_00000.png"), std::make_pair(96, 54));
    EXPECT_EQ(PngSize(dir / "out" / "strobe.png"), std::make_pair(96, 54));
    ASSERT_TRUE(fs::exists(dir / "out" / "video.mp4"));
    // The same video as WebM for browsers, and a looping preview well under 2 MB.
    ASSERT_TRUE(fs::exists(dir / "out" / "video.webm"));
    ASSERT_TRUE(fs::exists(dir / "out" / "preview.webp"));
    EXPECT_LT(fs::file_size(dir / "out" / "preview.webp"), 2u << 20);

    // Redraw part of it from the files, from above, with the boxes and the roadmap.
    const CliResult r =
        RunCli({"render", Scene("walk-jump-walk"), "--motion", "out/motion.bvh", "-o", "again",
                "--camera", "top", "--size", "64x36", "--spp", "1", "--frames", "10:19", "--video",
                "--show-boxes", "--show-roadmap", "--embree-isa", "sse4.2"},
               dir);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(CountFiles(dir / "again" / "frames"), 10);
    EXPECT_TRUE(fs::exists(dir / "again" / "frames" / "frame_00019.png"));
    EXPECT_FALSE(fs::exists(dir / "again" / "strobe.png"));
    const auto report = nlohmann::json::parse(core::ReadFile(dir / "again" / "render.json"));
    EXPECT_EQ(report["frames"], 10);
    EXPECT_GT(report["mrays_per_s"].get<double>(), 0);
    EXPECT_EQ(report["embree_isa"], "sse4.2");
}

TEST(RenderCli, AnEmbreeIsaTheCpuLacksIsAClearError) {
    MOCAPNAV_NEED_SHARED_DATA();
    const fs::path dir = ScratchDir("cli_render_isa");
    CliResult r = RunCli({"run", Scene("walk-around"), "-o", "run", "--embree-isa", "mmx"}, dir);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_FALSE(fs::exists(dir / "run")) << "refused before anything was planned or written";
    EXPECT_NE(r.output.find("--embree-isa mmx: expected sse4.2, avx, avx2, avx512 or auto"),
              std::string::npos)
        << r.output;
    for (render::EmbreeIsa isa : {render::EmbreeIsa::kAvx2, render::EmbreeIsa::kAvx512}) {
        if (render::CpuSupports(isa)) continue;
        r = RunCli({"batch", (core::SourceDir() / "scenes" / "paper.yaml").string(), "--embree-isa",
                    render::IsaName(isa), "-o", "out"},
                   dir);
        EXPECT_EQ(r.exit_code, 2) << r.output;
        EXPECT_NE(r.output.find("this CPU cannot run Embree's"), std::string::npos) << r.output;
        EXPECT_FALSE(fs::exists(dir / "out")) << "refused before anything was written";
    }
}

TEST(RenderCli, BadSettingsAndMissingInputsAreClearErrors) {
    MOCAPNAV_NEED_SHARED_DATA();
    const fs::path dir = ScratchDir("cli_render_errors");
    // A motion with no motion.json beside it has no known unit.
    fs::copy_file(testing::SharedCmuDir() / "02_01.bvh", dir / "walk.bvh");
    CliResult r = RunCli({"render", Scene("walk-around"), "--motion", "walk.bvh", "-o", "o"}, dir);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("walk.bvh"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("--unit-to-m"), std::string::npos) << r.output;
    // With the unit, an unknown camera is named.
    r = RunCli({"render", Scene("walk-around"), "--motion", "walk.bvh", "--unit-to-m", "0.056444",
                "-o", "o", "--camera", "dolly"},
               dir);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("--camera dolly"), std::string::npos) << r.output;
    r = RunCli({"render", Scene("walk-around"), "--motion", "walk.bvh", "--unit-to-m", "0.056444",
                "-o", "o", "--size", "65x36", "--video"},
               dir);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("even"), std::string::npos) << r.output;
    r = RunCli({"render", Scene("walk-around"), "--motion", "walk.bvh", "--unit-to-m", "0.056444",
                "-o", "o", "--frames", "9:3"},
               dir);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_FALSE(fs::exists(dir / "o" / "frames"));
    // Variance images are of undenoised frames: asking for both is refused before rendering.
    r = RunCli({"render", Scene("walk-around"), "--motion", "walk.bvh", "--unit-to-m", "0.056444",
                "-o", "o", "--variance", "--denoise"},
               dir);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("denois"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "o" / "frames"));
    // A clip from the data renders with the unit given (no path or labels needed).
    r = RunCli(
        {"render", Scene("walk-around"), "--motion", "walk.bvh", "--unit-to-m", "0.056444", "-o",
         "o", "--size", "48x32", "--spp", "1", "--frames", "0:2", "--color", "side", "--denoise"},
        dir);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(CountFiles(dir / "o" / "frames"), 3);
}

// A scene of many obstacles would need a static lighting cache bigger than is worth building:
// the render traces every ray instead, and says so. The paper's scene keeps its cache.
TEST(RenderCli, AnObstacleFieldTooBigToCacheIsRenderedInFullAndSaysWhy) {
    MOCAPNAV_NEED_SHARED_DATA();
    const fs::path dir = ScratchDir("cli_render_big");
    ASSERT_EQ(
        RunCli({"run", Scene("walk-jump-walk"), "-o", "walk", "--no-render", "--figures", "none"},
               dir)
            .exit_code,
        0);
    // walk-jump-walk's room with 400 posts around it, off the path.
    std::string posts = core::ReadFile(Scene("walk-jump-walk"));
    const std::string room = "floor: {min: [-5, -3], max: [5, 3]}";
    ASSERT_NE(posts.find(room), std::string::npos);
    posts.replace(posts.find(room), room.size(), "floor: {min: [-25, -25], max: [25, 25]}");
    std::string field;
    for (int i = 0; i < 400; ++i) {
        const double x = -24 + 2.4 * (i % 20), y = 6 + 0.9 * (i / 20);
        field += "  - box: {center: [" + std::to_string(x) + ", " + std::to_string(y) +
                 ", 1], size: [0.1, 0.1, 2]}\n";
    }
    posts.insert(posts.find("obstacles:\n") + 11, field);
    core::WriteFileAtomic(dir / "field.yaml", posts);
    for (const auto& [scene, mode] : {std::pair<std::string, std::string>{"field.yaml", "full"},
                                      {Scene("walk-jump-walk"), "cached"}}) {
        const fs::path out = dir / mode;
        const CliResult r =
            RunCli({"render", scene, "--motion", "walk/motion.bvh", "-o", out.string(), "--frames",
                    "0:1", "--size", "64x36", "--spp", "1"},
                   dir);
        ASSERT_EQ(r.exit_code, 0) << r.output;
        const auto report = nlohmann::json::parse(core::ReadFile(out / "render.json"));
        EXPECT_EQ(report["render_mode"], mode);
        const std::string note = report["render_mode_note"];
        EXPECT_EQ(note.find("the static lighting cache would need") != std::string::npos,
                  mode == "full")
            << note;
        EXPECT_EQ(CountFiles(out / "frames"), 2);
    }
}

}  // namespace
}  // namespace mocapnav::testing
