#include "render/lighting_cache.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/error.h"
#include "core/rng.h"
#include "core/stage.h"
#include "render/render_cache.h"
#include "render/render_world.h"
#include "render/sampling.h"
#include "render/single_rays.h"
#include "render/static_frame.h"

namespace mocapnav::render {
namespace {

using namespace sampling;

constexpr int kMaxTexelsASide = 1024;
constexpr float kMaxFloorTexels = 4e6f;
constexpr int kProbe = 16;  // first-pass rays of each kind: all agreeing settles a texel
// Each term is estimated in full on every 4th texel each way (and a chart's last), then on
// every 2nd and then every texel only where the 4 around it from the level before differ (by
// more than kSkyAgree of the open sky, or any lit where another is not); elsewhere it is
// interpolated from them.
constexpr int kLevels = 3;  // steps 4, 2, 1
constexpr float kSkyAgree = 0.05f;

int Step(int level) { return 1 << (kLevels - 1 - level); }
bool OnGrid(int i, int n, int step) { return i % step == 0 || i == n - 1; }
// The level of texel (i, j) of an nu x nv chart: 0 on the coarsest grid.
int LevelOf(int i, int j, int nu, int nv) {
    for (int level = 0; level < kLevels - 1; ++level)
        if (OnGrid(i, nu, Step(level)) && OnGrid(j, nv, Step(level))) return level;
    return kLevels - 1;
}
// The grid points `step` apart either side of i, and i's place between them.
void Span(int i, int n, int step, int& lo, int& hi, float& f) {
    lo = i - i % step;
    hi = std::min(lo + step, n - 1);
    f = hi > lo ? static_cast<float>(i - lo) / static_cast<float>(hi - lo) : 0.0f;
}

// The point of triangle t nearest p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3f ClosestPointOnTriangle(const Eigen::Vector3f& p, const Eigen::Vector3f* t) {
    const Eigen::Vector3f &a = t[0], &b = t[1], &c = t[2];
    const Eigen::Vector3f ab = b - a, ac = c - a, ap = p - a;
    const float d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const Eigen::Vector3f bp = p - b;
    const float d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const float vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
    const Eigen::Vector3f cp = p - c;
    const float d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const float vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
    const float va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
    const float denom = 1 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

// What a white surface sends back under its sun and sky terms.
Rgb LightOf(const Lighting& L, const StaticLight& terms) {
    return L.sun * terms.sun * Rgb::Ones() + L.sky * terms.sky;
}

bool SameLighting(const Lighting& a, const Lighting& b) {
    return a.to_sun == b.to_sun && a.sun == b.sun && a.sun_angle_deg == b.sun_angle_deg &&
           a.sky_zenith == b.sky_zenith && a.sky_horizon == b.sky_horizon && a.sky == b.sky &&
           a.ao_distance_m == b.ao_distance_m;
}

}  // namespace

StaticLightingCache::StaticLightingCache(const RenderWorld& world, const RenderSettings& settings)
    : StaticLightingCache(world, settings, true) {}

std::size_t StaticLightingCache::CountTexels(const RenderWorld& world,
                                             const RenderSettings& settings) {
    const StaticLightingCache layout(world, settings, false);
    return layout.charts_.empty() ? 0 : layout.charts_.back().first + layout.charts_.back().size();
}

StaticLightingCache::StaticLightingCache(const RenderWorld& world, const RenderSettings& settings,
                                         bool build)
    : settings_(settings) {
    const core::Stopwatch watch;
    const StaticWorld& w = world.static_world();
    const Lighting& L = settings.lighting;
    const float texel = std::max(0.002f, settings.cache_texel_m);
    to_sun_ = L.to_sun.normalized();
    Basis(to_sun_, sun_t_, sun_b_);
    sun_radius_ = std::tan(L.sun_angle_deg * kPi / 180.0f);
    grid_ =
        std::max(2, static_cast<int>(std::lround(std::sqrt(std::max(4, settings.cache_samples)))));
    samples_ = grid_ * grid_;
    open_floor_ = LightOf(L, OpenSky(Eigen::Vector3f::UnitZ()));
    for (const Mesh& m : w.meshes) {
        Eigen::AlignedBox3f bounds;
        for (const auto& v : m.vertices) bounds.extend(v);
        if (!bounds.isEmpty()) AddFloorChart(w, bounds, texel);
    }
    for (const Mesh& m : w.meshes) {
        mesh_chart_.push_back(charts_.size());
        for (const auto& tri : m.triangles)
            AddChart(m.vertices[static_cast<size_t>(tri[0])],
                     m.vertices[static_cast<size_t>(tri[1])],
                     m.vertices[static_cast<size_t>(tri[2])], true, 2, texel);
    }
    if (build) Build(world);
    build_s_ = watch.Elapsed();
}

// The floor needs texels only where a mesh can shade it: within its sky occlusion range
// (an occluder h high darkens the floor r away by about sin^2(atan(h / r)) of the sky, under
// a quarter of a percent beyond 20 h), and where its shadow falls. One chart a mesh: where
// two overlap either holds the light of both, as every texel sees the whole static scene.
void StaticLightingCache::AddFloorChart(const StaticWorld& w, const Eigen::AlignedBox3f& mesh,
                                        float texel) {
    const Eigen::Vector2f ground_lo = w.floor_min.array() - w.ground_margin_m,
                          ground_hi = w.floor_max.array() + w.ground_margin_m;
    const float height = std::max(0.0f, mesh.max().z());
    const float reach = std::min(settings_.lighting.ao_distance_m, 20 * height) + 2 * texel;
    Eigen::AlignedBox2f region(mesh.min().head<2>().array() - reach,
                               mesh.max().head<2>().array() + reach);
    if (settings_.shadows && to_sun_.z() > 0.02f) {
        for (int k = 0; k < 8; ++k) {
            const Eigen::Vector3f c = mesh.corner(static_cast<Eigen::AlignedBox3f::CornerType>(k));
            const float h = std::max(0.0f, c.z());
            const Eigen::Vector2f foot = c.head<2>() - (h / to_sun_.z()) * to_sun_.head<2>();
            const float spread = 1.5f * sun_radius_ * h / to_sun_.z() + 2 * texel;
            region.extend(Eigen::Vector2f(foot.array() - spread));
            region.extend(Eigen::Vector2f(foot.array() + spread));
        }
    } else if (settings_.shadows) {
        region = Eigen::AlignedBox2f(ground_lo, ground_hi);  // a low sun: shadows reach far
    }
    const Eigen::Vector2f lo = region.min().cwiseMax(ground_lo),
                          hi = region.max().cwiseMin(ground_hi);
    const Eigen::Vector2f size = hi - lo;
    if (!(size.x() > 0 && size.y() > 0)) return;
    const float t = std::max(texel, std::sqrt(size.x() * size.y() / kMaxFloorTexels));
    AddChart({lo.x(), lo.y(), 0}, {hi.x(), lo.y(), 0}, {lo.x(), hi.y(), 0}, false, 1, t);
    floor_rects_.emplace_back(lo, hi);
}

void StaticLightingCache::AddChart(const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                                   const Eigen::Vector3f& c, bool triangle, int sides,
                                   float texel_m) {
    Chart ch;
    const Eigen::Vector3f n = (b - a).cross(c - a);
    ch.normal = n.norm() > 1e-12f ? Eigen::Vector3f(n.normalized()) : Eigen::Vector3f::UnitZ();
    ch.origin = a;
    ch.u = b - a;
    ch.v = c - a;
    if (triangle) {
        // Texels along the longest edge and across the triangle's height, so a long thin
        // triangle gets a long thin grid rather than a square one.
        ch.corners[0] = a, ch.corners[1] = b, ch.corners[2] = c;
        int e = 0;
        for (int k = 1; k < 3; ++k)
            if ((ch.corners[(k + 1) % 3] - ch.corners[k]).squaredNorm() >
                (ch.corners[(e + 1) % 3] - ch.corners[e]).squaredNorm())
                e = k;
        ch.origin = ch.corners[e];
        ch.u = ch.corners[(e + 1) % 3] - ch.origin;
        const Eigen::Vector3f q = ch.corners[(e + 2) % 3] - ch.origin;
        const float uu = ch.u.squaredNorm();
        ch.v = uu > 1e-20f ? Eigen::Vector3f(q - (q.dot(ch.u) / uu) * ch.u) : q;
    }
    // The dual basis in the chart's plane: du.u = dv.v = 1, du.v = dv.u = 0.
    const float uu = ch.u.dot(ch.u), uv = ch.u.dot(ch.v), vv = ch.v.dot(ch.v);
    const float det = uu * vv - uv * uv;
    if (det > 1e-16f) {
        ch.du = (vv * ch.u - uv * ch.v) / det;
        ch.dv = (uu * ch.v - uv * ch.u) / det;
    } else {
        ch.du = ch.dv = Eigen::Vector3f::Zero();
    }
    const auto count = [&](const Eigen::Vector3f& e) {
        return std::clamp(static_cast<int>(std::ceil(e.norm() / texel_m)), 1, kMaxTexelsASide);
    };
    ch.nu = count(ch.u);
    ch.nv = count(ch.v);
    ch.sides = sides;
    ch.triangle = triangle;
    ch.first = charts_.empty() ? 0 : charts_.back().first + charts_.back().size();
    charts_.push_back(ch);
}

StaticLight StaticLightingCache::OpenSky(const Eigen::Vector3f& n) const {
    // The same integrals with nothing in the way, on a fine midpoint grid.
    const Lighting& L = settings_.lighting;
    constexpr int kGrid = 32;
    StaticLight open;
    for (int i = 0; i < kGrid; ++i) {
        for (int j = 0; j < kGrid; ++j) {
            const float u1 = (static_cast<float>(i) + 0.5f) / kGrid,
                        u2 = (static_cast<float>(j) + 0.5f) / kGrid;
            open.sky += Gradient(L.sky_horizon, L.sky_zenith, CosineDirection(n, u1, u2).z());
            open.sun +=
                std::max(0.0f, n.dot(SunDirection(to_sun_, sun_t_, sun_b_, sun_radius_, u1, u2)));
        }
    }
    open.sky /= static_cast<float>(kGrid * kGrid);
    open.sun /= static_cast<float>(kGrid * kGrid);
    return open;
}

// A texel's sun term: a probe of a few stratified rays first; when it is unanimous (all lit
// or all shadowed) the texel takes that, otherwise a full stratified estimate.
float StaticLightingCache::EstimateSun(RTCScene scene, const Site& at, PixelRng& rng,
                                       std::uint64_t& traced) const {
    const Chart& ch = *at.chart;
    const StaticLight& open = ch.open[at.side];
    if (!settings_.shadows || open.sun <= 0) return open.sun;
    const Eigen::Vector3f n = at.side == 0 ? ch.normal : Eigen::Vector3f(-ch.normal);
    const auto pass = [&](int strata, bool& mixed) {
        float sum = 0;
        int lit = 0, tried = 0;
        for (int q = 0; q < strata; ++q) {
            const float u1 = (static_cast<float>(q) + rng.Next()) / static_cast<float>(strata);
            const Eigen::Vector3f l =
                SunDirection(to_sun_, sun_t_, sun_b_, sun_radius_, u1, rng.Next());
            const float c = n.dot(l);
            if (c <= 0) continue;
            ++tried;
            ++traced;
            if (!Occluded(scene, at.p, l, 0, 1e30f)) {
                sum += c;
                ++lit;
            }
        }
        mixed = lit > 0 && lit < tried;
        return std::make_pair(sum / static_cast<float>(strata), lit);
    };
    bool mixed = false;
    if (pass(sun_radius_ > 0 ? kProbe : 1, mixed).second == 0) return 0;
    return mixed ? pass(samples_, mixed).first : open.sun;
}

// A texel's sky term, the same way: a 4x4 probe, and where any of it is blocked the full
// grid. A texel whose probe meets surfaces at once lies inside or right under geometry.
void StaticLightingCache::EstimateSky(RTCScene scene, const Site& at, PixelRng& rng,
                                      std::uint64_t& traced, Texel& out) const {
    const Lighting& L = settings_.lighting;
    const Eigen::Vector3f n = at.side == 0 ? at.chart->normal : Eigen::Vector3f(-at.chart->normal);
    const auto sky_pass = [&](int grid, int& blocked, int& near) {
        Rgb sky = Rgb::Zero();
        blocked = near = 0;
        for (int a = 0; a < grid; ++a) {
            for (int b = 0; b < grid; ++b) {
                const float u1 = (static_cast<float>(a) + rng.Next()) / static_cast<float>(grid);
                const float u2 = (static_cast<float>(b) + rng.Next()) / static_cast<float>(grid);
                const Eigen::Vector3f d = CosineDirection(n, u1, u2);
                ++traced;
                const float hit = HitDistance(scene, at.p, d, 0, L.ao_distance_m, L.ao_distance_m);
                if (hit < L.ao_distance_m) {
                    ++blocked;
                    near += hit < at.near_m;
                } else {
                    sky += Gradient(L.sky_horizon, L.sky_zenith, d.z());
                }
            }
        }
        return Rgb(sky / static_cast<float>(grid * grid));
    };
    int blocked = 0, near = 0;
    sky_pass(4, blocked, near);
    out.sky = at.chart->open[at.side].sky;
    out.valid = true;
    if (near == 16) {
        out.sky = Rgb::Zero();
        out.valid = false;
    } else if (blocked > 0) {
        out.sky = sky_pass(grid_, blocked, near);
        // Inside a closed mesh every ray is blocked; right under a floor strip most are
        // blocked at once. Such texels are never seen, and left out of the interpolation
        // so their darkness does not bleed into the floor beside a box or a strip.
        out.valid = 2 * near <= samples_ && blocked < samples_ - 1;
    }
}

// The four texels `step` apart around a texel, and its place between them.
StaticLightingCache::Corners StaticLightingCache::CornersOf(const std::vector<Texel>& texels,
                                                            const Site& at, int step) const {
    const Chart& ch = *at.chart;
    int i0, i1, j0, j1;
    Corners c;
    Span(at.i, ch.nu, step, i0, i1, c.fx);
    Span(at.j, ch.nv, step, j0, j1, c.fy);
    const std::size_t base = ch.first + static_cast<size_t>(at.side) * static_cast<size_t>(ch.nu) *
                                            static_cast<size_t>(ch.nv);
    const auto at_ij = [&](int i, int j) {
        return &texels[base + static_cast<size_t>(j) * static_cast<size_t>(ch.nu) +
                       static_cast<size_t>(i)];
    };
    c.t[0] = at_ij(i0, j0), c.t[1] = at_ij(i1, j0), c.t[2] = at_ij(i0, j1), c.t[3] = at_ij(i1, j1);
    return c;
}

// The sun term of a texel between coarse ones that are all lit or all in shadow: the same,
// when one ray to the sun's centre agrees; false when it has to be estimated.
bool StaticLightingCache::SunFromCoarse(RTCScene scene, const Corners& c, const Site& at,
                                        std::uint64_t& traced, float& sun) const {
    const float open = at.chart->open[at.side].sun;
    if (!settings_.shadows || open <= 0) return false;
    int lit = 0, dark = 0;
    for (const Texel* t : c.t) {
        lit += t->sun == open;
        dark += t->sun == 0;
    }
    if (lit != 4 && dark != 4) return false;
    ++traced;
    if (Occluded(scene, at.p, to_sun_, 0, 1e30f) != (dark == 4)) return false;
    sun = dark == 4 ? 0 : open;
    return true;
}

// The sky of a texel between coarse ones, interpolated from the four around it when they all
// count and agree, or inside geometry when all four are; false when it has to be estimated.
bool StaticLightingCache::SkyFromCoarse(const Corners& c, const Site& at, Texel& out) const {
    if (std::none_of(std::begin(c.t), std::end(c.t), [](const Texel* t) { return t->valid; })) {
        out.sky = Rgb::Zero();  // inside, like all four around it: never seen
        out.valid = false;
        return true;
    }
    Rgb lo = c.t[0]->sky, hi = c.t[0]->sky;
    for (const Texel* t : c.t) {
        if (!t->valid) return false;
        lo = lo.cwiseMin(t->sky);
        hi = hi.cwiseMax(t->sky);
    }
    if ((hi - lo).maxCoeff() > kSkyAgree * at.chart->open[at.side].sky.maxCoeff()) return false;
    out.sky = (1 - c.fy) * ((1 - c.fx) * c.t[0]->sky + c.fx * c.t[1]->sky) +
              c.fy * ((1 - c.fx) * c.t[2]->sky + c.fx * c.t[3]->sky);
    out.valid = true;
    return true;
}

StaticLightingCache::Site StaticLightingCache::Locate(std::size_t k) const {
    const auto it = std::upper_bound(charts_.begin(), charts_.end(), k,
                                     [](std::size_t v, const Chart& c) { return v < c.first; });
    const Chart& ch = *(it - 1);
    const std::size_t local = k - ch.first, per_side = ch.size() / static_cast<size_t>(ch.sides);
    return {&ch,
            static_cast<int>(local / per_side),
            static_cast<int>((local % per_side) % static_cast<size_t>(ch.nu)),
            static_cast<int>((local % per_side) / static_cast<size_t>(ch.nu)),
            Eigen::Vector3f::Zero(),
            0};
}

void StaticLightingCache::PlaceRays(Site& at) const {
    const Chart& ch = *at.chart;
    const float s = (static_cast<float>(at.i) + 0.5f) / static_cast<float>(ch.nu);
    const float t = (static_cast<float>(at.j) + 0.5f) / static_cast<float>(ch.nv);
    Eigen::Vector3f on = ch.origin + s * ch.u + t * ch.v;
    if (ch.triangle) on = ClosestPointOnTriangle(on, ch.corners);
    at.p = on + kEpsilon * (at.side == 0 ? ch.normal : Eigen::Vector3f(-ch.normal));
    at.near_m = 1.5f * std::max(ch.u.norm() / static_cast<float>(ch.nu),
                                ch.v.norm() / static_cast<float>(ch.nv));
}

// One pass over the texels a level, each in parallel: the coarsest in full (sun and sky),
// then each finer level's terms estimated only where the level before disagrees around it.
// Each texel draws from its own seed, so the cache is the same on any thread count.
void StaticLightingCache::Build(const RenderWorld& world) {
    const std::size_t total = charts_.empty() ? 0 : charts_.back().first + charts_.back().size();
    std::vector<Texel> texels(total);
    // Each chart's light with nothing in the way, which its texels start from.
    tbb::parallel_for(std::size_t{0}, charts_.size(), [&](std::size_t c) {
        Chart& ch = charts_[c];
        ch.open[0] = OpenSky(ch.normal);
        if (ch.sides > 1) ch.open[1] = OpenSky(-ch.normal);
    });
    RTCScene scene = world.static_scene();
    std::atomic<std::uint64_t> rays{0};
    for (int level = 0; level < kLevels; ++level) {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, total, 256), [&](const auto& range) {
            if (core::InterruptRequested()) return;  // Ctrl-C: the build is dropped below
            std::uint64_t traced = 0;
            for (std::size_t k = range.begin(); k != range.end(); ++k)
                EstimateTexel(scene, level, k, texels, traced);
            rays += traced;
        });
    }
    core::ThrowIfInterrupted();
    rays_ = rays;
    Pack(texels);
}

// Texel k, when it lies on `level`: in full on the coarsest, else each term from the four
// around it on the level before where they agree.
void StaticLightingCache::EstimateTexel(RTCScene scene, int level, std::size_t k,
                                        std::vector<Texel>& texels, std::uint64_t& traced) const {
    Site at = Locate(k);
    if (LevelOf(at.i, at.j, at.chart->nu, at.chart->nv) != level) return;
    PlaceRays(at);
    PixelRng rng(core::HashCombine(texel_seed_, k));
    Texel& t = texels[k];
    const Corners c = level > 0 ? CornersOf(texels, at, Step(level - 1)) : Corners{};
    if (level == 0 || !SunFromCoarse(scene, c, at, traced, t.sun))
        t.sun = EstimateSun(scene, at, rng, traced);
    if (level == 0 || !SkyFromCoarse(c, at, t)) EstimateSky(scene, at, rng, traced, t);
}

void StaticLightingCache::Pack(const std::vector<Texel>& texels) {
    light_.resize(texels.size());
    for (std::size_t k = 0; k < texels.size(); ++k) {
        const Rgb light = LightOf(settings_.lighting, texels[k]);
        light_[k] = texels[k].valid ? Eigen::Array4f(light.x(), light.y(), light.z(), 1)
                                    : Eigen::Array4f::Zero();
    }
}

Rgb StaticLightingCache::Interpolate(const Chart& ch, int side, const Eigen::Vector3f& p) const {
    const Eigen::Vector3f q = p - ch.origin;
    const float x = std::clamp(ch.du.dot(q) * static_cast<float>(ch.nu) - 0.5f, 0.0f,
                               static_cast<float>(ch.nu - 1));
    const float y = std::clamp(ch.dv.dot(q) * static_cast<float>(ch.nv) - 0.5f, 0.0f,
                               static_cast<float>(ch.nv - 1));
    const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
    const size_t dx = x0 + 1 < ch.nu ? 1 : 0, dy = y0 + 1 < ch.nv ? static_cast<size_t>(ch.nu) : 0;
    const float fx = x - static_cast<float>(x0), fy = y - static_cast<float>(y0);
    const Eigen::Array4f* t =
        light_.data() + ch.first +
        static_cast<size_t>(side) * static_cast<size_t>(ch.nu) * static_cast<size_t>(ch.nv) +
        static_cast<size_t>(y0) * static_cast<size_t>(ch.nu) + static_cast<size_t>(x0);
    const Eigen::Array4f sum =
        (1 - fy) * ((1 - fx) * t[0] + fx * t[dx]) + fy * ((1 - fx) * t[dy] + fx * t[dx + dy]);
    if (sum.w() > 1e-4f) return (sum.head<3>() / sum.w()).matrix();
    const Eigen::Array4f& nearest = t[(fx < 0.5f ? 0 : dx) + (fy < 0.5f ? 0 : dy)];
    return nearest.head<3>().matrix();
}

Rgb StaticLightingCache::Light(unsigned geometry, unsigned primitive, const Eigen::Vector3f& p,
                               const Eigen::Vector3f& facing) const {
    if (geometry == 0) {
        for (std::size_t c = 0; c < floor_rects_.size(); ++c)
            if (floor_rects_[c].contains(p.head<2>())) return Interpolate(charts_[c], 0, p);
        return open_floor_;
    }
    const std::size_t c =
        geometry - 1 < mesh_chart_.size() ? mesh_chart_[geometry - 1] + primitive : charts_.size();
    if (c >= charts_.size()) return open_floor_;
    return Interpolate(charts_[c], facing.dot(charts_[c].normal) >= 0 ? 0 : 1, p);
}

bool StaticLightingCache::Matches(const RenderSettings& s) const {
    return SameLighting(s.lighting, settings_.lighting) && s.shadows == settings_.shadows &&
           s.seed == settings_.seed && s.cache_texel_m == settings_.cache_texel_m &&
           s.cache_samples == settings_.cache_samples;
}

const StaticFrame* RenderCache::FixedCamera(
    const std::string& key, const std::function<std::unique_ptr<StaticFrame>()>& build) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (frame_ && frame_->key == key) return frame_.get();
    frame_ = build();
    frame_->key = key;
    return frame_.get();
}

RenderCache::RenderCache() = default;
RenderCache::~RenderCache() = default;

const StaticLightingCache& RenderCache::Lighting(const RenderWorld& world,
                                                 const RenderSettings& settings, double* build_s) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!lighting_ || !lighting_->Matches(settings)) {
        lighting_ = std::make_unique<StaticLightingCache>(world, settings);
        if (build_s) *build_s += lighting_->build_s();
    }
    return *lighting_;
}

}  // namespace mocapnav::render
