#include "render/packet_integrator.h"

#include <chrono>

#include "core/error.h"
#include "render/single_rays.h"

#if defined(__x86_64__) || defined(__i386__)
#include <x86intrin.h>
#endif

namespace mocapnav::render::detail {

std::uint64_t Ticks() {
#if defined(__x86_64__) || defined(__i386__)
    return __rdtsc();
#else
    return static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
#endif
}

// An axis-parallel ray's inverse direction is +-inf there, which keeps the slabs right. Only a
// ray running exactly in a slab's face gets a NaN, and may then count as missing the box.
bool RayMeetsBox(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float tfar,
                 const Eigen::AlignedBox3f& box) {
    if (box.isEmpty()) return false;
    const Eigen::Array3f inv = InverseDirection(d);
    return SlabsMeet((box.min() - o).array() * inv, (box.max() - o).array() * inv, tfar);
}

bool SlabsMeet(const Eigen::Array3f& a, const Eigen::Array3f& b, float tfar) {
    float t0 = 0, t1 = tfar;
    for (int k = 0; k < 3; ++k) {
        t0 = std::max(t0, std::min(a[k], b[k]));
        t1 = std::min(t1, std::max(a[k], b[k]));
    }
    return t0 <= t1;
}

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

// A degenerate triangle's normal (zero or not finite) falls back to facing the ray, so no
// NaN reaches a secondary ray.
Eigen::Vector3f FacingNormal(const RTCHit16& hit, int l, const Eigen::Vector3f& d) {
    Eigen::Vector3f n(hit.Ng_x[l], hit.Ng_y[l], hit.Ng_z[l]);
    const float len = n.norm();
    if (!(len > 1e-20f) || !std::isfinite(len)) return -d;
    n /= len;
    return n.dot(d) > 0 ? -n : n;
}

Eigen::Vector3f PacketIntegrator::SmoothNormal(unsigned instance, int l,
                                               const Eigen::Vector3f& geometric) const {
    const std::optional<Eigen::Vector3f> smooth =
        world_.ShadingNormal(instance, primary_.hit.geomID[l], primary_.hit.primID[l],
                             primary_.hit.u[l], primary_.hit.v[l]);
    if (!smooth) return geometric;
    return smooth->dot(geometric) < 0 ? Eigen::Vector3f(-*smooth) : *smooth;
}

PacketIntegrator::PacketIntegrator(const RenderWorld& world, const Camera& cam,
                                   const RenderSettings& s, int frame,
                                   const StaticLightingCache* cache, const FrameReuse& reuse)
    : world_(world),
      reuse_(reuse),
      cam_(cam),
      s_(s),
      L_(s.lighting),
      cache_(cache),
      spp_(std::clamp(s.spp, 1, kMaxSpp)),
      to_sun_(L_.to_sun.normalized()),
      sun_radius_(std::tan(L_.sun_angle_deg * kPi / 180.0f)),
      frame_seed_(core::HashCombine(s.seed, static_cast<std::uint64_t>(frame))) {
    Basis(to_sun_, sun_t_, sun_b_);
    sun_disc_cos_ = std::cos(std::max(L_.sun_angle_deg, 0.5f) * kPi / 180.0f);
    pixel_angle_ = 2 * cam.tan_half_vfov / static_cast<float>(std::max(1, s.height));
    character_ = world.dynamic_bounds();
    if (reuse.build) character_.setEmpty();  // the static world alone
    if (!character_.isEmpty()) {
        character_.min().array() -= kEpsilon;
        character_.max().array() += kEpsilon;
        half_diagonal_ = 0.5f * character_.diagonal().norm();
    }
}

void PacketIntegrator::RenderBlock(int bx, int by, const FrameTargets& out, Counters& count) {
    if (Begin(bx, by, out) == 0) return;  // every pixel copied from the static frame
    moments_ = out.standard_error || (out.guides && spp_ >= 4);
    for (int sample = 0; sample < spp_; ++sample) {
        if (moments_)
            for (int l = 0; l < kLanes; ++l) before_[l] = sum_[l];
        std::uint64_t t0 = Ticks();
        count.primary += static_cast<std::uint64_t>(TraceCamera(sample));
        const int hits = ShadeHits();
        Lap(count, kPrimary, t0);
        if (hits > 0) {
            TraceSun(sample, count);
            TraceSky(sample, count);
        }
        if (!moments_) continue;
        for (int l = 0; l < kLanes; ++l) {
            const Rgb d = sum_[l] - before_[l];
            sum_sq_[l] += d.cwiseAbs2();
            const float lum = 0.2126f * d.x() + 0.7152f * d.y() + 0.0722f * d.z();
            lum_sum_[l] += lum;
            lum_sq_[l] += lum * lum;
        }
    }
    const float inv_spp = 1.0f / static_cast<float>(spp_);
    for (int l = 0; l < kLanes; ++l) {
        if (!valid_[l]) continue;
        const int x = bx_ + (l & 3), y = by_ + (l >> 2);
        float* px = out.image->Pixel(x, y);
        for (int c = 0; c < 3; ++c) px[c] = sum_[l][c] * inv_spp;
        if (out.standard_error) WriteStandardError(l, px, out.standard_error->Pixel(x, y));
        if (out.guides) WriteGuides(l, Index(x, y), *out.guides);
        if (reuse_.build) {
            reuse_.build->color[Index(x, y)] = sum_[l] * inv_spp;
            reuse_.build->hit_box[Index(x, y)] = hit_box_[l];
        }
    }
}

// Means of what the samples hit, and the variance of the pixel's mean luminance: 0 when no
// sample drew a random ray (the cache's light is exact), unknown (-1) below 4 samples.
void PacketIntegrator::WriteGuides(int l, size_t i, DenoiseGuides& g) const {
    const float n = static_cast<float>(spp_);
    g.coverage[i] = static_cast<float>(hits_[l]) / n;
    const float inv_hits = hits_[l] > 0 ? 1.0f / static_cast<float>(hits_[l]) : 0.0f;
    g.albedo[i] = albedo_sum_[l] * inv_hits;
    g.normal[i] = normal_sum_[l] * inv_hits;
    g.depth[i] = depth_sum_[l] * inv_hits;
    if (!stochastic_[l])
        g.variance[i] = 0;
    else if (!moments_ || spp_ < 4)
        g.variance[i] = -1;
    else
        g.variance[i] = std::max(0.0f, (lum_sq_[l] - lum_sum_[l] * lum_sum_[l] / n) / (n - 1)) / n;
}

// The background gradient, and the sun: a disc and a glow that falls off away from it.
Rgb PacketIntegrator::Background(const Eigen::Vector3f& d) const {
    Rgb c = Gradient(L_.background_horizon, L_.background_zenith, d.z());
    const float cos_to_sun = d.dot(to_sun_);
    if (cos_to_sun <= 0) return c;
    if (cos_to_sun >= sun_disc_cos_) c += Rgb::Constant(L_.sun_disc);
    const float g = std::pow(cos_to_sun, 64.0f);
    return c + Rgb(1.0f, 0.93f, 0.8f) * (L_.sun_glow * g);
}

// The standard error of the pixel's mean, in 8-bit sRGB steps (the unit compare tests
// differences in): the sample variance over spp, through the sRGB curve's slope at the mean
// (the delta method).
void PacketIntegrator::WriteStandardError(int l, const float* mean, float* out) const {
    const float n = static_cast<float>(spp_);
    for (int c = 0; c < 3; ++c) {
        const float var = std::max(0.0f, (sum_sq_[l][c] - n * mean[c] * mean[c]) / (n - 1));
        out[c] = 255 * SrgbSlope(mean[c]) * std::sqrt(var / n);
    }
}

// Whether nothing that moves can have changed pixel (x, y) of the static frame: the moving
// shapes' screen rectangle misses it, and the points it sees are out of the sky's occlusion
// range of their bounds and out of any shadow those bounds could cast (the sun's cone swept
// from the points' box).
bool PacketIntegrator::Clean(int x, int y) const {
    if (reuse_.whole || reuse_.screen.contains(Eigen::Vector2f(static_cast<float>(x) + 0.5f,
                                                               static_cast<float>(y) + 0.5f)))
        return false;
    const Eigen::AlignedBox3f& hits = reuse_.from->hit_box[Index(x, y)];
    if (hits.isEmpty() || character_.isEmpty()) return true;
    const Eigen::Vector3f gap =
        (character_.min() - hits.max()).cwiseMax(hits.min() - character_.max()).cwiseMax(0.0f);
    if (L_.sky > 0 && gap.norm() <= L_.ao_distance_m) return false;
    if (!s_.shadows) return true;
    const Eigen::Vector3f c = hits.center();
    const float h = 0.5f * hits.diagonal().norm();
    const float reach = (character_.center() - c).norm() + 0.5f * character_.diagonal().norm() + h;
    const float margin = h + 1.01f * reach * sun_radius_ + 1e-3f;
    Eigen::AlignedBox3f shadow = character_;
    shadow.min().array() -= margin;
    shadow.max().array() += margin;
    return !RayMeetsBox(c, to_sun_, 1e30f, shadow);
}

// Sets up the block's lanes; returns how many are left to render.
int PacketIntegrator::Begin(int bx, int by, const FrameTargets& out) {
    bx_ = bx;
    by_ = by;
    int active = 0;
    for (int l = 0; l < kLanes; ++l) {
        const int x = bx + (l & 3), y = by + (l >> 2);
        valid_[l] = (x < s_.width && y < s_.height) ? -1 : 0;
        sum_[l] = Rgb::Zero();
        sum_sq_[l] = Rgb::Zero();
        hit_box_[l].setEmpty();
        stochastic_[l] = false;
        hits_[l] = 0;
        depth_sum_[l] = lum_sum_[l] = lum_sq_[l] = 0;
        albedo_sum_[l] = Rgb::Zero();
        normal_sum_[l] = Eigen::Vector3f::Zero();
        if (!valid_[l]) continue;
        if (reuse_.from && Clean(x, y)) {
            const size_t i = Index(x, y);
            const Rgb& c = reuse_.from->color[i];
            float* px = out.image->Pixel(x, y);
            for (int k = 0; k < 3; ++k) px[k] = c[k];
            if (out.guides) reuse_.from->CopyGuides(i, *out.guides);
            valid_[l] = 0;
            continue;
        }
        ++active;
        plan_[l].Init(core::HashCombine(frame_seed_, static_cast<std::uint64_t>(y) * 65536u +
                                                         static_cast<std::uint64_t>(x)),
                      spp_);
    }
    return active;
}

int PacketIntegrator::TraceCamera(int sample) {
    const float inv_w = 1.0f / static_cast<float>(s_.width),
                inv_h = 1.0f / static_cast<float>(s_.height);
    int active = 0;
    for (int l = 0; l < kLanes; ++l) {
        primary_.hit.geomID[l] = primary_.hit.instID[0][l] = RTC_INVALID_GEOMETRY_ID;
        if (!valid_[l]) continue;
        PixelPlan& p = plan_[l];
        const float jx = (static_cast<float>(sample) + p.rng.Next()) / static_cast<float>(spp_);
        screen_[l] = {(static_cast<float>(bx_ + (l & 3)) + jx) * inv_w,
                      (static_cast<float>(by_ + (l >> 2)) + Stratum(0, sample, p)) * inv_h};
        dir_[l] = cam_.Direction(screen_[l].x(), screen_[l].y());
        SetRay(primary_.ray, l, cam_.eye, dir_[l], 1e30f);
        ++active;
    }
    rtcInitIntersectContext(&context_);
    rtcIntersect16(valid_, reuse_.build ? world_.static_scene() : world_.scene(), &context_,
                   &primary_);
    CutAwayPacket();
    return active;
}

void PacketIntegrator::CutAwayPacket() {
    for (int l = 0; l < kLanes; ++l) {
        cap_[l] = rim_[l] = false;
        if (valid_[l] && s_.cutaway.on && !reuse_.build) CutAway(l);
    }
}

// Lane l's primary hit with the obstacles in front of the cut plane removed: the first
// surface beyond them (the floor, the character, what lies past the plane), or the cut face
// where the plane runs inside an obstacle.
void PacketIntegrator::CutAway(int l) {
    const unsigned geom = primary_.hit.geomID[l], inst = primary_.hit.instID[0][l];
    if (geom == RTC_INVALID_GEOMETRY_ID || !world_.Cuttable(inst, geom)) return;
    const float cut = s_.cutaway.CutDistance(cam_, dir_[l], screen_[l].x(), screen_[l].y());
    if (cut <= 0) {
        rim_[l] = s_.cutaway.OnRim(screen_[l].x(), screen_[l].y());
        return;
    }
    float t = primary_.ray.tfar[l];
    if (t >= cut) return;
    RTCRayHit next{};
    for (int step = 0; step < 16; ++step) {  // through at most 8 obstacles in a row
        next = Intersect(world_.scene(), SingleRay(cam_.eye, dir_[l], t * (1 + 1e-5f) + 1e-5f));
        const bool obstacle = next.hit.geomID != RTC_INVALID_GEOMETRY_ID &&
                              world_.Cuttable(next.hit.instID[0], next.hit.geomID);
        if (!obstacle || next.ray.tfar >= cut) break;
        t = next.ray.tfar;
    }
    const Eigen::Vector3f ng(next.hit.Ng_x, next.hit.Ng_y, next.hit.Ng_z);
    if (next.hit.geomID != RTC_INVALID_GEOMETRY_ID && next.ray.tfar >= cut &&
        world_.Cuttable(next.hit.instID[0], next.hit.geomID) && ng.dot(dir_[l]) > 0) {
        // Leaving an obstacle past the plane: inside it at the plane, so its cut face shows.
        primary_.ray.tfar[l] = cut;
        primary_.hit.geomID[l] = next.hit.geomID;
        primary_.hit.primID[l] = next.hit.primID;
        primary_.hit.instID[0][l] = next.hit.instID[0];
        primary_.hit.Ng_x[l] = -cam_.forward.x();
        primary_.hit.Ng_y[l] = -cam_.forward.y();
        primary_.hit.Ng_z[l] = -cam_.forward.z();
        cap_[l] = true;
        return;
    }
    const bool miss = next.hit.geomID == RTC_INVALID_GEOMETRY_ID;
    primary_.ray.tfar[l] = miss ? 1e30f : next.ray.tfar;
    primary_.hit.geomID[l] = next.hit.geomID;
    primary_.hit.primID[l] = next.hit.primID;
    primary_.hit.instID[0][l] = next.hit.instID[0];
    primary_.hit.Ng_x[l] = next.hit.Ng_x, primary_.hit.Ng_y[l] = next.hit.Ng_y;
    primary_.hit.Ng_z[l] = next.hit.Ng_z;
    primary_.hit.u[l] = next.hit.u, primary_.hit.v[l] = next.hit.v;
}

// Lane l's albedo at its primary hit (the floor's checkerboard filtered over one pixel's width
// of floor: the pixel's cone at this distance, stretched by the grazing angle, at most
// tenfold), darkened on the porthole's rim.
Rgb PacketIntegrator::HitAlbedo(int l, unsigned instance, const Eigen::Vector3f& pt,
                                const Eigen::Vector3f& n) const {
    const float footprint =
        primary_.ray.tfar[l] * pixel_angle_ / std::max(0.1f, std::abs(n.dot(dir_[l])));
    const Rgb albedo =
        world_.Albedo(instance, primary_.hit.geomID[l], primary_.hit.primID[l], pt, footprint);
    return rim_[l] ? Rgb(0.2f * albedo) : albedo;
}

// Cached mode: within the sky's occlusion range of the moving shapes? Could their shadow fall
// here (the sun's cone swept from the point, before any direction is drawn)?
void PacketIntegrator::NearTheCharacter(int l) {
    const Eigen::Vector3f& p = point_[l];
    near_sky_[l] = character_.squaredExteriorDistance(p) < L_.ao_distance_m * L_.ao_distance_m;
    const float grow = 1.01f * sun_radius_ * ((character_.center() - p).norm() + half_diagonal_);
    near_sun_[l] =
        s_.shadows && SlabsMeet((character_.min().array() - grow - p.array()) * inv_sun_,
                                (character_.max().array() + grow - p.array()) * inv_sun_, 1e30f);
}

// Surfaces: albedo, normal facing the viewer; misses see the sky; static surfaces in cached
// mode their cached light. Returns the surfaces that still trace rays.
int PacketIntegrator::ShadeHits() {
    int shading = 0;
    for (int l = 0; l < kLanes; ++l) {
        shade_[l] = 0;
        if (!valid_[l]) continue;
        if (primary_.hit.geomID[l] == RTC_INVALID_GEOMETRY_ID) {
            sum_[l] += Background(dir_[l]);
            continue;
        }
        if (!ShadeSurface(l)) continue;
        shade_[l] = -1;
        ++shading;
    }
    shading_ = shading;
    return shading;
}

// Lane l's surface: its point, normals and albedo, and the light it needs no ray for (a cut
// face's flat light, the cache's static light). Returns whether it still traces rays.
bool PacketIntegrator::ShadeSurface(int l) {
    const Eigen::Vector3f geometric = FacingNormal(primary_.hit, l, dir_[l]);
    const Eigen::Vector3f pt = cam_.eye + primary_.ray.tfar[l] * dir_[l];
    const unsigned instance =
        reuse_.build ? RenderWorld::kStaticInstance : primary_.hit.instID[0][l];
    if (reuse_.build) hit_box_[l].extend(pt);
    // Rays leave off the geometric normal; the skinned body shades with its smooth one.
    point_[l] = pt + kEpsilon * geometric;
    const Eigen::Vector3f n = normal_[l] = SmoothNormal(instance, l, geometric);
    ++hits_[l];
    normal_sum_[l] += n;
    depth_sum_[l] += primary_.ray.tfar[l];
    cached_[l] = cache_ && instance == RenderWorld::kStaticInstance && !cap_[l];
    albedo_sum_[l] += albedo_[l] = HitAlbedo(l, instance, pt, n);
    if (cached_[l])
        sum_[l] += albedo_[l].cwiseProduct(
            cache_->Light(primary_.hit.geomID[l], primary_.hit.primID[l], pt, n));
    // A cut face, inside the solid where no light reaches, lit flat by half the sky so it
    // reads as the obstacle's section; the cache knows only the obstacles' surfaces.
    if (cap_[l]) {
        sum_[l] += albedo_[l] * (0.5f * L_.sky + 0.25f * L_.sun);
        return false;
    }
    if (cached_[l]) {
        if (character_.isEmpty()) return false;
        NearTheCharacter(l);
    }
    stochastic_[l] = stochastic_[l] || !cached_[l] || near_sky_[l] || near_sun_[l];
    return true;
}

// Of the lanes in `candidates` (rays set in shadow_), the ones the moving shapes occlude and
// the static scene leaves open: the light the character takes away.
void PacketIntegrator::CharacterOccludes(int* candidates, float tfar, bool* takes,
                                         Counters& count) {
    for (int l = 0; l < kLanes; ++l) takes[l] = false;
    rtcInitIntersectContext(&context_);
    rtcOccluded16(candidates, world_.dynamic_scene(), &context_, &shadow_);
    alignas(64) int check[kLanes] = {};
    int checks = 0;
    for (int l = 0; l < kLanes; ++l) {
        if (!candidates[l] || shadow_.tfar[l] >= 0) continue;
        check[l] = -1;
        ++checks;
        SetRay(shadow_, l, point_[l], ray_dir_[l], tfar);
    }
    if (checks == 0) return;
    count.character += static_cast<std::uint64_t>(checks);
    rtcInitIntersectContext(&context_);
    rtcOccluded16(check, world_.static_scene(), &context_, &shadow_);
    for (int l = 0; l < kLanes; ++l) takes[l] = check[l] && shadow_.tfar[l] >= 0;
}

// Sun: one shadow ray a sample, towards a stratified point of the sun's disc.
void PacketIntegrator::TraceSun(int sample, Counters& count) {
    std::uint64_t t0 = Ticks();
    alignas(64) int sun_valid[kLanes] = {};
    alignas(64) int char_valid[kLanes] = {};
    bool lit[kLanes] = {};
    int full = 0, character = 0;
    for (int l = 0; l < kLanes; ++l) {
        if (!shade_[l] || (cached_[l] && !near_sun_[l])) continue;
        PixelPlan& p = plan_[l];
        Eigen::Vector3f ls = to_sun_;
        if (sun_radius_ > 0) {
            const float u1 = Stratum(1, sample, p);
            ls = SunDirection(to_sun_, sun_t_, sun_b_, sun_radius_, u1, p.rng.Next());
        }
        ray_dir_[l] = ls;
        if (normal_[l].dot(ls) <= 0) continue;
        if (cached_[l]) {
            if (!s_.shadows || !RayMeetsBox(point_[l], ls, 1e30f, character_)) continue;
            char_valid[l] = -1;
            ++character;
            SetRay(shadow_, l, point_[l], ls, 1e30f);
            continue;
        }
        lit[l] = true;
        if (!s_.shadows) continue;
        sun_valid[l] = -1;
        ++full;
    }
    if (character > 0) {
        std::uint64_t t1 = Ticks();
        count.ticks[kShadow] += t1 - t0;
        count.character += static_cast<std::uint64_t>(character);
        bool takes[kLanes];
        CharacterOccludes(char_valid, 1e30f, takes, count);
        for (int l = 0; l < kLanes; ++l)
            if (takes[l]) sum_[l] -= albedo_[l] * (L_.sun * normal_[l].dot(ray_dir_[l]));
        Lap(count, kCharacter, t1);
        t0 = t1;
    }
    if (full > 0) {
        count.shadow += static_cast<std::uint64_t>(full);
        for (int l = 0; l < kLanes; ++l)
            if (sun_valid[l]) SetRay(shadow_, l, point_[l], ray_dir_[l], 1e30f);
        rtcInitIntersectContext(&context_);
        rtcOccluded16(sun_valid, world_.scene(), &context_, &shadow_);
        for (int l = 0; l < kLanes; ++l)
            if (sun_valid[l] && shadow_.tfar[l] < 0) lit[l] = false;  // -inf: occluded
    }
    for (int l = 0; l < kLanes; ++l)
        if (lit[l]) sum_[l] += albedo_[l] * (L_.sun * normal_[l].dot(ray_dir_[l]));
    Lap(count, kShadow, t0);
}

// Sky: cosine-weighted rays, occluded within ao_distance_m.
void PacketIntegrator::TraceSky(int sample, Counters& count) {
    if (L_.sky <= 0) return;
    std::uint64_t t0 = Ticks();
    const int rays = std::max(1, s_.ao_per_sample);
    const float weight = L_.sky / static_cast<float>(rays);
    for (int k = 0; k < rays; ++k) {
        alignas(64) int full_valid[kLanes] = {};
        alignas(64) int char_valid[kLanes] = {};
        int full = 0, character = 0;
        for (int l = 0; l < kLanes; ++l) {
            if (!shade_[l] || (cached_[l] && !near_sky_[l])) continue;
            PixelPlan& p = plan_[l];
            const float u1 = k == 0 ? Stratum(2, sample, p) : p.rng.Next();
            ray_dir_[l] = CosineDirection(normal_[l], u1, p.rng.Next());
            if (!cached_[l]) {
                full_valid[l] = -1;
                ++full;
            } else if (RayMeetsBox(point_[l], ray_dir_[l], L_.ao_distance_m, character_)) {
                char_valid[l] = -1;
                ++character;
            }
        }
        if (character > 0) {
            std::uint64_t t1 = Ticks();
            count.ticks[kSky] += t1 - t0;
            count.character += static_cast<std::uint64_t>(character);
            for (int l = 0; l < kLanes; ++l)
                if (char_valid[l]) SetRay(shadow_, l, point_[l], ray_dir_[l], L_.ao_distance_m);
            bool takes[kLanes];
            CharacterOccludes(char_valid, L_.ao_distance_m, takes, count);
            for (int l = 0; l < kLanes; ++l) {
                if (!takes[l]) continue;
                sum_[l] -= weight * albedo_[l].cwiseProduct(
                                        Gradient(L_.sky_horizon, L_.sky_zenith, ray_dir_[l].z()));
            }
            Lap(count, kCharacter, t1);
            t0 = t1;
        }
        if (full == 0) continue;
        count.ao += static_cast<std::uint64_t>(full);
        for (int l = 0; l < kLanes; ++l)
            if (full_valid[l]) SetRay(shadow_, l, point_[l], ray_dir_[l], L_.ao_distance_m);
        rtcInitIntersectContext(&context_);
        rtcOccluded16(full_valid, world_.scene(), &context_, &shadow_);
        for (int l = 0; l < kLanes; ++l) {
            if (!full_valid[l] || shadow_.tfar[l] < 0) continue;
            sum_[l] += weight * albedo_[l].cwiseProduct(
                                    Gradient(L_.sky_horizon, L_.sky_zenith, ray_dir_[l].z()));
        }
    }
    Lap(count, kSky, t0);
}

}  // namespace mocapnav::render::detail
