#include "compare/flip.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>

#include <fmt/format.h>

#include "core/error.h"

namespace mocapnav::compare {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kQc = 0.7f, kQf = 0.5f, kPc = 0.4f, kPt = 0.95f, kGw = 0.082f;
// D65 white: XYZ of linear RGB (1, 1, 1).
constexpr float kXn = 0.950428545f, kYn = 1.0f, kZn = 1.088900371f;

using Plane = std::vector<float>;

struct Image3 {
    int w = 0, h = 0;
    std::array<Plane, 3> c;  // three planes
};

float SrgbToLinear(float v) {
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

// RGB -> XYZ -> YCxCz (linearised CIELAB: no cube root), per pixel.
Image3 ToYCxCz(const Rgb8Image& img) {
    static const std::array<float, 256> lut = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i) t[static_cast<size_t>(i)] = SrgbToLinear(i / 255.0f);
        return t;
    }();
    Image3 out{img.width, img.height, {}};
    const size_t n = static_cast<size_t>(img.width) * static_cast<size_t>(img.height);
    for (auto& p : out.c) p.resize(n);
    for (size_t i = 0; i < n; ++i) {
        const float r = lut[img.rgb[3 * i]], g = lut[img.rgb[3 * i + 1]],
                    b = lut[img.rgb[3 * i + 2]];
        const float x = 0.4124564f * r + 0.3575761f * g + 0.1804375f * b;
        const float y = 0.2126729f * r + 0.7151522f * g + 0.0721750f * b;
        const float z = 0.0193339f * r + 0.1191920f * g + 0.9503041f * b;
        out.c[0][i] = 116 * y / kYn - 16;
        out.c[1][i] = 500 * (x / kXn - y / kYn);
        out.c[2][i] = 200 * (y / kYn - z / kZn);
    }
    return out;
}

// One separable pass with clamped borders: along rows (horizontal) or columns.
void Convolve(const Plane& in, Plane& out, int w, int h, const std::vector<float>& k,
              bool horizontal) {
    const int r = static_cast<int>(k.size() / 2);
    out.assign(in.size(), 0.0f);
    if (horizontal) {
        std::vector<float> row(static_cast<size_t>(w + 2 * r));
        for (int y = 0; y < h; ++y) {
            const float* src = in.data() + static_cast<size_t>(y) * static_cast<size_t>(w);
            for (int x = -r; x < w + r; ++x)
                row[static_cast<size_t>(x + r)] = src[std::clamp(x, 0, w - 1)];
            float* dst = out.data() + static_cast<size_t>(y) * static_cast<size_t>(w);
            // Taps outside, pixels inside: the inner loop vectorises.
            for (size_t t = 0; t < k.size(); ++t) {
                const float kt = k[t];
                const float* __restrict s = row.data() + t;
                float* __restrict d = dst;
                for (int x = 0; x < w; ++x) d[x] += kt * s[x];
            }
        }
        return;
    }
    for (int y = 0; y < h; ++y) {
        float* dst = out.data() + static_cast<size_t>(y) * static_cast<size_t>(w);
        for (size_t t = 0; t < k.size(); ++t) {
            const int sy = std::clamp(y + static_cast<int>(t) - r, 0, h - 1);
            const float kt = k[t];
            const float* __restrict s =
                in.data() + static_cast<size_t>(sy) * static_cast<size_t>(w);
            float* __restrict d = dst;
            for (int x = 0; x < w; ++x) d[x] += kt * s[x];
        }
    }
}

Plane Separable(const Plane& in, int w, int h, const std::vector<float>& kx,
                const std::vector<float>& ky) {
    Plane tmp, out;
    Convolve(in, tmp, w, h, kx, true);
    Convolve(tmp, out, w, h, ky, false);
    return out;
}

// The contrast sensitivity filters of the three opponent channels, each a sum of one or two
// Gaussians a sqrt(pi / b) exp(-pi^2 r^2 / b) (r in degrees), normalised to sum 1.
struct CsfTerm {
    float weight;
    std::vector<float> g;  // 1D factor
};

std::array<std::vector<CsfTerm>, 3> CsfFilters(double ppd) {
    const float params[3][4] = {
        {1, 0.0047f, 0, 1e-5f}, {1, 0.0053f, 0, 1e-5f}, {34.1f, 0.04f, 13.5f, 0.025f}};
    const int radius = static_cast<int>(
        std::ceil(3 * std::sqrt(0.04 / (2 * std::pow(static_cast<double>(kPi), 2))) * ppd));
    const float dx = static_cast<float>(1 / ppd);
    std::array<std::vector<CsfTerm>, 3> out;
    for (int ch = 0; ch < 3; ++ch) {
        float total = 0;
        for (int term = 0; term < 2; ++term) {
            const float a = params[ch][2 * term], b = params[ch][2 * term + 1];
            if (a == 0) continue;
            CsfTerm t{a * std::sqrt(kPi / b), {}};
            float sum = 0;
            for (int i = -radius; i <= radius; ++i) {
                const float x = static_cast<float>(i) * dx;
                t.g.push_back(std::exp(-kPi * kPi * x * x / b));
                sum += t.g.back();
            }
            // The narrow Gaussians share the widest one's radius in the paper; their taps
            // beyond 1e-6 of the peak change no error by more than about 1e-6, and skipping
            // them halves the filtering.
            size_t cut = 0;
            while (2 * cut + 1 < t.g.size() && t.g[cut] < 1e-6f) ++cut;
            for (size_t i = 0; i < cut; ++i) sum -= t.g[i] + t.g[t.g.size() - 1 - i];
            t.g = std::vector<float>(t.g.begin() + static_cast<long>(cut),
                                     t.g.end() - static_cast<long>(cut));
            total += t.weight * sum * sum;
            out[static_cast<size_t>(ch)].push_back(std::move(t));
        }
        for (CsfTerm& t : out[static_cast<size_t>(ch)]) t.weight /= total;
    }
    return out;
}

Image3 FilterCsf(const Image3& in, const std::array<std::vector<CsfTerm>, 3>& csf) {
    Image3 out{in.w, in.h, {}};
    for (size_t ch = 0; ch < 3; ++ch) {
        out.c[ch].assign(in.c[ch].size(), 0.0f);
        for (const CsfTerm& t : csf[ch]) {
            const Plane f = Separable(in.c[ch], in.w, in.h, t.g, t.g);
            for (size_t i = 0; i < f.size(); ++i) out.c[ch][i] += t.weight * f[i];
        }
    }
    return out;
}

// Cube root of t > 0 to float precision: an exponent-thirding first guess and two Newton
// steps (libm's cbrtf was a tenth of the time).
float Cbrt(float t) {
    std::uint32_t bits;
    std::memcpy(&bits, &t, sizeof bits);
    bits = bits / 3 + 709921077u;
    float y;
    std::memcpy(&y, &bits, sizeof y);
    y = y - (y * y * y - t) / (3 * y * y);
    return y - (y * y * y - t) / (3 * y * y);
}

float LabF(float t) {
    constexpr float d = 6.0f / 29.0f;
    return t > d * d * d ? Cbrt(t) : t / (3 * d * d) + 4.0f / 29.0f;
}

// Linear RGB (clamped) -> Hunt-adjusted L*a*b*.
std::array<float, 3> HuntLab(float r, float g, float b) {
    r = std::clamp(r, 0.0f, 1.0f);
    g = std::clamp(g, 0.0f, 1.0f);
    b = std::clamp(b, 0.0f, 1.0f);
    const float x = 0.4124564f * r + 0.3575761f * g + 0.1804375f * b;
    const float y = 0.2126729f * r + 0.7151522f * g + 0.0721750f * b;
    const float z = 0.0193339f * r + 0.1191920f * g + 0.9503041f * b;
    const float fx = LabF(x / kXn), fy = LabF(y / kYn), fz = LabF(z / kZn);
    const float L = 116 * fy - 16;
    return {L, 0.01f * L * 500 * (fx - fy), 0.01f * L * 200 * (fy - fz)};
}

std::array<float, 3> YCxCzToLinearRgb(float yy, float cx, float cz) {
    const float y = (yy + 16) / 116 * kYn;
    const float x = (cx / 500 + y / kYn) * kXn;
    const float z = (y / kYn - cz / 200) * kZn;
    return {3.2404542f * x - 1.5371385f * y - 0.4985314f * z,
            -0.9692660f * x + 1.8760108f * y + 0.0415560f * z,
            0.0556434f * x - 0.2040259f * y + 1.0572252f * z};
}

float HyAb(const std::array<float, 3>& p, const std::array<float, 3>& q) {
    const float da = p[1] - q[1], db = p[2] - q[2];
    return std::abs(p[0] - q[0]) + std::sqrt(da * da + db * db);
}

// Edge (first derivative) and point (second derivative) kernels of a Gaussian, 1D factors:
// their positive and negative parts each sum to +1 and -1 over the 2D kernel.
struct FeatureKernels {
    std::vector<float> gauss, edge, point;
};

FeatureKernels MakeFeatureKernels(double ppd) {
    const float sigma = static_cast<float>(0.5 * static_cast<double>(kGw) * ppd);
    const int radius = static_cast<int>(std::ceil(3 * sigma));
    FeatureKernels k;
    for (int i = -radius; i <= radius; ++i) {
        const float x = static_cast<float>(i), g = std::exp(-x * x / (2 * sigma * sigma));
        k.gauss.push_back(g);
        k.edge.push_back(-x * g);
        k.point.push_back((x * x / (sigma * sigma) - 1) * g);
    }
    const float gsum = std::accumulate(k.gauss.begin(), k.gauss.end(), 0.0f);
    for (std::vector<float>* v : {&k.edge, &k.point}) {
        float pos = 0, neg = 0;
        for (float w : *v) (w > 0 ? pos : neg) += w;
        for (float& w : *v) w /= (w > 0 ? pos : -neg) * gsum;
    }
    return k;
}

// |edge| and |point| responses of a luminance plane.
std::pair<Plane, Plane> Features(const Plane& lum, int w, int h, const FeatureKernels& k) {
    const Plane ex = Separable(lum, w, h, k.edge, k.gauss),
                px = Separable(lum, w, h, k.point, k.gauss);
    Plane smooth_x, ey, py;  // the x-smoothed plane serves both y derivatives
    Convolve(lum, smooth_x, w, h, k.gauss, true);
    Convolve(smooth_x, ey, w, h, k.edge, false);
    Convolve(smooth_x, py, w, h, k.point, false);
    Plane e(lum.size()), p(lum.size());
    for (size_t i = 0; i < lum.size(); ++i) {
        e[i] = std::sqrt(ex[i] * ex[i] + ey[i] * ey[i]);
        p[i] = std::sqrt(px[i] * px[i] + py[i] * py[i]);
    }
    return {e, p};
}

}  // namespace

std::vector<float> FlipErrorMap(const Rgb8Image& ref, const Rgb8Image& test,
                                const FlipSettings& s) {
    if (ref.width != test.width || ref.height != test.height)
        throw core::InputError(fmt::format("FLIP: frame sizes differ: {}x{} against {}x{}",
                                           ref.width, ref.height, test.width, test.height));
    const int w = ref.width, h = ref.height;
    const double ppd = s.pixels_per_degree;
    const Image3 yr = ToYCxCz(ref), yt = ToYCxCz(test);
    const auto csf = CsfFilters(ppd);
    const Image3 fr = FilterCsf(yr, csf), ft = FilterCsf(yt, csf);
    // The largest colour difference: green against blue.
    const float cmax = std::pow(HyAb(HuntLab(0, 1, 0), HuntLab(0, 0, 1)), kQc);
    const FeatureKernels fk = MakeFeatureKernels(ppd);
    Plane lr(yr.c[0].size()), lt(yt.c[0].size());
    for (size_t i = 0; i < lr.size(); ++i) {
        lr[i] = (yr.c[0][i] + 16) / 116;  // Y / Yn, in [0, 1]
        lt[i] = (yt.c[0][i] + 16) / 116;
    }
    const auto [er, pr] = Features(lr, w, h, fk);
    const auto [et, pt] = Features(lt, w, h, fk);
    std::vector<float> out(lr.size());
    for (size_t i = 0; i < out.size(); ++i) {
        const auto a = YCxCzToLinearRgb(fr.c[0][i], fr.c[1][i], fr.c[2][i]);
        const auto b = YCxCzToLinearRgb(ft.c[0][i], ft.c[1][i], ft.c[2][i]);
        float dc = std::pow(HyAb(HuntLab(a[0], a[1], a[2]), HuntLab(b[0], b[1], b[2])), kQc);
        dc = dc < kPc * cmax ? kPt / (kPc * cmax) * dc
                             : kPt + (dc - kPc * cmax) / (cmax - kPc * cmax) * (1 - kPt);
        static_assert(kQf == 0.5f);
        const float df =
            std::sqrt(std::max(std::abs(er[i] - et[i]), std::abs(pr[i] - pt[i])) / std::sqrt(2.0f));
        out[i] = std::pow(dc, 1 - df);
    }
    return out;
}

double MeanFlip(const Rgb8Image& ref, const Rgb8Image& test, const FlipSettings& s) {
    const std::vector<float> e = FlipErrorMap(ref, test, s);
    double sum = 0;
    for (float v : e) sum += static_cast<double>(v);
    return e.empty() ? 0 : sum / static_cast<double>(e.size());
}

}  // namespace mocapnav::compare
