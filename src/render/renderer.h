#pragma once
// The integrator: Lambert surfaces lit by a sun (hard or soft shadows) and a sky seen through
// ambient occlusion, anti-aliased by stratified supersampling. Tiles of 16x16 pixels are
// shaded in parallel (TBB) as 4x4 packets of 16 rays (rtcIntersect16 / rtcOccluded16). Every
// pixel draws from its own random stream hashed from (seed, frame, pixel), so an image is
// identical whatever the thread count or the order tiles finish.

#include <cstdint>
#include <string_view>

#include "render/camera.h"
#include "render/cutaway.h"
#include "render/image.h"
#include "render/render_world.h"

namespace mocapnav::render {

struct Lighting {
    Eigen::Vector3f to_sun = Eigen::Vector3f(-0.45f, -0.55f, 0.70f);  // towards the sun
    // Sun radiance scale: a white Lambert surface facing the sun, unshadowed and with no
    // sky, shades to exactly this linear value.
    float sun = 0.85f;
    float sun_angle_deg = 0;  // angular radius of the sun: 0 gives hard shadows
    Rgb sky_zenith{0.42f, 0.50f, 0.62f}, sky_horizon{0.62f, 0.64f, 0.66f};
    float sky = 1;            // scale of the sky's light (0: sun only)
    float ao_distance_m = 2;  // occluders farther than this do not darken the sky light
    Rgb background_zenith{0.50f, 0.62f, 0.80f}, background_horizon{0.84f, 0.87f, 0.90f};
    // The sun as the camera sees it: a bright disc of angular radius max(sun_angle_deg, 0.5)
    // with a glow around it, over the background gradient (0: none).
    float sun_disc = 4, sun_glow = 0.35f;
};

// full: every ray against the whole scene, every frame. cached: the static surfaces' sun and
// sky light from a cache built once per world (lighting_cache.h), and per frame only the rays
// that can meet the moving shapes (culled by their bounds), traced against them alone.
enum class RenderMode { kCached, kFull };
std::string_view RenderModeName(RenderMode mode);
// Parses "cached" or "full"; false when it is neither.
bool ParseRenderMode(std::string_view name, RenderMode& mode);

struct RenderSettings {
    RenderMode mode = RenderMode::kCached;
    int width = 1280, height = 720;
    int spp = 4;            // camera samples a pixel (stratified)
    int ao_per_sample = 1;  // sky (AO) rays per camera sample
    bool shadows = true;
    std::uint64_t seed = 1;
    Lighting lighting;
    // Cached mode, a camera that stays put over a sequence's frames (side, top,
    // three-quarter): what it sees of the static world is rendered once (with frame 0's
    // samples), and later frames copy every pixel nothing moving can have changed.
    bool fixed_camera = false;
    float cache_texel_m = 0.02f;  // cached mode: texel spacing of the static lighting
    int cache_samples = 64;       // cached mode: rays a texel for each of sun and sky
    // Edge-aware denoising of the pixels whose samples drew random rays (denoiser.h),
    // guided by each pixel's albedo, normal, depth and noise.
    bool denoise = false;
    // A porthole cut through the obstacles in front of the character (cutaway.h).
    Cutaway cutaway;
};

struct RenderStats {
    // character_rays: the cached mode's rays against the moving shapes (and the static
    // checks they need); cache_rays: those that built the static lighting cache.
    std::uint64_t primary_rays = 0, shadow_rays = 0, ao_rays = 0, character_rays = 0,
                  cache_rays = 0;
    double seconds = 0;  // the frame's wall time, cache build included
    // Where it went: wall seconds split by the share of thread time each phase took
    // (primary: camera rays and shading; shadow: sun rays; sky: sky rays; character: the
    // cached mode's rays against the moving shapes), and the cache build.
    double primary_s = 0, shadow_s = 0, sky_s = 0, character_s = 0, cache_build_s = 0,
           denoise_s = 0;
    std::uint64_t rays() const { return primary_rays + shadow_rays + ao_rays + character_rays; }
    void Add(const RenderStats& o);
    double rays_per_second() const {
        return seconds > 0 ? static_cast<double>(rays()) / seconds : 0;
    }
};

// Renders one frame of the world as it is now. `frame` only selects the random streams.
// With `standard_error`, also the standard error of every pixel's mean in 8-bit sRGB steps
// (needs spp >= 2): what `mocapnav compare` tests a difference against (noise-aware mode).
Image RenderFrame(const RenderWorld& world, const Camera& camera, const RenderSettings& settings,
                  int frame, RenderStats* stats = nullptr, Image* standard_error = nullptr);

}  // namespace mocapnav::render
