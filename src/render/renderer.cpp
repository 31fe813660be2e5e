#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <mutex>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/error.h"
#include "core/stage.h"
#include "render/denoiser.h"
#include "render/lighting_cache.h"
#include "render/packet_integrator.h"
#include "render/static_frame.h"

namespace mocapnav::render {
namespace {

using detail::Counters;
using detail::FrameReuse;
using detail::FrameTargets;
using detail::kPhases;

constexpr int kTile = 16;

void RenderTile(const RenderWorld& world, const Camera& cam, const RenderSettings& s, int frame,
                const StaticLightingCache* cache, const FrameReuse& reuse, int x0, int y0,
                const FrameTargets& out, Counters& count) {
    detail::PacketIntegrator integrator(world, cam, s, frame, cache, reuse);
    for (int by = y0; by < std::min(y0 + kTile, s.height); by += 4)
        for (int bx = x0; bx < std::min(x0 + kTile, s.width); bx += 4)
            integrator.RenderBlock(bx, by, out, count);
}

void CheckInputs(const Camera& camera, const RenderSettings& s, const Image* standard_error) {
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
    // A denoised pixel's error is no longer its samples' spread, which noise-aware
    // comparison relies on.
    if (standard_error && s.denoise)
        throw core::InputError(
            "variance images are of undenoised frames: render them without "
            "--denoise");
}

// Renders every tile of the image in parallel; adds the work done to `total`.
void RenderTiles(const RenderWorld& world, const Camera& camera, const RenderSettings& s, int frame,
                 const StaticLightingCache* cache, const FrameReuse& reuse, const FrameTargets& out,
                 Counters& total) {
    const int tiles_x = (s.width + kTile - 1) / kTile, tiles_y = (s.height + kTile - 1) / kTile;
    std::mutex mutex;
    tbb::parallel_for(tbb::blocked_range<int>(0, tiles_x * tiles_y),
                      [&](const tbb::blocked_range<int>& r) {
                          Counters c;
                          for (int t = r.begin(); t != r.end(); ++t) {
                              // A big frame stops at the next tile, not at its end.
                              if (core::InterruptRequested()) break;
                              RenderTile(world, camera, s, frame, cache, reuse,
                                         (t % tiles_x) * kTile, (t / tiles_x) * kTile, out, c);
                          }
                          const std::lock_guard<std::mutex> lock(mutex);
                          total.primary += c.primary;
                          total.shadow += c.shadow;
                          total.ao += c.ao;
                          total.character += c.character;
                          for (int k = 0; k < kPhases; ++k) total.ticks[k] += c.ticks[k];
                      });
    core::ThrowIfInterrupted();  // a frame with tiles left out is no frame
}

// What a fixed camera's static frame depends on: the camera and everything in the settings
// but the frame (the lighting cache's own key is in it too).
std::string FrameKey(const Camera& c, const RenderSettings& s) {
    const Lighting& L = s.lighting;
    return fmt::format(
        "{} {} {} | {} {} {} | {} {} {} | {} {} | {}x{} {} {} {} {} | {} {} {} {} {} {} {} {} {} "
        "{} | {} {} {}",
        c.eye.x(), c.eye.y(), c.eye.z(), c.forward.x(), c.forward.y(), c.forward.z(), c.up.x(),
        c.up.y(), c.up.z(), c.tan_half_vfov, c.aspect, s.width, s.height, s.spp, s.ao_per_sample,
        s.shadows, s.seed, L.to_sun.x(), L.to_sun.y(), L.to_sun.z(), L.sun, L.sun_angle_deg, L.sky,
        L.ao_distance_m, fmt::join(L.sky_zenith, ","), fmt::join(L.sky_horizon, ","),
        fmt::format("{} {} {} {}", fmt::join(L.background_zenith, ","),
                    fmt::join(L.background_horizon, ","), L.sun_disc, L.sun_glow),
        s.cache_texel_m, s.cache_samples, s.denoise);
}

// The moving shapes' screen rectangle in pixels (a pixel wider each way), or `whole` when
// part of them is behind the camera.
void ScreenBounds(const RenderWorld& world, const Camera& camera, const RenderSettings& s,
                  FrameReuse& reuse) {
    const Eigen::AlignedBox3f& b = world.dynamic_bounds();
    if (b.isEmpty()) return;
    for (int k = 0; k < 8; ++k) {
        Eigen::Vector2f p;
        if (!camera.Project(b.corner(static_cast<Eigen::AlignedBox3f::CornerType>(k)), p)) {
            reuse.whole = true;
            return;
        }
        reuse.screen.extend(Eigen::Vector2f(p.x() * static_cast<float>(s.width),
                                            p.y() * static_cast<float>(s.height)));
    }
    reuse.screen.min().array() -= 1.5f;
    reuse.screen.max().array() += 1.5f;
}

}  // namespace

std::string_view RenderModeName(RenderMode mode) {
    return mode == RenderMode::kCached ? "cached" : "full";
}

bool ParseRenderMode(std::string_view name, RenderMode& mode) {
    if (name == "cached")
        mode = RenderMode::kCached;
    else if (name == "full")
        mode = RenderMode::kFull;
    else
        return false;
    return true;
}

void RenderStats::Add(const RenderStats& o) {
    primary_rays += o.primary_rays;
    shadow_rays += o.shadow_rays;
    ao_rays += o.ao_rays;
    character_rays += o.character_rays;
    cache_rays += o.cache_rays;
    seconds += o.seconds;
    primary_s += o.primary_s;
    shadow_s += o.shadow_s;
    sky_s += o.sky_s;
    character_s += o.character_s;
    cache_build_s += o.cache_build_s;
    denoise_s += o.denoise_s;
}

Image RenderFrame(const RenderWorld& world, const Camera& camera, const RenderSettings& s,
                  int frame, RenderStats* stats, Image* standard_error) {
    CheckInputs(camera, s, standard_error);
    const core::Stopwatch watch;
    double lighting_s = 0;
    const StaticLightingCache* cache =
        s.mode == RenderMode::kCached ? &world.cache().Lighting(world, s, &lighting_s) : nullptr;
    double build_s = lighting_s;
    Counters total;
    FrameReuse reuse;
    if (cache && s.fixed_camera && !standard_error) {
        // A camera that stays put: its static frame, rendered once (its time is cache build).
        reuse.from = world.cache().FixedCamera(FrameKey(camera, s), [&] {
            const core::Stopwatch frame_watch;
            auto f = std::make_unique<StaticFrame>();
            f->width = s.width;
            f->height = s.height;
            f->color.assign(static_cast<size_t>(s.width) * static_cast<size_t>(s.height),
                            Rgb::Zero());
            f->hit_box.resize(f->color.size());
            if (s.denoise) f->guides = DenoiseGuides(s.width, s.height);
            FrameReuse fill;
            fill.build = f.get();
            Image scratch(s.width, s.height);
            Counters ignored;
            RenderTiles(world, camera, s, 0, cache, fill,
                        FrameTargets{&scratch, nullptr, s.denoise ? &f->guides : nullptr}, ignored);
            build_s += frame_watch.Elapsed();
            return f;
        });
        ScreenBounds(world, camera, s, reuse);
    }
    const core::Stopwatch trace_watch;
    Image image(s.width, s.height);
    if (standard_error) *standard_error = Image(s.width, s.height);
    // Kept from frame to frame: every pixel's guides are written each frame, and a fresh
    // 18 MB would cost page faults.
    thread_local DenoiseGuides guides;
    if (s.denoise) guides.Resize(s.width, s.height);
    RenderTiles(world, camera, s, frame, cache, reuse,
                FrameTargets{&image, standard_error, s.denoise ? &guides : nullptr}, total);
    world.device().Check("rendering a frame");
    const double trace_s = trace_watch.Elapsed();
    const core::Stopwatch denoise_watch;
    if (s.denoise) Denoise(image, guides);
    const double denoise_s = s.denoise ? denoise_watch.Elapsed() : 0.0;
    if (stats) {
        *stats = RenderStats{};
        stats->primary_rays = total.primary;
        stats->shadow_rays = total.shadow;
        stats->ao_rays = total.ao;
        stats->character_rays = total.character;
        stats->cache_rays = lighting_s > 0 ? cache->rays() : 0;
        stats->seconds = watch.Elapsed();
        stats->cache_build_s = build_s;
        stats->denoise_s = denoise_s;
        // The tracing's wall time shared out as the phases shared the threads' time.
        double ticks = 0;
        for (auto t : total.ticks) ticks += static_cast<double>(t);
        const auto share = [&](detail::Phase p) {
            return ticks > 0 ? trace_s * static_cast<double>(total.ticks[p]) / ticks : 0.0;
        };
        stats->primary_s = share(detail::kPrimary);
        stats->shadow_s = share(detail::kShadow);
        stats->sky_s = share(detail::kSky);
        stats->character_s = share(detail::kCharacter);
    }
    return image;
}

}  // namespace mocapnav::render
