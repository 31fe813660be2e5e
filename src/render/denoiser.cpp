#include "render/denoiser.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/error.h"

namespace mocapnav::render {
namespace {

constexpr float kQuiet = 0.25f;      // 8-bit steps of noise worth filtering
constexpr float kMinAlbedo = 0.01f;  // dividing by a darker albedo would amplify its noise
constexpr float kB3[5] = {1 / 16.0f, 1 / 4.0f, 3 / 8.0f, 1 / 4.0f, 1 / 16.0f};  // B3 spline

float Luminance(const Rgb& c) { return 0.2126f * c.x() + 0.7152f * c.y() + 0.0722f * c.z(); }

// exp(-e) for 0 <= e <= 20 to about 1e-4 relative: 2^x as an exponent's bits times a cubic
// for the fraction. A tap weight needs no more, and std::exp was a third of the filter.
inline float ExpNeg(float e) {
    const float x = -e * 1.44269504f;  // log2(e)
    int i = static_cast<int>(x);       // floor, without a libm call on plain SSE2
    if (static_cast<float>(i) > x) --i;
    const float f = x - static_cast<float>(i);
    const float p = 1 + f * (0.6958f + f * (0.2251f + f * 0.0791f));
    const auto bits = static_cast<std::uint32_t>(i + 127) << 23;
    float scale;
    std::memcpy(&scale, &bits, sizeof scale);
    return scale * p;
}

// What the filter reads of a pixel, packed so that a tap touches one cache line: the light
// it receives (colour over albedo) and its luminance, the unit normal, depth (0: not
// filtered, the sky shows through), albedo and the luminance's variance.
struct Texel {
    Rgb light;
    float lum;
    Eigen::Vector3f normal;
    float depth;
    Rgb albedo;
    float variance;
};

// The frame's texels, and the pixels to filter as a list (the rest keep their colour).
// Kept from frame to frame (thread_local in Denoise): a fresh 25 MB a frame cost more in page
// faults than the filter itself.
struct Planes {
    int w = 0, h = 0;
    std::vector<Texel> px;
    std::vector<std::uint32_t> noisy;  // pixel indices, ascending
    std::vector<float> slope;          // the depth's local slope, per noisy pixel
    std::vector<Rgb> light_out;        // scratch of one level, per noisy pixel
    std::vector<float> variance_out;
    size_t At(int x, int y) const {
        return static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x);
    }
};

template <typename Fn>
void ForEach(size_t n, Fn&& fn) {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 256),
                      [&](const tbb::blocked_range<size_t>& r) {
                          for (size_t k = r.begin(); k != r.end(); ++k) fn(k);
                      });
}

// Calls fn(k, q) for each of the `taps` taps k around pixel i that sees a surface, q its
// texel.
template <typename Fn>
void ForTaps(const Planes& p, std::uint32_t i, const int* dx, const int* dy, Fn&& fn,
             int taps = 25) {
    const int x = static_cast<int>(i % static_cast<std::uint32_t>(p.w)),
              y = static_cast<int>(i / static_cast<std::uint32_t>(p.w));
    for (int k = 0; k < taps; ++k) {
        const int qx = x + dx[k], qy = y + dy[k];
        if (qx < 0 || qy < 0 || qx >= p.w || qy >= p.h) continue;
        const Texel& q = p.px[p.At(qx, qy)];
        if (q.depth > 0) fn(k, q);
    }
}

// The smaller one-sided depth difference along each axis: the slope of the surface, not the
// step at its silhouette.
float DepthSlope(const Planes& p, std::uint32_t i) {
    const int x = static_cast<int>(i % static_cast<std::uint32_t>(p.w)),
              y = static_cast<int>(i / static_cast<std::uint32_t>(p.w));
    const float z = p.px[i].depth;
    const auto side = [&](int qx, int qy) {
        if (qx < 0 || qy < 0 || qx >= p.w || qy >= p.h) return 1e30f;
        const float zq = p.px[p.At(qx, qy)].depth;
        return zq > 0 ? std::abs(zq - z) : 1e30f;
    };
    float gx = std::min(side(x - 1, y), side(x + 1, y)),
          gy = std::min(side(x, y - 1), side(x, y + 1));
    if (gx > 1e29f) gx = 0;
    if (gy > 1e29f) gy = 0;
    return std::sqrt(gx * gx + gy * gy);
}

// A level's 5x5 taps: offsets, kernel weight and distance in pixels.
struct Taps {
    int dx[25], dy[25];
    float kernel[25], distance[25];
    explicit Taps(int step) {
        for (int k = 0; k < 25; ++k) {
            const int i = k % 5 - 2, j = k / 5 - 2;
            dx[k] = i * step;
            dy[k] = j * step;
            kernel[k] = kB3[i + 2] * kB3[j + 2];
            distance[k] = static_cast<float>(step) * std::sqrt(static_cast<float>(i * i + j * j));
        }
    }
};

// The 3x3 that smooths the variance: the inner taps of the B3 spline.
struct InnerTaps {
    int dx[9], dy[9];
    float kernel[9], distance[9];
    InnerTaps() {
        for (int k = 0; k < 9; ++k) {
            dx[k] = k % 3 - 1;
            dy[k] = k / 3 - 1;
            kernel[k] = kB3[dx[k] + 2] * kB3[dy[k] + 2];
            distance[k] = std::sqrt(static_cast<float>(dx[k] * dx[k] + dy[k] * dy[k]));
        }
    }
};
const InnerTaps kInner;

// The geometric part of a tap's weight, for one centre pixel: its normal factor times
// exp(-exponent). The depth term's scale grows with the tap's distance along the surface's
// slope; its inverses are taken once per distance (a 5x5 kernel has six).
struct Geometry {
    float exponent, normal;
};

class GeometryWeight {
  public:
    GeometryWeight(const Texel& a, float slope, const float* distance, const DenoiseSettings& s,
                   int taps = 25)
        : a_(a), inv_albedo_(1 / s.sigma_albedo) {
        for (int k = 0; k < taps; ++k)
            inv_depth_[k] = 1 / (s.sigma_depth * slope * distance[k] + 1e-3f * a.depth + 1e-6f);
        for (float p = 2; p <= s.normal_power; p *= 2) ++squarings_;
    }
    Geometry operator()(int k, const Texel& b) const {
        float n = std::max(0.0f, a_.normal.dot(b.normal));
        for (int i = 0; i < squarings_; ++i) n *= n;
        const float dz = std::abs(a_.depth - b.depth) * inv_depth_[k];
        const float da = (a_.albedo - b.albedo).cwiseAbs().maxCoeff() * inv_albedo_;
        return {dz + da, n};
    }

  private:
    const Texel& a_;
    float inv_albedo_, inv_depth_[25];
    int squarings_ = 0;
};

// The texel of pixel i, from the frame and its guides.
void Demodulate(const Image& image, const DenoiseGuides& g, size_t i, Texel& t) {
    t.depth = 0;
    if (g.coverage[i] < 0.999f || g.depth[i] <= 0 || g.normal[i].squaredNorm() < 1e-6f) return;
    t.albedo = g.albedo[i].cwiseMax(kMinAlbedo);
    const float* c = image.rgb.data() + 3 * i;
    t.light = Rgb(c[0], c[1], c[2]).cwiseQuotient(t.albedo);
    t.lum = Luminance(t.light);
    t.normal = g.normal[i].normalized();
    t.depth = g.depth[i];
    const float lum_albedo = Luminance(t.albedo);
    t.variance = g.variance[i] < 0 ? -1 : g.variance[i] / (lum_albedo * lum_albedo);
}

// Texels for the tiles of 16x16 pixels that hold a noisy pixel and those the filter's taps
// reach from them (`reach` pixels); the rest of the frame is never read. Lists the noisy
// pixels.
void Demodulate(const Image& image, const DenoiseGuides& g, int reach, Planes& p) {
    constexpr int kTile = 16;
    p.w = g.width;
    p.h = g.height;
    p.px.resize(static_cast<size_t>(p.w) * static_cast<size_t>(p.h));
    const int tw = (p.w + kTile - 1) / kTile, th = (p.h + kTile - 1) / kTile;
    std::vector<std::uint8_t> noisy(static_cast<size_t>(tw * th), 0), active(noisy.size(), 0);
    for (int y = 0; y < p.h; ++y)
        for (int x = 0; x < p.w; ++x)
            if (g.variance[p.At(x, y)] != 0)
                noisy[static_cast<size_t>((y / kTile) * tw + x / kTile)] = 1;
    const int r = (reach + kTile - 1) / kTile;
    for (int ty = 0; ty < th; ++ty)
        for (int tx = 0; tx < tw; ++tx) {
            if (!noisy[static_cast<size_t>(ty * tw + tx)]) continue;
            for (int j = std::max(0, ty - r); j <= std::min(th - 1, ty + r); ++j)
                for (int i = std::max(0, tx - r); i <= std::min(tw - 1, tx + r); ++i)
                    active[static_cast<size_t>(j * tw + i)] = 1;
        }
    std::vector<int> tiles;
    for (int t = 0; t < tw * th; ++t)
        if (active[static_cast<size_t>(t)]) tiles.push_back(t);
    ForEach(tiles.size(), [&](size_t k) {
        const int x0 = (tiles[k] % tw) * kTile, y0 = (tiles[k] / tw) * kTile;
        for (int y = y0; y < std::min(y0 + kTile, p.h); ++y)
            for (int x = x0; x < std::min(x0 + kTile, p.w); ++x)
                Demodulate(image, g, p.At(x, y), p.px[p.At(x, y)]);
    });
    p.noisy.clear();
    for (const int t : tiles) {
        if (!noisy[static_cast<size_t>(t)]) continue;
        const int x0 = (t % tw) * kTile, y0 = (t / tw) * kTile;
        for (int y = y0; y < std::min(y0 + kTile, p.h); ++y)
            for (int x = x0; x < std::min(x0 + kTile, p.w); ++x)
                if (p.px[p.At(x, y)].depth > 0 && g.variance[p.At(x, y)] != 0)
                    p.noisy.push_back(static_cast<std::uint32_t>(p.At(x, y)));
    }
}

// Where the variance is unknown (one sample a pixel), the spread of the neighbours' light
// over the same surface (3x3, weighted by normal and depth; each level smooths it further).
void EstimateUnknownVariance(Planes& p, const DenoiseSettings& s) {
    p.variance_out.resize(p.noisy.size());
    ForEach(p.noisy.size(), [&](size_t k) {
        const std::uint32_t i = p.noisy[k];
        const Texel& a = p.px[i];
        p.variance_out[k] = a.variance;
        if (a.variance >= 0) return;
        const GeometryWeight weight(a, DepthSlope(p, i), kInner.distance, s, 9);
        float w_sum = 0, m1 = 0, m2 = 0;
        ForTaps(
            p, i, kInner.dx, kInner.dy,
            [&](int t, const Texel& b) {
                const Geometry g = weight(t, b);
                if (g.exponent > 20) return;
                const float w = g.normal * ExpNeg(g.exponent);
                w_sum += w;
                m1 += w * b.lum;
                m2 += w * b.lum * b.lum;
            },
            9);
        p.variance_out[k] = std::max(0.0f, m2 / w_sum - (m1 / w_sum) * (m1 / w_sum));
    });
    for (size_t k = 0; k < p.noisy.size(); ++k) p.px[p.noisy[k]].variance = p.variance_out[k];
}

// Pixels whose noise is under a quarter of an 8-bit step keep their colour: filtering them
// would change nothing a frame shows, at the filter's full cost. Keeps the depth slopes of
// the rest.
void DropQuietPixels(Planes& p) {
    size_t kept = 0;
    for (const std::uint32_t i : p.noisy) {
        const Texel& t = p.px[i];
        const float lum = Luminance(t.light.cwiseProduct(t.albedo));
        const float sd = std::sqrt(std::max(0.0f, t.variance)) * Luminance(t.albedo);
        if (255 * SrgbSlope(lum) * sd > kQuiet) p.noisy[kept++] = i;
    }
    p.noisy.resize(kept);
    p.slope.resize(kept);
    ForEach(kept, [&](size_t k) { p.slope[k] = DepthSlope(p, p.noisy[k]); });
}

// One a-trous level: 5x5 taps `step` pixels apart, over the noisy pixels.
void FilterLevel(Planes& p, int step, const DenoiseSettings& s) {
    const Taps taps(step);
    p.light_out.resize(p.noisy.size());
    p.variance_out.resize(p.noisy.size());
    ForEach(p.noisy.size(), [&](size_t k) {
        const std::uint32_t i = p.noisy[k];
        const Texel& a = p.px[i];
        // The variance the luminance weight uses, smoothed over 3x3 (SVGF): one pixel's own
        // estimate is itself noisy.
        float v_sum = 0, v_w = 0;
        ForTaps(
            p, i, kInner.dx, kInner.dy,
            [&](int t, const Texel& b) {
                v_sum += kInner.kernel[t] * b.variance;
                v_w += kInner.kernel[t];
            },
            9);
        const float inv_sigma = 1 / (s.sigma_luminance * std::sqrt(v_sum / v_w) + 1e-6f);
        const GeometryWeight weight(a, p.slope[k], taps.distance, s);
        Rgb sum = Rgb::Zero();
        float w_sum = 0, var_sum = 0;
        ForTaps(p, i, taps.dx, taps.dy, [&](int t, const Texel& b) {
            const Geometry g = weight(t, b);
            const float e = g.exponent + std::abs(a.lum - b.lum) * inv_sigma;
            if (g.normal <= 0 || e > 20) return;  // a weight under 2e-9
            const float w = taps.kernel[t] * g.normal * ExpNeg(e);
            sum += w * b.light;
            w_sum += w;
            var_sum += w * w * b.variance;
        });
        p.light_out[k] = sum / w_sum;  // the centre tap has weight kB3[2]^2 > 0
        p.variance_out[k] = var_sum / (w_sum * w_sum);
    });
    for (size_t k = 0; k < p.noisy.size(); ++k) {
        Texel& t = p.px[p.noisy[k]];
        t.light = p.light_out[k];
        t.lum = Luminance(t.light);
        t.variance = p.variance_out[k];
    }
}

}  // namespace

void DenoiseGuides::Resize(int w, int h) {
    width = w;
    height = h;
    const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
    albedo.resize(n);
    normal.resize(n);
    depth.resize(n);
    coverage.resize(n);
    variance.resize(n);
}

DenoiseStats Denoise(Image& image, const DenoiseGuides& g, const DenoiseSettings& s) {
    const size_t n = static_cast<size_t>(g.width) * static_cast<size_t>(g.height);
    if (image.width != g.width || image.height != g.height || g.albedo.size() != n ||
        g.normal.size() != n || g.depth.size() != n || g.coverage.size() != n ||
        g.variance.size() != n)
        throw core::InternalError(fmt::format("Denoise: a {}x{} image with {}x{} guides",
                                              image.width, image.height, g.width, g.height));
    thread_local Planes p;
    // The farthest tap: the coarsest level's (2 taps of 2^(passes-1)), at least the
    // variance estimate's 2 pixels.
    Demodulate(image, g, 2 << std::max(0, s.passes - 1), p);
    EstimateUnknownVariance(p, s);
    DropQuietPixels(p);
    DenoiseStats stats;
    stats.filtered_pixels = static_cast<long>(p.noisy.size());
    for (int level = 0; level < s.passes; ++level) FilterLevel(p, 1 << level, s);
    for (const std::uint32_t i : p.noisy) {
        const Rgb c = p.px[i].light.cwiseProduct(p.px[i].albedo);
        for (int k = 0; k < 3; ++k) image.rgb[3 * i + k] = c[k];
    }
    return stats;
}

}  // namespace mocapnav::render
