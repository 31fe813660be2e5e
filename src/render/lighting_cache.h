#pragma once
// The static lighting cache of the cached renderer: for every static surface (the floor near
// obstacles, every obstacle and overlay triangle, both sides), texels about 2 cm apart holding
// the light a surface of albedo 1 sends back: the sun term (n.l times the sun's visibility,
// averaged over its disc) and the sky term (the sky's radiance through the static geometry's
// occlusion, cosine-weighted), each estimated once with many stratified rays against the
// static scene alone. Both are smooth away from shadow edges and creases: they are estimated
// on every 4th texel each way, then every 2nd, then every one, each only where the level
// before disagrees around it, and interpolated elsewhere. A look-up is one
// bilinear fetch of four packed texels; texels that lie inside geometry (under a floor strip,
// inside a box) weigh nothing, so nothing dark bleeds from them. The floor away from every
// obstacle's shadow and occlusion range needs no texels: there it is the open sky's value.

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/rng.h"
#include "render/renderer.h"
#include "render/sampling.h"

namespace mocapnav::render {

struct StaticLight {
    float sun = 0;          // E[max(0, n.l) * V_static(l)] over the sun's disc
    Rgb sky = Rgb::Zero();  // E[sky(d) * V_static(d)], d cosine-weighted
};

class StaticLightingCache {
  public:
    StaticLightingCache(const RenderWorld& world, const RenderSettings& settings);
    // The texels the cache of `world` under `settings` would hold, counted without estimating
    // any: a scene of thousands of obstacles may need more than is worth building.
    static std::size_t CountTexels(const RenderWorld& world, const RenderSettings& settings);
    // The most texels a cache is built with, so that building it stays a matter of seconds and
    // well above what a room of a few obstacles needs; past it a render traces every ray
    // against everything instead (render_mode full).
    static constexpr std::size_t kMaxTexels = 4u << 20;

    // The light (sun times its term plus sky times its) at `p` on static geometry `geometry`
    // (0 the floor), triangle `primitive`, on the side `facing` (the normal towards the
    // viewer) faces: what a surface of albedo 1 sends back.
    Rgb Light(unsigned geometry, unsigned primitive, const Eigen::Vector3f& p,
              const Eigen::Vector3f& facing) const;

    // Whether this cache holds the lighting `settings` asks for.
    bool Matches(const RenderSettings& settings) const;

    double build_s() const { return build_s_; }
    std::uint64_t rays() const { return rays_; }
    std::size_t texels() const { return light_.size(); }

  private:
    // Lays out the charts; `build` then estimates their texels.
    StaticLightingCache(const RenderWorld& world, const RenderSettings& settings, bool build);
    struct Texel : StaticLight {  // while building
        bool valid = true;        // false: inside or right under geometry
    };
    // A planar chart: texel (i, j) of side k sits at origin + s u + t v, s = (i + 0.5) / nu,
    // t = (j + 0.5) / nv (a triangle's texels outside it move to its nearest point).
    struct Chart {
        Eigen::Vector3f origin, u, v, normal, du, dv;  // du, dv: s = du.(p - o), t = dv.(p - o)
        Eigen::Vector3f corners[3];                    // a triangle's vertices
        int nu = 1, nv = 1, sides = 1;
        bool triangle = false;
        std::size_t first = 0;  // its first texel
        StaticLight open[2];    // each side's light with nothing in the way
        std::size_t size() const {
            return static_cast<std::size_t>(nu) * static_cast<std::size_t>(nv) *
                   static_cast<std::size_t>(sides);
        }
    };
    // Where texel k lies: its chart, side, column and row, and the point rays leave from.
    struct Site {
        const Chart* chart;
        int side, i, j;
        Eigen::Vector3f p;
        float near_m;  // a texel and a half: closer hits mean it lies right under something
    };

    void AddFloorChart(const StaticWorld& w, const Eigen::AlignedBox3f& mesh, float texel);
    void AddChart(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
                  bool triangle, int sides, float texel_m);
    void Build(const RenderWorld& world);
    void EstimateTexel(RTCScene scene, int level, std::size_t k, std::vector<Texel>& texels,
                       std::uint64_t& traced) const;
    void Pack(const std::vector<Texel>& texels);
    // Texel k's chart, side, column and row; PlaceRays adds where its rays leave from.
    Site Locate(std::size_t k) const;
    void PlaceRays(Site& at) const;
    float EstimateSun(RTCScene scene, const Site& at, sampling::PixelRng& rng,
                      std::uint64_t& traced) const;
    void EstimateSky(RTCScene scene, const Site& at, sampling::PixelRng& rng, std::uint64_t& traced,
                     Texel& out) const;
    struct Corners {
        const Texel* t[4] = {};
        float fx = 0, fy = 0;
    };
    Corners CornersOf(const std::vector<Texel>& texels, const Site& at, int step) const;
    bool SunFromCoarse(RTCScene scene, const Corners& c, const Site& at, std::uint64_t& traced,
                       float& sun) const;
    bool SkyFromCoarse(const Corners& c, const Site& at, Texel& out) const;
    Rgb Interpolate(const Chart& chart, int side, const Eigen::Vector3f& p) const;
    StaticLight OpenSky(const Eigen::Vector3f& n) const;

    RenderSettings settings_;  // the lighting and sampling it was built for
    // Texel k draws from HashCombine(texel_seed_, k).
    const std::uint64_t texel_seed_ = core::HashCombine(settings_.seed, 0x11e7ca5eull);
    Eigen::Vector3f to_sun_, sun_t_, sun_b_;
    float sun_radius_ = 0;
    int grid_ = 8, samples_ = 64;  // the full estimate's strata: grid_ x grid_ sky rays
    std::vector<Chart> charts_;
    // Per texel: its light (sun * sun term + sky * sky term) and 1, or all 0 inside geometry,
    // so that a bilinear sum's last component is the weight of the texels that count.
    std::vector<Eigen::Array4f> light_;
    std::vector<std::size_t> mesh_chart_;  // per static mesh: the chart of its first triangle
    // charts_[i] for i < floor_rects_.size(): the floor within floor_rects_[i], near a mesh
    std::vector<Eigen::AlignedBox2f> floor_rects_;
    Rgb open_floor_;  // the floor's light where nothing static is near
    double build_s_ = 0;
    std::uint64_t rays_ = 0;
};

}  // namespace mocapnav::render
