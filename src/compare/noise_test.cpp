#include "compare/noise_test.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <boost/math/distributions/students_t.hpp>

#include "core/error.h"
#include "render/image.h"

namespace mocapnav::compare {
namespace {

// Variance of rounding to 8 bits (uniform over one step), on each side.
constexpr double kQuantisation = 1.0 / 12.0;

// Per channel, the mean of se_a^2 + se_b^2 over the window around each pixel (a summed-area
// table, so any radius costs the same).
std::vector<double> PooledVariance(const StandardErrorImage& a, const StandardErrorImage& b,
                                   int r) {
    const int w = a.width, h = a.height;
    const auto at = [w](int x, int y) {
        return static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x);
    };
    std::vector<double> out(a.se.size());
    std::vector<double> sat(static_cast<size_t>(w + 1) * static_cast<size_t>(h + 1));
    const auto s = [&](int x, int y) -> double& {
        return sat[static_cast<size_t>(y) * static_cast<size_t>(w + 1) + static_cast<size_t>(x)];
    };
    for (int c = 0; c < 3; ++c) {
        for (int y = 0; y < h; ++y) {
            double row = 0;
            for (int x = 0; x < w; ++x) {
                const size_t i = 3 * at(x, y) + static_cast<size_t>(c);
                const double sa = static_cast<double>(a.se[i]), sb = static_cast<double>(b.se[i]);
                row += sa * sa + sb * sb;
                s(x + 1, y + 1) = s(x + 1, y) + row;
            }
        }
        for (int y = 0; y < h; ++y) {
            const int y0 = std::max(0, y - r), y1 = std::min(h, y + r + 1);
            for (int x = 0; x < w; ++x) {
                const int x0 = std::max(0, x - r), x1 = std::min(w, x + r + 1);
                const double sum = s(x1, y1) - s(x0, y1) - s(x1, y0) + s(x0, y0);
                out[3 * at(x, y) + static_cast<size_t>(c)] = sum / ((x1 - x0) * (y1 - y0));
            }
        }
    }
    return out;
}

}  // namespace

std::filesystem::path StandardErrorPath(const std::filesystem::path& frame) {
    return frame.parent_path() / "variance" / (frame.stem().string() + ".exr");
}

StandardErrorImage ReadStandardError(const std::filesystem::path& path) {
    StandardErrorImage img;
    render::Image se = render::ReadImageFloat(path, "mocapnav:samples", &img.samples);
    img.width = se.width;
    img.height = se.height;
    if (img.samples < 2)
        throw core::InputError({path.string()},
                               "not a standard-error image (RGB with mocapnav:samples >= 2)");
    img.se = std::move(se.rgb);
    for (float& v : img.se)
        if (!std::isfinite(v) || v < 0)
            throw core::InputError({path.string()},
                                   "a standard error that is negative or not finite");
    return img;
}

NoiseTestResult NoiseTest(const Rgb8Image& a, const Rgb8Image& b, const StandardErrorImage& se_a,
                          const StandardErrorImage& se_b, const NoiseTestSettings& settings,
                          const std::vector<Mask>& masks) {
    for (const StandardErrorImage* se : {&se_a, &se_b})
        if (se->width != a.width || se->height != a.height)
            throw core::InputError(fmt::format("a standard-error image is {}x{}, its frame {}x{}",
                                               se->width, se->height, a.width, a.height));
    NoiseTestResult r;
    const std::vector<double> var = PooledVariance(se_a, se_b, std::max(0, settings.pool_radius));
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            if (!Masked(masks, x, y)) r.tested += 3;
    if (r.tested == 0) return r;
    // Welch-Satterthwaite with equal sample counts and variances: 2 (n - 1) a pixel, times
    // the pixels pooled (a smaller count at the borders only makes the test stricter there).
    const int window = (2 * settings.pool_radius + 1) * (2 * settings.pool_radius + 1);
    r.dof = 2 * (std::min(se_a.samples, se_b.samples) - 1) * window;
    const boost::math::students_t t_dist(r.dof);
    const double p = settings.alpha / (2.0 * static_cast<double>(r.tested));
    r.critical_t = boost::math::quantile(boost::math::complement(t_dist, p));
    long pixels = 0;
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            if (Masked(masks, x, y)) continue;
            bool any = false;
            for (int c = 0; c < 3; ++c) {
                const size_t i = 3 * (static_cast<size_t>(y) * static_cast<size_t>(a.width) +
                                      static_cast<size_t>(x)) +
                                 static_cast<size_t>(c);
                const double d = std::abs(static_cast<double>(a.rgb[i]) - b.rgb[i]);
                const double t = d / std::sqrt(var[i] + 2 * kQuantisation);
                if (t > r.max_t) {
                    r.max_t = t;
                    r.max_x = x;
                    r.max_y = y;
                }
                if (t > r.critical_t) {
                    ++r.significant;
                    any = true;
                }
            }
            pixels += any;
        }
    }
    r.significant_fraction =
        static_cast<double>(pixels) / (static_cast<double>(a.width) * a.height);
    return r;
}

}  // namespace mocapnav::compare
