// Frame measures on images with known answers, and SSIM / PSNR beside FFmpeg's own filters.

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "compare/frame_metrics.h"
#include "core/error.h"
#include "support/test_data.h"

namespace mocapnav::compare {
namespace {

namespace fs = std::filesystem;

// A smooth pattern with detail at every scale, so SSIM has structure to measure.
Rgb8Image Pattern(int w, int h, int shift = 0) {
    Rgb8Image im{w, h, std::vector<std::uint8_t>(static_cast<size_t>(3 * w * h))};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) {
                const double v = 128 + 60 * std::sin(0.11 * (x + shift) + 0.7 * c) +
                                 50 * std::cos(0.07 * y * (c + 1)) + ((x * 7 + y * 13) % 17);
                im.rgb[static_cast<size_t>(3 * (y * w + x) + c)] =
                    static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0));
            }
    return im;
}

TEST(FrameMetrics, IdenticalFramesAreEqualInEveryMeasure) {
    const Rgb8Image a = Pattern(64, 48);
    const FrameMetrics m = CompareFrames(a, a, 0.02);
    EXPECT_EQ(m.mae, 0);
    EXPECT_EQ(m.max_abs, 0);
    EXPECT_EQ(m.psnr_db, kPsnrIdentical);
    EXPECT_EQ(m.fail_fraction, 0);
    EXPECT_DOUBLE_EQ(m.ssim, 1);
    EXPECT_EQ(m.flip, 0);
}

TEST(FrameMetrics, KnownDifferencesGiveKnownMeasures) {
    Rgb8Image a = Pattern(40, 20), b = a;
    // One pixel's green channel off by 51 (0.2 of full scale): the max, its place, one
    // failing pixel of 800, and MSE = 51^2 / 2400.
    auto& g = b.rgb[static_cast<size_t>(3 * (7 * 40 + 13) + 1)];
    g = static_cast<std::uint8_t>(g > 128 ? g - 51 : g + 51);
    const FrameMetrics m = CompareFrames(a, b, 0.02);
    EXPECT_NEAR(m.max_abs, 0.2, 1e-9);
    EXPECT_EQ(m.max_x, 13);
    EXPECT_EQ(m.max_y, 7);
    EXPECT_EQ(m.max_channel, 1);
    EXPECT_DOUBLE_EQ(m.fail_fraction, 1.0 / 800);
    EXPECT_NEAR(m.psnr_db, 10 * std::log10(255.0 * 255.0 * 2400 / (51.0 * 51.0)), 1e-9);
    EXPECT_NEAR(m.mae, 51.0 / 2400 / 255, 1e-12);
    // Masked out, the pixel counts as equal.
    const FrameMetrics masked = CompareFrames(a, b, 0.02, {{10, 5, 5, 5}});
    EXPECT_EQ(masked.max_abs, 0);
    EXPECT_EQ(masked.psnr_db, kPsnrIdentical);
}

TEST(FrameMetrics, DifferentSizesNameBoth) {
    try {
        CompareFrames(Pattern(16, 8), Pattern(8, 16), 0.02);
        FAIL();
    } catch (const core::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("16x8 against 8x16"), std::string::npos) << e.what();
    }
}

// Writes a frame as binary PPM, which FFmpeg and OpenImageIO both read losslessly.
fs::path WritePpm(const Rgb8Image& im, const fs::path& p) {
    FILE* f = std::fopen(p.c_str(), "wb");
    std::fprintf(f, "P6\n%d %d\n255\n", im.width, im.height);
    std::fwrite(im.rgb.data(), 1, im.rgb.size(), f);
    std::fclose(f);
    return p;
}

std::string Shell(const std::string& cmd) {
    std::string out;
    FILE* p = popen((cmd + " 2>&1").c_str(), "r");
    char buf[4096];
    for (size_t n; (n = std::fread(buf, 1, sizeof(buf), p)) > 0;) out.append(buf, n);
    pclose(p);
    return out;
}

double After(const std::string& text, const std::string& key) {
    const size_t at = text.rfind(key);
    return at == std::string::npos ? std::nan("") : std::atof(text.c_str() + at + key.size());
}

TEST(FrameMetrics, ReadsWhatItWroteAndNamesACorruptFile) {
    const fs::path dir = testing::ScratchDir("compare_read");
    const Rgb8Image a = Pattern(24, 12);
    const Rgb8Image back = ReadFrame(WritePpm(a, dir / "a.ppm"));
    EXPECT_EQ(back.rgb, a.rgb);
    WriteDifferenceMap(a, Pattern(24, 12, 5), 0.1, dir / "diff.png");
    EXPECT_EQ(ReadFrame(dir / "diff.png").width, 24);
    FILE* f = std::fopen((dir / "bad.png").c_str(), "wb");
    std::fputs("\x89PNG\r\n\x1a\n not really", f);
    std::fclose(f);
    try {
        ReadFrame(dir / "bad.png");
        FAIL();
    } catch (const core::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("bad.png"), std::string::npos) << e.what();
    }
}

TEST(FrameMetrics, SsimAndPsnrAgreeWithFfmpegsFilters) {
    if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) GTEST_SKIP() << "no ffmpeg";
    const fs::path dir = testing::ScratchDir("compare_ffmpeg");
    for (int shift : {1, 3, 9}) {
        Rgb8Image a = Pattern(160, 90), b = Pattern(160, 90, shift);
        for (size_t i = 0; i < b.rgb.size(); i += 97)
            b.rgb[i] = static_cast<std::uint8_t>(255 - b.rgb[i]);
        const fs::path pa = WritePpm(a, dir / "a.ppm"), pb = WritePpm(b, dir / "b.ppm");
        const std::string inputs = "ffmpeg -hide_banner -nostats -i '" + pa.string() + "' -i '" +
                                   pb.string() + "' -lavfi ";
        const std::string ssim = Shell(inputs + "'[0][1]ssim' -f null -");
        const std::string psnr = Shell(inputs + "'[0][1]psnr' -f null -");
        const FrameMetrics m = CompareFrames(a, b, 0.02);
        SCOPED_TRACE(ssim + psnr);
        EXPECT_NEAR(m.ssim, After(ssim, "All:"), 0.002) << "shift " << shift;
        EXPECT_NEAR(m.psnr_db, After(psnr, "average:"), 0.1) << "shift " << shift;
        EXPECT_LT(m.ssim, 0.999);  // a real difference, not two identical frames
    }
}

}  // namespace
}  // namespace mocapnav::compare
