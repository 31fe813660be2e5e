#pragma once
// A per-frame sequence averaged over a Gaussian of `sigma` frames, cut at `radius` frames and
// renormalized at the ends (so a constant stays constant there). The jump's progress along the
// path and the bend's depth profile are smoothed with it, and the running maxima of needs
// (the crawl's hip lift, the arms' turns away from obstacles). SmoothStep eases the IK's
// corrections in and out.

#include <algorithm>
#include <cmath>
#include <vector>

namespace mocapnav::anim {

// 3u^2 - 2u^3 of u clamped to [0, 1]: 0 and 1 with zero slope at both ends.
inline double SmoothStep(double u) {
    u = std::clamp(u, 0.0, 1.0);
    return u * u * (3 - 2 * u);
}

// A correction carried between two rests (a foot's plants, a crawl support's rests) that end
// at frame `from` with offset `o_out` and start at `to` with `o_in`, at frame k between them:
// `joined` (a short gap: one step), eased from one to the other across it; else eased out over
// `ease` frames after `from` and in over `ease` frames before `to`, zero between.
template <class Offset>
Offset CarriedOffset(int k, int from, int to, const Offset& o_out, const Offset& o_in, bool joined,
                     int ease) {
    if (joined)
        return Offset(o_out +
                      SmoothStep(static_cast<double>(k - from) / (to - from)) * (o_in - o_out));
    return Offset((1 - SmoothStep(static_cast<double>(k - from) / ease)) * o_out +
                  SmoothStep(static_cast<double>(k - (to - ease)) / ease) * o_in);
}

inline std::vector<double> GaussianSmooth(const std::vector<double>& x, int radius, double sigma) {
    const int n = static_cast<int>(x.size());
    std::vector<double> out(x.size());
    for (int i = 0; i < n; ++i) {
        double sum = 0, w_sum = 0;
        for (int j = std::max(0, i - radius); j <= std::min(n - 1, i + radius); ++j) {
            const double w = std::exp(-(j - i) * (j - i) / (2 * sigma * sigma));
            sum += w * x[static_cast<size_t>(j)];
            w_sum += w;
        }
        out[static_cast<size_t>(i)] = sum / w_sum;
    }
    return out;
}

// The largest of x over [i - radius, i + radius] at each i: a need held around where it arises,
// so that smoothing it afterwards still meets it there.
inline std::vector<double> RunningMax(const std::vector<double>& x, int radius) {
    const int n = static_cast<int>(x.size());
    std::vector<double> out(x.size());
    for (int i = 0; i < n; ++i) {
        const auto from = x.begin() + std::max(0, i - radius);
        const auto to = x.begin() + std::min(n - 1, i + radius) + 1;
        out[static_cast<size_t>(i)] = *std::max_element(from, to);
    }
    return out;
}

}  // namespace mocapnav::anim
