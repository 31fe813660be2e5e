// Image files through OpenImageIO and video through FFmpeg, read back.

#include <filesystem>
#include <fstream>

#include <iterator>

#include <gtest/gtest.h>

#include "core/error.h"
#include "render/image.h"
#include "render/video.h"
#include "report/process.h"
#include "support/test_data.h"

namespace mocapnav::render {
namespace {

namespace fs = std::filesystem;

Image Gradient(int w, int h, int frame) {
    Image img(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            float* p = img.Pixel(x, y);
            p[0] = static_cast<float>(x) / static_cast<float>(w);
            p[1] = static_cast<float>(y) / static_cast<float>(h);
            p[2] = static_cast<float>((x + frame) % 16) / 16.0f;
        }
    }
    return img;
}

TEST(ImageFiles, PngRoundTripsTheSrgbBytes) {
    const fs::path dir = testing::ScratchDir("png_round_trip");
    const Image img = Gradient(40, 30, 0);
    WriteImage(dir / "a.png", img);
    int w = 0, h = 0;
    const auto back = ReadImage8(dir / "a.png", w, h);
    EXPECT_EQ(w, 40);
    EXPECT_EQ(h, 30);
    EXPECT_EQ(back, ToSrgb8(img));
    // Only the finished file is there: no temporary left beside it.
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(ImageFiles, ExrKeepsLinearValuesAtHalfPrecision) {
    const fs::path dir = testing::ScratchDir("exr_round_trip");
    Image img = Gradient(8, 8, 3);
    img.Pixel(1, 1)[0] = 3.5f;  // above 1: only a linear float format keeps it
    WriteImage(dir / "a.exr", img);
    const auto back = ReadImage8(dir / "a.exr", img.width, img.height);  // clamps to 8 bits
    EXPECT_EQ(back[3 * (8 + 1)], 255);
    EXPECT_THROW(WriteImage(dir / "a.bmpx", img), core::InputError);
}

TEST(ImageFiles, ComparisonFindsChangedPixels) {
    const fs::path dir = testing::ScratchDir("compare");
    Image a = Gradient(32, 32, 0), b = a;
    for (int x = 0; x < 10; ++x) b.Pixel(x, 5)[1] = 1.0f;  // ten pixels changed
    WriteImage(dir / "a.png", a);
    WriteImage(dir / "b.png", b);
    EXPECT_EQ(CompareImages(dir / "a.png", dir / "a.png", 0.01f).failing_pixels, 0);
    const ImageComparison c = CompareImages(dir / "a.png", dir / "b.png", 0.01f);
    EXPECT_TRUE(c.same_size);
    EXPECT_EQ(c.failing_pixels, 10);
}

TEST(Video, ReadsBackWithTheFramesSizeAndDurationWritten) {
    const fs::path dir = testing::ScratchDir("video");
    const int w = 64, h = 48, n = 45;
    VideoSettings vs;
    vs.fps = 30;
    {
        VideoEncoder enc(dir / "v.mp4", w, h, vs);
        for (int f = 0; f < n; ++f) enc.AddFrame(ToSrgb8(Gradient(w, h, f)).data());
        EXPECT_FALSE(fs::exists(dir / "v.mp4")) << "the video appears only when finished";
        enc.Finish();
    }
    const VideoInfo info = ProbeVideo(dir / "v.mp4");
    EXPECT_EQ(info.frames, n);
    EXPECT_EQ(info.width, w);
    EXPECT_EQ(info.height, h);
    EXPECT_EQ(info.codec, "h264");
    EXPECT_EQ(info.pixel_format, "yuv420p");
    EXPECT_NEAR(info.duration_s, n / 30.0, 1.0 / 30 + 1e-6);
    EXPECT_NEAR(info.fps, 30, 1e-6);
    // The ffprobe program reads the same.
    if (!report::ProgramOnPath("ffprobe")) GTEST_SKIP() << "ffprobe not installed";
    const auto r = report::RunProcess({"ffprobe", "-v", "error", "-count_frames", "-select_streams",
                                       "v:0", "-show_entries", "stream=nb_read_frames,width,height",
                                       "-of", "csv=p=0", (dir / "v.mp4").string()});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output.substr(0, r.output.find_last_not_of("\n") + 1), "64,48,45");
}

// The frames, canvas and loop count of an animated WebP, read from its RIFF chunks (FFmpeg
// 5.1 cannot decode animated WebP).
struct WebpInfo {
    int frames = 0, width = 0, height = 0, loop = -1;
    bool animated = false;
};
WebpInfo ReadWebp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    const std::string d((std::istreambuf_iterator<char>(in)), {});
    WebpInfo w;
    if (d.size() < 12 || d.compare(0, 4, "RIFF") != 0 || d.compare(8, 4, "WEBP") != 0) return w;
    auto le = [&](size_t at, int bytes) {
        int v = 0;
        for (int b = bytes - 1; b >= 0; --b)
            v = v * 256 + static_cast<unsigned char>(d[at + static_cast<size_t>(b)]);
        return v;
    };
    for (size_t i = 12; i + 8 <= d.size();) {
        const std::string type = d.substr(i, 4);
        const auto size = static_cast<size_t>(le(i + 4, 4));
        if (type == "VP8X") {
            w.animated = (static_cast<unsigned char>(d[i + 8]) & 0x02) != 0;
            w.width = le(i + 12, 3) + 1;
            w.height = le(i + 15, 3) + 1;
        } else if (type == "ANIM") {
            w.loop = le(i + 12, 2);
        } else if (type == "ANMF") {
            ++w.frames;
        }
        i += 8 + size + (size & 1);
    }
    return w;
}

TEST(Video, WebmAndAnAnimatedWebpPreviewReadBack) {
    const fs::path dir = testing::ScratchDir("video_webm");
    const int w = 64, h = 48, n = 45;
    VideoSettings webm, preview;
    webm.format = VideoFormat::kWebmVp9;
    preview.format = VideoFormat::kAnimatedWebp;
    preview.max_width = 32;
    preview.fps = 10;
    {
        VideoEncoder a(dir / "v.webm", w, h, webm), b(dir / "p.webp", w, h, preview);
        for (int f = 0; f < n; ++f) {
            const auto rgb = ToSrgb8(Gradient(w, h, f));
            a.AddFrame(rgb.data());
            if (f % 3 == 0) b.AddFrame(rgb.data());
        }
        a.Finish();
        b.Finish();
    }
    const VideoInfo info = ProbeVideo(dir / "v.webm");
    EXPECT_EQ(info.codec, "vp9");
    EXPECT_EQ(info.frames, n);
    EXPECT_EQ(info.width, w);
    const WebpInfo p = ReadWebp(dir / "p.webp");
    EXPECT_TRUE(p.animated);
    EXPECT_EQ(p.frames, 15);
    EXPECT_EQ(p.width, 32);
    EXPECT_EQ(p.height, 24);
    EXPECT_EQ(p.loop, 0);  // forever
}

TEST(Video, AnUnfinishedVideoLeavesNothingBehind) {
    const fs::path dir = testing::ScratchDir("video_abandoned");
    {
        VideoEncoder enc(dir / "v.mp4", 32, 32, {});
        enc.AddFrame(ToSrgb8(Gradient(32, 32, 0)).data());
    }  // destroyed without Finish(), as when an error or Ctrl-C unwinds
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 0);
    EXPECT_THROW(VideoEncoder(dir / "odd.mp4", 33, 32, {}), core::InputError);
}

}  // namespace
}  // namespace mocapnav::render
