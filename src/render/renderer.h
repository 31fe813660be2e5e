#pragma once
// The integrator: Lambert surfaces lit by a sun (hard or soft shadows) and a sky seen through
// ambient occlusion, anti-aliased by stratified supersampling. Tiles of 16x16 pixels are
// shaded in parallel (TBB) as 4x4 packets of 16 rays (rtcIntersect16 / rtcOccluded16). Every
// pixel draws from its own random stream hashed from (seed, frame, pixel), so an image is
// identical whatever the thread count or the order tiles finish.

#include <cstdint>

#include "render/camera.h"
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
};

struct RenderSettings {
    int width = 1280, height = 720;
    int spp = 4;            // camera samples a pixel (stratified)
    int ao_per_sample = 1;  // sky (AO) rays per camera sample
    bool shadows = true;
    std::uint64_t seed = 1;
    Lighting lighting;
};

struct RenderStats {
    std::uint64_t primary_rays = 0, shadow_rays = 0, ao_rays = 0;
    double seconds = 0;
    std::uint64_t rays() const { return primary_rays + shadow_rays + ao_rays; }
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
