#pragma once
// Sampling helpers shared by the renderer and its static lighting cache (internal to render):
// a per-pixel random stream, an orthonormal basis, cosine-weighted directions and the sky's
// gradient, so both estimate the same integrals the same way.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "render/shapes.h"

namespace mocapnav::render::sampling {

inline constexpr float kPi = 3.14159265358979f;
inline constexpr float kEpsilon = 2e-4f;  // metres: shadow and AO rays start off the surface

// SplitMix64: cheap to seed, statistically fine for a few dozen draws.
class PixelRng {
  public:
    explicit PixelRng(std::uint64_t seed) : state_(seed) {}
    float Next() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        z ^= z >> 31;
        return static_cast<float>(z >> 40) * (1.0f / 16777216.0f);
    }
    int Below(int n) { return std::min(n - 1, static_cast<int>(Next() * static_cast<float>(n))); }

  private:
    std::uint64_t state_;
};

// Frisvad / Duff et al. 2017 orthonormal basis, branch-free apart from the sign.
inline void Basis(const Eigen::Vector3f& n, Eigen::Vector3f& t, Eigen::Vector3f& b) {
    const float sign = std::copysign(1.0f, n.z());
    const float a = -1.0f / (sign + n.z());
    const float c = n.x() * n.y() * a;
    t = Eigen::Vector3f(1.0f + sign * n.x() * n.x() * a, sign * c, -sign * n.x());
    b = Eigen::Vector3f(c, sign + n.y() * n.y() * a, -n.y());
}

inline Eigen::Vector3f CosineDirection(const Eigen::Vector3f& n, float u1, float u2) {
    const float r = std::sqrt(u1), phi = 2 * kPi * u2;
    Eigen::Vector3f t, b;
    Basis(n, t, b);
    return (r * std::cos(phi) * t + r * std::sin(phi) * b + std::sqrt(std::max(0.0f, 1 - u1)) * n)
        .normalized();
}

// A point of the sun's disc (angular radius atan(radius)) from two uniforms, u1 stratified.
inline Eigen::Vector3f SunDirection(const Eigen::Vector3f& to_sun, const Eigen::Vector3f& t,
                                    const Eigen::Vector3f& b, float radius, float u1, float u2) {
    if (radius <= 0) return to_sun;
    const float r = radius * std::sqrt(u1), phi = 2 * kPi * u2;
    return (to_sun + r * std::cos(phi) * t + r * std::sin(phi) * b).normalized();
}

inline Rgb Gradient(const Rgb& horizon, const Rgb& zenith, float z) {
    const float t = std::clamp(z, 0.0f, 1.0f);
    return horizon + (zenith - horizon) * t;
}

}  // namespace mocapnav::render::sampling
