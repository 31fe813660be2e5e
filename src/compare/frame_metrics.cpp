#include "compare/frame_metrics.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "compare/flip.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "render/image.h"

namespace mocapnav::compare {
namespace {

// SSIM of one plane as FFmpeg's vf_ssim computes it (after x264): sums over 4x4 blocks,
// each 8x8 window made of 2x2 blocks, windows stepped by 4 pixels.
struct BlockSums {
    std::int64_t s1 = 0, s2 = 0, ss = 0, s12 = 0;
};

double EndOne(std::int64_t s1, std::int64_t s2, std::int64_t ss, std::int64_t s12) {
    constexpr double c1 = static_cast<int>(.01 * .01 * 255 * 255 * 64 + .5);
    constexpr double c2 = static_cast<int>(.03 * .03 * 255 * 255 * 64 * 63 + .5);
    const double fs1 = static_cast<double>(s1), fs2 = static_cast<double>(s2);
    const double vars = static_cast<double>(ss * 64) - fs1 * fs1 - fs2 * fs2;
    const double covar = static_cast<double>(s12 * 64) - fs1 * fs2;
    return (2 * fs1 * fs2 + c1) * (2 * covar + c2) / ((fs1 * fs1 + fs2 * fs2 + c1) * (vars + c2));
}

double PlaneSsim(const Rgb8Image& a, const Rgb8Image& b, int channel) {
    const int bw = a.width / 4, bh = a.height / 4;
    if (bw < 2 || bh < 2) return 1;  // smaller than one window
    auto blocks = [&](int by) {
        std::vector<BlockSums> row(static_cast<size_t>(bw));
        for (int bx = 0; bx < bw; ++bx) {
            BlockSums& s = row[static_cast<size_t>(bx)];
            for (int y = 4 * by; y < 4 * by + 4; ++y) {
                for (int x = 4 * bx; x < 4 * bx + 4; ++x) {
                    const size_t i = 3 * (static_cast<size_t>(y) * static_cast<size_t>(a.width) +
                                          static_cast<size_t>(x)) +
                                     static_cast<size_t>(channel);
                    const int p = a.rgb[i], q = b.rgb[i];
                    s.s1 += p;
                    s.s2 += q;
                    s.ss += p * p + q * q;
                    s.s12 += p * q;
                }
            }
        }
        return row;
    };
    double total = 0;
    std::vector<BlockSums> above = blocks(0);
    for (int by = 1; by < bh; ++by) {
        const std::vector<BlockSums> row = blocks(by);
        for (int bx = 0; bx + 1 < bw; ++bx) {
            const BlockSums* q[4] = {
                &above[static_cast<size_t>(bx)], &above[static_cast<size_t>(bx + 1)],
                &row[static_cast<size_t>(bx)], &row[static_cast<size_t>(bx + 1)]};
            BlockSums s;
            for (const BlockSums* p : q) {
                s.s1 += p->s1;
                s.s2 += p->s2;
                s.ss += p->ss;
                s.s12 += p->s12;
            }
            total += EndOne(s.s1, s.s2, s.ss, s.s12);
        }
        above = row;
    }
    return total / (static_cast<double>(bh - 1) * static_cast<double>(bw - 1));
}

// A copy of `b` with the masked pixels taken from `a`, so they compare as equal.
Rgb8Image WithMasksFrom(const Rgb8Image& a, const Rgb8Image& b, const std::vector<Mask>& masks) {
    Rgb8Image out = b;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            if (Masked(masks, x, y))
                for (int c = 0; c < 3; ++c) {
                    const size_t i = 3 * (static_cast<size_t>(y) * static_cast<size_t>(a.width) +
                                          static_cast<size_t>(x)) +
                                     static_cast<size_t>(c);
                    out.rgb[i] = a.rgb[i];
                }
    return out;
}

}  // namespace

Rgb8Image ReadFrame(const std::filesystem::path& path) {
    Rgb8Image image;
    image.rgb = render::ReadImage8(path, image.width, image.height);
    return image;
}

double Ssim(const Rgb8Image& a, const Rgb8Image& b) {
    return (PlaneSsim(a, b, 0) + PlaneSsim(a, b, 1) + PlaneSsim(a, b, 2)) / 3;
}

FrameMetrics CompareFrames(const Rgb8Image& a, const Rgb8Image& b_in, double pixel_threshold,
                           const std::vector<Mask>& masks) {
    if (a.width != b_in.width || a.height != b_in.height)
        throw core::InputError(fmt::format("frame sizes differ: {}x{} against {}x{}", a.width,
                                           a.height, b_in.width, b_in.height));
    const Rgb8Image b = masks.empty() ? Rgb8Image{} : WithMasksFrom(a, b_in, masks);
    const Rgb8Image& cand = masks.empty() ? b_in : b;
    FrameMetrics m;
    double sum = 0, sum2 = 0;
    long failing = 0;
    int max_diff = -1;
    const size_t pixels = static_cast<size_t>(a.width) * static_cast<size_t>(a.height);
    const int threshold = static_cast<int>(std::floor(pixel_threshold * 255 + 1e-9));
    for (size_t p = 0; p < pixels; ++p) {
        bool fails = false;
        for (int c = 0; c < 3; ++c) {
            const size_t i = 3 * p + static_cast<size_t>(c);
            const int d = std::abs(static_cast<int>(a.rgb[i]) - static_cast<int>(cand.rgb[i]));
            sum += d;
            sum2 += static_cast<double>(d) * d;
            fails |= d > threshold;
            if (d > max_diff) {
                max_diff = d;
                m.max_x = static_cast<int>(p % static_cast<size_t>(a.width));
                m.max_y = static_cast<int>(p / static_cast<size_t>(a.width));
                m.max_channel = c;
            }
        }
        failing += fails;
    }
    const double n = 3.0 * static_cast<double>(std::max<size_t>(1, pixels));
    m.mae = sum / n / 255;
    const double mse = sum2 / n;
    m.rmse = std::sqrt(mse) / 255;
    m.psnr_db =
        mse > 0 ? std::min(kPsnrIdentical, 10 * std::log10(255.0 * 255.0 / mse)) : kPsnrIdentical;
    m.max_abs = std::max(0, max_diff) / 255.0;
    m.fail_fraction =
        static_cast<double>(failing) / std::max<double>(1, static_cast<double>(pixels));
    m.ssim = Ssim(a, cand);
    m.flip = MeanFlip(a, cand);
    return m;
}

void WriteDifferenceMap(const Rgb8Image& a, const Rgb8Image& b, double full_scale,
                        const std::filesystem::path& png) {
    Rgb8Image map{a.width, a.height, std::vector<std::uint8_t>(a.rgb.size())};
    for (size_t p = 0; p < a.rgb.size() / 3; ++p) {
        int d = 0;
        for (int c = 0; c < 3; ++c)
            d = std::max(d, std::abs(static_cast<int>(a.rgb[3 * p + static_cast<size_t>(c)]) -
                                     static_cast<int>(b.rgb[3 * p + static_cast<size_t>(c)])));
        // Black -> red -> yellow -> white as the difference grows to full scale.
        const double t = std::clamp(d / 255.0 / std::max(1e-6, full_scale), 0.0, 1.0);
        const auto ramp = [&](double from, double to) {
            return static_cast<std::uint8_t>(
                std::lround(255 * std::clamp((t - from) / (to - from), 0.0, 1.0)));
        };
        map.rgb[3 * p] = ramp(0.0, 1.0 / 3);
        map.rgb[3 * p + 1] = ramp(1.0 / 3, 2.0 / 3);
        map.rgb[3 * p + 2] = ramp(2.0 / 3, 1.0);
    }
    WriteFrame(map, png);
}

void WriteFrame(const Rgb8Image& image, const std::filesystem::path& png) {
    render::WritePng(png, image.width, image.height, image.rgb);
}

}  // namespace mocapnav::compare
