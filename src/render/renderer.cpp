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

// d sRGB / d linear at v (clamped to [0, 1], as LinearToSrgb clamps).
float SrgbSlope(float v) {
    v = std::clamp(v, 0.0f, 1.0f);
    return v <= 0.0031308f ? 12.92f : (1.055f / 2.4f) * std::pow(v, 1 / 2.4f - 1);
}

Rgb Gradient(const Rgb& horizon, const Rgb& zenith, float z) {
    const float t = std::clamp(z, 0.0f, 1.0f);
    return horizon + (zenith - horizon) * t;
}

struct Counters {
    std::uint64_t primary = 0, shadow = 0, ao = 0;
};

// A lane of a 16-wide packet that carries no ray still has to hold a valid one: on AVX2 CPUs
// Embree splits the packet into 8-wide halves and asserts on every lane it finds (Debian's
// build keeps its asserts). Packets are therefore value-initialised (all lanes: origin 0,
// direction 0, tnear = tfar = 0, which Embree accepts), and only finite rays are written.
void SetRay(RTCRay16& r, int l, const Eigen::Vector3f& org, const Eigen::Vector3f& dir,
            float tfar) {
    r.org_x[l] = org.x();
    r.org_y[l] = org.y();
    r.org_z[l] = org.z();
    r.dir_x[l] = dir.x();
    r.dir_y[l] = dir.y();
    r.dir_z[l] = dir.z();
    r.tnear[l] = 0;
    r.tfar[l] = tfar;
    r.time[l] = 0;
    r.mask[l] = ~0u;
    r.id[l] = static_cast<unsigned>(l);
    r.flags[l] = 0;
}

// The geometric normal at a hit, facing the viewer. A degenerate triangle's normal (zero or
// not finite) falls back to facing the ray, so no NaN reaches a secondary ray.
Eigen::Vector3f FacingNormal(const RTCHit16& hit, int l, const Eigen::Vector3f& d) {
    Eigen::Vector3f n(hit.Ng_x[l], hit.Ng_y[l], hit.Ng_z[l]);
    const float len = n.norm();
    if (!(len > 1e-20f) || !std::isfinite(len)) return -d;
    n /= len;
    return n.dot(d) > 0 ? -n : n;
}

// Shades one 4x4 block of pixels, one camera sample at a time: camera rays, surfaces, the
// sun's shadow rays, then the sky's occlusion rays, each as one packet.
class PacketIntegrator {
  public:
    PacketIntegrator(const RenderWorld& world, const Camera& cam, const RenderSettings& s,
                     int frame)
        : world_(world),
          cam_(cam),
          s_(s),
          L_(s.lighting),
          spp_(std::clamp(s.spp, 1, kMaxSpp)),
          to_sun_(L_.to_sun.normalized()),
          sun_radius_(std::tan(L_.sun_angle_deg * kPi / 180.0f)),
          frame_seed_(core::HashCombine(s.seed, static_cast<std::uint64_t>(frame))) {
        Basis(to_sun_, sun_t_, sun_b_);
    }

    void RenderBlock(int bx, int by, Image& image, Image* standard_error, Counters& count) {
        Begin(bx, by);
        for (int sample = 0; sample < spp_; ++sample) {
            if (standard_error)
                for (int l = 0; l < kLanes; ++l) before_[l] = sum_[l];
            count.primary += TraceCamera(sample);
            if (ShadeHits() > 0) {
                count.shadow += TraceSun(sample);
                count.ao += TraceSky(sample);
            }
            if (standard_error)
                for (int l = 0; l < kLanes; ++l) sum_sq_[l] += (sum_[l] - before_[l]).cwiseAbs2();
        }
        const float inv_spp = 1.0f / static_cast<float>(spp_);
        for (int l = 0; l < kLanes; ++l) {
            if (!valid_[l]) continue;
            const int x = bx_ + (l & 3), y = by_ + (l >> 2);
            float* px = image.Pixel(x, y);
            for (int c = 0; c < 3; ++c) px[c] = sum_[l][c] * inv_spp;
            if (standard_error) WriteStandardError(l, px, standard_error->Pixel(x, y));
        }
    }

  private:
    // The standard error of the pixel's mean, in 8-bit sRGB steps (the unit compare tests
    // differences in): the sample variance over spp, through the sRGB curve's slope at the
    // mean (the delta method).
    void WriteStandardError(int l, const float* mean, float* out) const {
        const float n = static_cast<float>(spp_);
        for (int c = 0; c < 3; ++c) {
            const float var = std::max(0.0f, (sum_sq_[l][c] - n * mean[c] * mean[c]) / (n - 1));
            out[c] = 255 * SrgbSlope(mean[c]) * std::sqrt(var / n);
        }
    }

    float Stratum(int dim, int sample, PixelPlan& p) const {
        return (static_cast<float>(p.perm[dim][sample]) + p.rng.Next()) / static_cast<float>(spp_);
    }

    void Begin(int bx, int by) {
        bx_ = bx;
        by_ = by;
        for (int l = 0; l < kLanes; ++l) {
            const int x = bx + (l & 3), y = by + (l >> 2);
            valid_[l] = (x < s_.width && y < s_.height) ? -1 : 0;
            sum_[l] = Rgb::Zero();
            sum_sq_[l] = Rgb::Zero();
            if (!valid_[l]) continue;
            plan_[l].Init(core::HashCombine(frame_seed_, static_cast<std::uint64_t>(y) * 65536u +
                                                             static_cast<std::uint64_t>(x)),
                          spp_);
        }
    }

    int TraceCamera(int sample) {
        const float inv_w = 1.0f / static_cast<float>(s_.width),
                    inv_h = 1.0f / static_cast<float>(s_.height);
        int active = 0;
        for (int l = 0; l < kLanes; ++l) {
            primary_.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID;
            primary_.hit.instID[0][l] = RTC_INVALID_GEOMETRY_ID;
            if (!valid_[l]) continue;
            PixelPlan& p = plan_[l];
            const float jx = (static_cast<float>(sample) + p.rng.Next()) / static_cast<float>(spp_);
            const float jy = Stratum(0, sample, p);
            dir_[l] = cam_.Direction((static_cast<float>(bx_ + (l & 3)) + jx) * inv_w,
                                     (static_cast<float>(by_ + (l >> 2)) + jy) * inv_h);
            SetRay(primary_.ray, l, cam_.eye, dir_[l], 1e30f);
            ++active;
        }
        rtcInitIntersectContext(&context_);
        rtcIntersect16(valid_, world_.scene(), &context_, &primary_);
        return active;
    }

    // Surfaces: albedo, normal facing the viewer; misses see the sky. Returns the hits.
    int ShadeHits() {
        int shading = 0;
        for (int l = 0; l < kLanes; ++l) {
            shade_[l] = 0;
            if (!valid_[l]) continue;
            const Eigen::Vector3f& d = dir_[l];
            if (primary_.hit.geomID[l] == RTC_INVALID_GEOMETRY_ID) {
                sum_[l] += Gradient(L_.background_horizon, L_.background_zenith, d.z());
                continue;
            }
            const Eigen::Vector3f n = FacingNormal(primary_.hit, l, d);
            const Eigen::Vector3f pt = cam_.eye + primary_.ray.tfar[l] * d;
            point_[l] = pt + kEpsilon * n;
            normal_[l] = n;
            albedo_[l] = world_.Albedo(primary_.hit.instID[0][l], primary_.hit.geomID[l],
                                       primary_.hit.primID[l], pt);
            shade_[l] = -1;
            ++shading;
        }
        shading_ = shading;
        return shading;
    }

    // Sun: one shadow ray a sample, towards a stratified point of the sun's disc.
    int TraceSun(int sample) {
        alignas(64) int sun_valid[kLanes] = {};
        bool lit[kLanes] = {};
        Eigen::Vector3f sun_dir[kLanes];
        int count = 0;
        for (int l = 0; l < kLanes; ++l) {
            if (!shade_[l]) continue;
            PixelPlan& p = plan_[l];
            Eigen::Vector3f ls = to_sun_;
            if (sun_radius_ > 0) {
                const float r = sun_radius_ * std::sqrt(Stratum(1, sample, p));
                const float phi = 2 * kPi * p.rng.Next();
                ls = (to_sun_ + r * std::cos(phi) * sun_t_ + r * std::sin(phi) * sun_b_)
                         .normalized();
            }
            sun_dir[l] = ls;
            if (normal_[l].dot(ls) <= 0) continue;
            lit[l] = true;
            if (!s_.shadows) continue;
            sun_valid[l] = -1;
            ++count;
            SetRay(shadow_, l, point_[l], ls, 1e30f);
        }
        if (count > 0) {
            rtcInitIntersectContext(&context_);
            rtcOccluded16(sun_valid, world_.scene(), &context_, &shadow_);
            for (int l = 0; l < kLanes; ++l)
                if (sun_valid[l] && shadow_.tfar[l] < 0) lit[l] = false;  // -inf: occluded
        }
        for (int l = 0; l < kLanes; ++l)
            if (lit[l]) sum_[l] += albedo_[l] * (L_.sun * normal_[l].dot(sun_dir[l]));
        return count;
    }

    // Sky: cosine-weighted rays, occluded within ao_distance_m.
    int TraceSky(int sample) {
        if (L_.sky <= 0) return 0;
        const int rays = std::max(1, s_.ao_per_sample);
        const float weight = L_.sky / static_cast<float>(rays);
        Eigen::Vector3f dir[kLanes];
        for (int k = 0; k < rays; ++k) {
            for (int l = 0; l < kLanes; ++l) {
                if (!shade_[l]) continue;
                PixelPlan& p = plan_[l];
                const float u1 = k == 0 ? Stratum(2, sample, p) : p.rng.Next();
                dir[l] = CosineDirection(normal_[l], u1, p.rng.Next());
                SetRay(shadow_, l, point_[l], dir[l], L_.ao_distance_m);
            }
            rtcInitIntersectContext(&context_);
            rtcOccluded16(shade_, world_.scene(), &context_, &shadow_);
            for (int l = 0; l < kLanes; ++l) {
                if (!shade_[l] || shadow_.tfar[l] < 0) continue;
                sum_[l] += weight * albedo_[l].cwiseProduct(
                                        Gradient(L_.sky_horizon, L_.sky_zenith, dir[l].z()));
            }
        }
        return rays * shading_;
    }

    const RenderWorld& world_;
    const Camera& cam_;
    const RenderSettings& s_;
    const Lighting& L_;
    const int spp_;
    const Eigen::Vector3f to_sun_;
    const float sun_radius_;
    const std::uint64_t frame_seed_;
    Eigen::Vector3f sun_t_, sun_b_;

    RTCIntersectContext context_{};
    alignas(64) RTCRayHit16 primary_{};
    alignas(64) RTCRay16 shadow_{};
    alignas(64) int valid_[kLanes] = {};
    alignas(64) int shade_[kLanes] = {};
    int bx_ = 0, by_ = 0, shading_ = 0;
    PixelPlan plan_[kLanes];
    Rgb sum_[kLanes], sum_sq_[kLanes], before_[kLanes], albedo_[kLanes];
    Eigen::Vector3f dir_[kLanes], point_[kLanes], normal_[kLanes];
};

void RenderTile(const RenderWorld& world, const Camera& cam, const RenderSettings& s, int frame,
                int x0, int y0, Image& image, Image* standard_error, Counters& count) {
    PacketIntegrator integrator(world, cam, s, frame);
    for (int by = y0; by < std::min(y0 + kTile, s.height); by += 4)
        for (int bx = x0; bx < std::min(x0 + kTile, s.width); bx += 4)
            integrator.RenderBlock(bx, by, image, standard_error, count);
}

}  // namespace

Image RenderFrame(const RenderWorld& world, const Camera& camera, const RenderSettings& s,
                  int frame, RenderStats* stats, Image* standard_error) {
    if (s.width <= 0 || s.height <= 0 || s.width > 16384 || s.height > 16384)
        throw core::InputError(
            fmt::format("image size {}x{}: expected 1 to 16384 pixels a side", s.width, s.height));
    // Every camera ray starts at the eye along a mix of these: they must be finite.
    if (!camera.eye.allFinite() || !camera.forward.allFinite() || !camera.right.allFinite() ||
        !camera.up.allFinite() || camera.forward.squaredNorm() < 0.5f ||
        !std::isfinite(camera.tan_half_vfov) || !std::isfinite(camera.aspect))
        throw core::InputError("the camera has a NaN, infinite or zero axis (eye at the target?)");
    if (standard_error && s.spp < 2)
        throw core::InputError(
            fmt::format("a variance image needs 2 or more samples a pixel (spp is {})", s.spp));
    const core::Stopwatch watch;
    Image image(s.width, s.height);
    if (standard_error) *standard_error = Image(s.width, s.height);
    const int tiles_x = (s.width + kTile - 1) / kTile, tiles_y = (s.height + kTile - 1) / kTile;
    std::atomic<std::uint64_t> primary{0}, shadow{0}, ao{0};
    tbb::parallel_for(tbb::blocked_range<int>(0, tiles_x * tiles_y),
                      [&](const tbb::blocked_range<int>& r) {
                          Counters c;
                          for (int t = r.begin(); t != r.end(); ++t) {
                              RenderTile(world, camera, s, frame, (t % tiles_x) * kTile,
                                         (t / tiles_x) * kTile, image, standard_error, c);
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
