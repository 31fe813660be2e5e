#include "render/renderer.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/error.h"
#include "core/rng.h"
#include "core/stage.h"

namespace mocapnav::render {
namespace {

constexpr int kTile = 16;
constexpr int kLanes = 16;  // a 4x4 block of pixels
constexpr int kMaxSpp = 256;
constexpr float kPi = 3.14159265358979f;
constexpr float kEpsilon = 2e-4f;  // metres: shadow and AO rays start off the surface

// SplitMix64 per pixel: cheap to seed, statistically fine for a few dozen draws.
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

// One pixel's sampling plan: Latin-hypercube strata for the lens position, the sun disc and
// the sky direction, each dimension permuted independently so the pairs are decorrelated.
struct PixelPlan {
    PixelRng rng{0};
    std::uint8_t perm[3][kMaxSpp];
    void Init(std::uint64_t seed, int spp) {
        rng = PixelRng(seed);
        for (auto& p : perm) {
            for (int i = 0; i < spp; ++i) p[i] = static_cast<std::uint8_t>(i);
            for (int i = spp - 1; i > 0; --i) std::swap(p[i], p[rng.Below(i + 1)]);
        }
    }
};

void Basis(const Eigen::Vector3f& n, Eigen::Vector3f& t, Eigen::Vector3f& b) {
    // Frisvad / Duff et al. 2017 orthonormal basis, branch-free apart from the sign.
    const float sign = std::copysign(1.0f, n.z());
    const float a = -1.0f / (sign + n.z());
    const float c = n.x() * n.y() * a;
    t = Eigen::Vector3f(1.0f + sign * n.x() * n.x() * a, sign * c, -sign * n.x());
    b = Eigen::Vector3f(c, sign + n.y() * n.y() * a, -n.y());
}

Eigen::Vector3f CosineDirection(const Eigen::Vector3f& n, float u1, float u2) {
    const float r = std::sqrt(u1), phi = 2 * kPi * u2;
    Eigen::Vector3f t, b;
    Basis(n, t, b);
    return (r * std::cos(phi) * t + r * std::sin(phi) * b + std::sqrt(std::max(0.0f, 1 - u1)) * n)
        .normalized();
}

Rgb Gradient(const Rgb& horizon, const Rgb& zenith, float z) {
    const float t = std::clamp(z, 0.0f, 1.0f);
    return horizon + (zenith - horizon) * t;
}

struct Counters {
    std::uint64_t primary = 0, shadow = 0, ao = 0;
};

void RenderTile(const RenderWorld& world, const Camera& cam, const RenderSettings& s, int frame,
                int x0, int y0, Image& image, Counters& count) {
    RTCScene scene = world.scene();
    const int spp = std::clamp(s.spp, 1, kMaxSpp);
    const Lighting& L = s.lighting;
    const Eigen::Vector3f to_sun = L.to_sun.normalized();
    Eigen::Vector3f sun_t, sun_b;
    Basis(to_sun, sun_t, sun_b);
    const float sun_radius = std::tan(L.sun_angle_deg * kPi / 180.0f);
    const float inv_w = 1.0f / static_cast<float>(s.width),
                inv_h = 1.0f / static_cast<float>(s.height);
    const std::uint64_t frame_seed = core::HashCombine(s.seed, static_cast<std::uint64_t>(frame));

    RTCIntersectContext context;
    alignas(64) RTCRayHit16 primary;
    alignas(64) RTCRay16 shadow;
    alignas(64) int valid[kLanes], shade_valid[kLanes];
    PixelPlan plan[kLanes];
    Rgb sum[kLanes];
    Eigen::Vector3f point[kLanes], normal[kLanes];
    Rgb albedo[kLanes];

    for (int by = y0; by < std::min(y0 + kTile, s.height); by += 4) {
        for (int bx = x0; bx < std::min(x0 + kTile, s.width); bx += 4) {
            int active = 0;
            for (int l = 0; l < kLanes; ++l) {
                const int x = bx + (l & 3), y = by + (l >> 2);
                valid[l] = (x < s.width && y < s.height) ? -1 : 0;
                sum[l] = Rgb::Zero();
                if (!valid[l]) continue;
                ++active;
                plan[l].Init(core::HashCombine(frame_seed, static_cast<std::uint64_t>(y) * 65536u +
                                                               static_cast<std::uint64_t>(x)),
                             spp);
            }
            for (int sample = 0; sample < spp; ++sample) {
                // 1. Camera rays.
                for (int l = 0; l < kLanes; ++l) {
                    if (!valid[l]) continue;
                    PixelPlan& p = plan[l];
                    const float jx =
                        (static_cast<float>(sample) + p.rng.Next()) / static_cast<float>(spp);
                    const float jy = (static_cast<float>(p.perm[0][sample]) + p.rng.Next()) /
                                     static_cast<float>(spp);
                    const Eigen::Vector3f d =
                        cam.Direction((static_cast<float>(bx + (l & 3)) + jx) * inv_w,
                                      (static_cast<float>(by + (l >> 2)) + jy) * inv_h);
                    primary.ray.org_x[l] = cam.eye.x();
                    primary.ray.org_y[l] = cam.eye.y();
                    primary.ray.org_z[l] = cam.eye.z();
                    primary.ray.dir_x[l] = d.x();
                    primary.ray.dir_y[l] = d.y();
                    primary.ray.dir_z[l] = d.z();
                    primary.ray.tnear[l] = 0;
                    primary.ray.tfar[l] = 1e30f;
                    primary.ray.time[l] = 0;
                    primary.ray.mask[l] = ~0u;
                    primary.ray.id[l] = static_cast<unsigned>(l);
                    primary.ray.flags[l] = 0;
                    primary.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID;
                    primary.hit.instID[0][l] = RTC_INVALID_GEOMETRY_ID;
                }
                rtcInitIntersectContext(&context);
                rtcIntersect16(valid, scene, &context, &primary);
                count.primary += static_cast<std::uint64_t>(active);
                // 2. Surfaces: albedo, normal facing the viewer; misses see the sky.
                int shading = 0;
                for (int l = 0; l < kLanes; ++l) {
                    shade_valid[l] = 0;
                    if (!valid[l]) continue;
                    const Eigen::Vector3f d(primary.ray.dir_x[l], primary.ray.dir_y[l],
                                            primary.ray.dir_z[l]);
                    if (primary.hit.geomID[l] == RTC_INVALID_GEOMETRY_ID) {
                        sum[l] += Gradient(L.background_horizon, L.background_zenith, d.z());
                        continue;
                    }
                    Eigen::Vector3f n(primary.hit.Ng_x[l], primary.hit.Ng_y[l],
                                      primary.hit.Ng_z[l]);
                    n.normalize();
                    if (n.dot(d) > 0) n = -n;
                    const Eigen::Vector3f pt =
                        Eigen::Vector3f(primary.ray.org_x[l], primary.ray.org_y[l],
                                        primary.ray.org_z[l]) +
                        primary.ray.tfar[l] * d;
                    point[l] = pt + kEpsilon * n;
                    normal[l] = n;
                    albedo[l] = world.Albedo(primary.hit.instID[0][l], primary.hit.geomID[l],
                                             primary.hit.primID[l], pt);
                    shade_valid[l] = -1;
                    ++shading;
                }
                if (shading == 0) continue;
                // 3. Sun: one shadow ray a sample, towards a stratified point of the sun's disc.
                int lit[kLanes] = {};
                alignas(64) int sun_valid[kLanes];
                int sun_count = 0;
                Eigen::Vector3f sun_dir[kLanes];
                for (int l = 0; l < kLanes; ++l) {
                    sun_valid[l] = 0;
                    if (!shade_valid[l]) continue;
                    PixelPlan& p = plan[l];
                    Eigen::Vector3f ls = to_sun;
                    if (sun_radius > 0) {
                        const float u = (static_cast<float>(p.perm[1][sample]) + p.rng.Next()) /
                                        static_cast<float>(spp);
                        const float r = sun_radius * std::sqrt(u), phi = 2 * kPi * p.rng.Next();
                        ls = (to_sun + r * std::cos(phi) * sun_t + r * std::sin(phi) * sun_b)
                                 .normalized();
                    }
                    sun_dir[l] = ls;
                    if (normal[l].dot(ls) <= 0) continue;
                    lit[l] = 1;
                    if (!s.shadows) continue;
                    sun_valid[l] = -1;
                    ++sun_count;
                    shadow.org_x[l] = point[l].x();
                    shadow.org_y[l] = point[l].y();
                    shadow.org_z[l] = point[l].z();
                    shadow.dir_x[l] = ls.x();
                    shadow.dir_y[l] = ls.y();
                    shadow.dir_z[l] = ls.z();
                    shadow.tnear[l] = 0;
                    shadow.tfar[l] = 1e30f;
                    shadow.time[l] = 0;
                    shadow.mask[l] = ~0u;
                    shadow.id[l] = static_cast<unsigned>(l);
                    shadow.flags[l] = 0;
                }
                if (sun_count > 0) {
                    rtcInitIntersectContext(&context);
                    rtcOccluded16(sun_valid, scene, &context, &shadow);
                    count.shadow += static_cast<std::uint64_t>(sun_count);
                    for (int l = 0; l < kLanes; ++l) {
                        if (sun_valid[l] && shadow.tfar[l] < 0) lit[l] = 0;  // -inf: occluded
                    }
                }
                for (int l = 0; l < kLanes; ++l) {
                    if (shade_valid[l] && lit[l]) {
                        sum[l] += albedo[l] * (L.sun * normal[l].dot(sun_dir[l]));
                    }
                }
                // 4. Sky: cosine-weighted rays, occluded within ao_distance_m.
                if (L.sky <= 0) continue;
                const float ao_weight = L.sky / static_cast<float>(std::max(1, s.ao_per_sample));
                for (int k = 0; k < std::max(1, s.ao_per_sample); ++k) {
                    Eigen::Vector3f dir[kLanes];
                    for (int l = 0; l < kLanes; ++l) {
                        if (!shade_valid[l]) continue;
                        PixelPlan& p = plan[l];
                        const float u1 =
                            k == 0 ? (static_cast<float>(p.perm[2][sample]) + p.rng.Next()) /
                                         static_cast<float>(spp)
                                   : p.rng.Next();
                        dir[l] = CosineDirection(normal[l], u1, p.rng.Next());
                        shadow.org_x[l] = point[l].x();
                        shadow.org_y[l] = point[l].y();
                        shadow.org_z[l] = point[l].z();
                        shadow.dir_x[l] = dir[l].x();
                        shadow.dir_y[l] = dir[l].y();
                        shadow.dir_z[l] = dir[l].z();
                        shadow.tnear[l] = 0;
                        shadow.tfar[l] = L.ao_distance_m;
                        shadow.time[l] = 0;
                        shadow.mask[l] = ~0u;
                        shadow.id[l] = static_cast<unsigned>(l);
                        shadow.flags[l] = 0;
                    }
                    rtcInitIntersectContext(&context);
                    rtcOccluded16(shade_valid, scene, &context, &shadow);
                    count.ao += static_cast<std::uint64_t>(shading);
                    for (int l = 0; l < kLanes; ++l) {
                        if (!shade_valid[l] || shadow.tfar[l] < 0) continue;
                        sum[l] += ao_weight * albedo[l].cwiseProduct(Gradient(
                                                  L.sky_horizon, L.sky_zenith, dir[l].z()));
                    }
                }
            }
            const float inv_spp = 1.0f / static_cast<float>(spp);
            for (int l = 0; l < kLanes; ++l) {
                if (!valid[l]) continue;
                float* px = image.Pixel(bx + (l & 3), by + (l >> 2));
                for (int c = 0; c < 3; ++c) px[c] = sum[l][c] * inv_spp;
            }
        }
    }
}

}  // namespace

Image RenderFrame(const RenderWorld& world, const Camera& camera, const RenderSettings& s,
                  int frame, RenderStats* stats) {
    if (s.width <= 0 || s.height <= 0 || s.width > 16384 || s.height > 16384)
        throw core::InputError(
            fmt::format("image size {}x{}: expected 1 to 16384 pixels a side", s.width, s.height));
    const core::Stopwatch watch;
    Image image(s.width, s.height);
    const int tiles_x = (s.width + kTile - 1) / kTile, tiles_y = (s.height + kTile - 1) / kTile;
    std::atomic<std::uint64_t> primary{0}, shadow{0}, ao{0};
    tbb::parallel_for(tbb::blocked_range<int>(0, tiles_x * tiles_y),
                      [&](const tbb::blocked_range<int>& r) {
                          Counters c;
                          for (int t = r.begin(); t != r.end(); ++t) {
                              RenderTile(world, camera, s, frame, (t % tiles_x) * kTile,
                                         (t / tiles_x) * kTile, image, c);
                          }
                          primary += c.primary;
                          shadow += c.shadow;
                          ao += c.ao;
                      });
    world.device().Check("rendering a frame");
    if (stats) {
        stats->primary_rays = primary;
        stats->shadow_rays = shadow;
        stats->ao_rays = ao;
        stats->seconds = watch.Elapsed();
    }
    return image;
}

}  // namespace mocapnav::render
