#include "render/material.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <tuple>

namespace mocapnav::render {
namespace {

constexpr float kCreaseCos = 0.95f;  // faces turning by more than ~18 degrees form a crease

// A lattice point's value in [-1, 1] (integer hash: the same on every machine).
float Lattice(int x, int y, int z) {
    std::uint32_t h = static_cast<std::uint32_t>(x) * 0x8da6b343u ^
                      static_cast<std::uint32_t>(y) * 0xd8163841u ^
                      static_cast<std::uint32_t>(z) * 0xcb1ab31fu;
    h ^= h >> 15;
    h *= 0x2c1b3c6du;
    h ^= h >> 12;
    h *= 0x297a2d39u;
    h ^= h >> 15;
    return static_cast<float>(h & 0xffffu) * (2.0f / 65535.0f) - 1.0f;
}

float Smooth(float t) { return t * t * (3 - 2 * t); }

// Trilinear value noise with smoothstep weights, p in lattice units.
float ValueNoise(const Eigen::Vector3f& p) {
    const Eigen::Vector3f f = p.array().floor();
    const int x = static_cast<int>(f.x()), y = static_cast<int>(f.y()), z = static_cast<int>(f.z());
    const float u = Smooth(p.x() - f.x()), v = Smooth(p.y() - f.y()), w = Smooth(p.z() - f.z());
    const auto lerp = [](float a, float b, float t) { return a + (b - a) * t; };
    const float x00 = lerp(Lattice(x, y, z), Lattice(x + 1, y, z), u);
    const float x10 = lerp(Lattice(x, y + 1, z), Lattice(x + 1, y + 1, z), u);
    const float x01 = lerp(Lattice(x, y, z + 1), Lattice(x + 1, y, z + 1), u);
    const float x11 = lerp(Lattice(x, y + 1, z + 1), Lattice(x + 1, y + 1, z + 1), u);
    return lerp(lerp(x00, x10, v), lerp(x01, x11, v), w);
}

// A vertex position as a key, to 0.1 mm: meshes may repeat a corner per face.
std::tuple<long, long, long> Key(const Eigen::Vector3f& v) {
    return {std::lround(v.x() * 1e4f), std::lround(v.y() * 1e4f), std::lround(v.z() * 1e4f)};
}

}  // namespace

MeshCreases::MeshCreases(const Mesh& mesh) {
    const size_t n = mesh.triangles.size();
    mask_.assign(n, 0);
    edges_.resize(n);
    std::vector<Eigen::Vector3f> normal(n);
    using EdgeKey = std::pair<std::tuple<long, long, long>, std::tuple<long, long, long>>;
    std::map<EdgeKey, std::vector<std::pair<unsigned, int>>> sides;
    for (size_t t = 0; t < n; ++t) {
        const Eigen::Vector3i& tri = mesh.triangles[t];
        const Eigen::Vector3f& a = mesh.vertices[static_cast<size_t>(tri[0])];
        const Eigen::Vector3f& b = mesh.vertices[static_cast<size_t>(tri[1])];
        const Eigen::Vector3f& c = mesh.vertices[static_cast<size_t>(tri[2])];
        normal[t] = (b - a).cross(c - a).normalized();
        for (int e = 0; e < 3; ++e) {
            auto k0 = Key(mesh.vertices[static_cast<size_t>(tri[e])]);
            auto k1 = Key(mesh.vertices[static_cast<size_t>(tri[(e + 1) % 3])]);
            if (k1 < k0) std::swap(k0, k1);
            sides[{k0, k1}].push_back({static_cast<unsigned>(t), e});
        }
    }
    for (const auto& [key, list] : sides) {
        for (const auto& [t, e] : list) {
            bool crease = list.size() < 2;  // an open edge
            for (const auto& [u, f] : list)
                if (u != t && std::abs(normal[t].dot(normal[u])) < kCreaseCos) crease = true;
            if (!crease) continue;
            mask_[t] |= static_cast<unsigned char>(1u << e);
            const Eigen::Vector3i& tri = mesh.triangles[t];
            const Eigen::Vector3f& a = mesh.vertices[static_cast<size_t>(tri[e])];
            const Eigen::Vector3f& b = mesh.vertices[static_cast<size_t>(tri[(e + 1) % 3])];
            edges_[t].push_back({a, b - a});
        }
    }
}

float MeshCreases::Distance(unsigned t, const Eigen::Vector3f& p) const {
    float best = 1e30f;
    if (t >= edges_.size()) return best;
    for (const Edge& e : edges_[t]) {
        const float len2 = e.d.squaredNorm();
        const float s = len2 > 0 ? std::clamp((p - e.a).dot(e.d) / len2, 0.0f, 1.0f) : 0.0f;
        best = std::min(best, (p - e.a - s * e.d).norm());
    }
    return best;
}

float GrainNoise(const Eigen::Vector3f& p, float scale_m, float footprint_m, int octaves) {
    float sum = 0, amplitude = 0.5f, scale = scale_m, norm = 0;
    for (int o = 0; o < octaves; ++o, amplitude *= 0.5f, scale *= 0.5f) {
        // An octave finer than two footprints would alias: it fades out to its mean, 0.
        const float keep = footprint_m > 0 ? std::clamp(scale / footprint_m - 1, 0.0f, 1.0f) : 1;
        // An irrational-ish offset per octave keeps their lattices from lining up.
        sum += keep * amplitude *
               ValueNoise(p / scale + Eigen::Vector3f::Constant(17.31f * static_cast<float>(o)));
        norm += amplitude;
    }
    return norm > 0 ? sum / norm : 0;
}

Rgb MaterialAlbedo(const Rgb& base, const Material& m, const MeshCreases& creases, unsigned t,
                   const Eigen::Vector3f& p, float footprint_m) {
    float scale = 1;
    if (m.grain > 0) scale += m.grain * GrainNoise(p, m.grain_m, footprint_m);
    if (m.edge_wear > 0) {
        // The band's edge smoothed over the footprint (half a pixel each way): coverage of
        // the band, not a point sample of it.
        // The band runs edge_m each side of the crease; its share of the footprint's
        // [d - h, d + h] (half a pixel each way) is what the pixel sees of it.
        const float d = creases.Distance(t, p), h = std::max(0.5f * footprint_m, 1e-4f);
        const float band =
            std::max(0.0f, std::min(d + h, m.edge_m) - std::max(d - h, -m.edge_m)) / (2 * h);
        scale += m.edge_wear * band;
    }
    return (base * scale).cwiseMin(1.0f);
}

}  // namespace mocapnav::render
