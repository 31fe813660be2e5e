#pragma once
// The renderer's integrator (internal to render): one 4x4 block of pixels shaded as packets
// of 16 rays, one camera sample at a time: camera rays, surfaces, the sun's shadow rays, then
// the sky's occlusion rays. With a lighting cache (cached mode) a static surface takes its
// sun and sky light from the cache and traces only the rays that meet the moving shapes'
// bounds, against the moving shapes alone: where one hits and the static scene leaves that
// ray open, the character's occlusion is subtracted, so the estimate stays the full
// render's (E[V_s V_c] = E[V_s] - E[V_s (1 - V_c)]).

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/error.h"
#include "core/rng.h"
#include "render/denoiser.h"
#include "render/lighting_cache.h"
#include "render/render_world.h"
#include "render/renderer.h"
#include "render/sampling.h"
#include "render/static_frame.h"

namespace mocapnav::render::detail {

using namespace sampling;

inline constexpr int kLanes = 16;  // a 4x4 block of pixels
inline constexpr int kMaxSpp = 256;

enum Phase { kPrimary, kShadow, kSky, kCharacter, kPhases };

struct Counters {
    std::uint64_t primary = 0, shadow = 0, ao = 0, character = 0;
    std::uint64_t ticks[kPhases] = {};
};

// What a frame does with a fixed camera's static frame: fills it (the static world alone,
// no character) or copies from it the pixels the moving shapes cannot have changed.
struct FrameReuse {
    const StaticFrame* from = nullptr;
    StaticFrame* build = nullptr;
    Eigen::AlignedBox2f screen;  // pixels (x, y) the moving shapes may cover
    bool whole = false;          // a shape reaches behind the camera: no pixel is clean
};

// Where a frame's pixels go: the image, and optionally each pixel's standard error and the
// denoiser's guides.
struct FrameTargets {
    Image* image = nullptr;
    Image* standard_error = nullptr;
    DenoiseGuides* guides = nullptr;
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

// Time-stamp counter ticks: cheap enough to read around every packet's phases.
std::uint64_t Ticks();
// Whether the ray o + t d, 0 <= t <= tfar, meets the box (slabs).
bool RayMeetsBox(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float tfar,
                 const Eigen::AlignedBox3f& box);
// Whether the slabs [a_k, b_k] (either order) along a ray, its box's faces' distances over
// its direction per axis, overlap within [0, tfar].
bool SlabsMeet(const Eigen::Array3f& a, const Eigen::Array3f& b, float tfar);
// 1 / d per axis (+-inf along an axis d is square to), for slab tests of many boxes. Divided
// here rather than by Eigen's inverse(), whose functor the attribute would not cover.
MOCAPNAV_MEANS_DIVISION_BY_ZERO
inline Eigen::Array3f InverseDirection(const Eigen::Vector3f& d) {
    return {1.0f / d.x(), 1.0f / d.y(), 1.0f / d.z()};
}
// Writes one lane's ray (see renderer.cpp on why unused lanes stay valid).
void SetRay(RTCRay16& r, int l, const Eigen::Vector3f& org, const Eigen::Vector3f& dir, float tfar);
// The geometric normal at a hit, facing the viewer (the ray's reverse if degenerate).
Eigen::Vector3f FacingNormal(const RTCHit16& hit, int l, const Eigen::Vector3f& d);

class PacketIntegrator {
  public:
    PacketIntegrator(const RenderWorld& world, const Camera& cam, const RenderSettings& s,
                     int frame, const StaticLightingCache* cache, const FrameReuse& reuse);

    void RenderBlock(int bx, int by, const FrameTargets& out, Counters& count);

  private:
    Rgb Background(const Eigen::Vector3f& d) const;
    static void Lap(Counters& count, Phase phase, std::uint64_t& since) {
        const std::uint64_t now = Ticks();
        count.ticks[phase] += now - since;
        since = now;
    }
    void WriteStandardError(int l, const float* mean, float* out) const;
    float Stratum(int dim, int sample, PixelPlan& p) const {
        return (static_cast<float>(p.perm[dim][sample]) + p.rng.Next()) / static_cast<float>(spp_);
    }
    bool Clean(int x, int y) const;
    int Begin(int bx, int by, const FrameTargets& out);
    void WriteGuides(int l, size_t i, DenoiseGuides& g) const;
    int TraceCamera(int sample);
    void CutAwayPacket();
    void CutAway(int l);
    Rgb HitAlbedo(int l, unsigned instance, const Eigen::Vector3f& pt,
                  const Eigen::Vector3f& n) const;
    void NearTheCharacter(int l);
    int ShadeHits();
    bool ShadeSurface(int l);
    // The shading normal of lane l's primary hit, on the side of its geometric one.
    Eigen::Vector3f SmoothNormal(unsigned instance, int l, const Eigen::Vector3f& geometric) const;
    void CharacterOccludes(int* candidates, float tfar, bool* takes, Counters& count);
    void TraceSun(int sample, Counters& count);
    void TraceSky(int sample, Counters& count);
    size_t Index(int x, int y) const {
        return static_cast<size_t>(y) * static_cast<size_t>(s_.width) + static_cast<size_t>(x);
    }

    const RenderWorld& world_;
    const FrameReuse& reuse_;
    const Camera& cam_;
    const RenderSettings& s_;
    const Lighting& L_;
    const StaticLightingCache* cache_;
    const int spp_;
    const Eigen::Vector3f to_sun_;
    const Eigen::Array3f inv_sun_ = InverseDirection(to_sun_);
    const float sun_radius_;
    const std::uint64_t frame_seed_;
    Eigen::Vector3f sun_t_, sun_b_;
    float sun_disc_cos_ = 1;
    float pixel_angle_ = 0;          // radians a pixel spans
    Eigen::AlignedBox3f character_;  // the moving shapes' bounds, a hair larger
    float half_diagonal_ = 0;

    RTCIntersectContext context_{};
    alignas(64) RTCRayHit16 primary_{};
    alignas(64) RTCRay16 shadow_{};
    alignas(64) int valid_[kLanes] = {};
    alignas(64) int shade_[kLanes] = {};
    bool cached_[kLanes] = {}, near_sky_[kLanes] = {}, near_sun_[kLanes] = {};
    bool cap_[kLanes] = {}, rim_[kLanes] = {};  // a cut face; the cutaway's rim
    Eigen::Vector2f screen_[kLanes];            // each lane's image point, [0, 1]^2
    // The denoiser's guides, summed over the samples: what they hit, the luminance moments,
    // and whether any sample drew a random ray (else the pixel has no noise to filter).
    bool moments_ = false, stochastic_[kLanes] = {};
    int hits_[kLanes] = {};
    float depth_sum_[kLanes] = {}, lum_sum_[kLanes] = {}, lum_sq_[kLanes] = {};
    Rgb albedo_sum_[kLanes];
    Eigen::Vector3f normal_sum_[kLanes];
    int bx_ = 0, by_ = 0, shading_ = 0;
    PixelPlan plan_[kLanes];
    Rgb sum_[kLanes], sum_sq_[kLanes], before_[kLanes], albedo_[kLanes];
    Eigen::Vector3f dir_[kLanes], point_[kLanes], normal_[kLanes], ray_dir_[kLanes];
    Eigen::AlignedBox3f hit_box_[kLanes];
};

}  // namespace mocapnav::render::detail
