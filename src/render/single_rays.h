#pragma once
// Single rays through Embree, for the few places that trace one at a time (the lighting
// cache's estimates, the character's visibility, the cut-away's rays past the cut).

#include <limits>

#include <embree3/rtcore.h>
#include <Eigen/Core>

namespace mocapnav::render {

// A ray from o along d over [tnear, tfar], its hit unset.
inline RTCRayHit SingleRay(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float tnear = 0,
                           float tfar = std::numeric_limits<float>::infinity()) {
    RTCRayHit rh{};
    rh.ray.org_x = o.x(), rh.ray.org_y = o.y(), rh.ray.org_z = o.z();
    rh.ray.dir_x = d.x(), rh.ray.dir_y = d.y(), rh.ray.dir_z = d.z();
    rh.ray.tnear = tnear;
    rh.ray.tfar = tfar;
    rh.ray.mask = ~0u;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    return rh;
}

// The first hit of `scene` along the ray (geomID invalid when none).
inline RTCRayHit Intersect(RTCScene scene, RTCRayHit rh) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    rtcIntersect1(scene, &context, &rh);
    return rh;
}

// Distance to the first surface along d within [tnear, tfar], or `miss` when there is none.
inline float HitDistance(RTCScene scene, const Eigen::Vector3f& o, const Eigen::Vector3f& d,
                         float tnear, float tfar, float miss) {
    const RTCRayHit rh = Intersect(scene, SingleRay(o, d, tnear, tfar));
    return rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? miss : rh.ray.tfar;
}

// Whether anything lies along d within [tnear, tfar].
inline bool Occluded(RTCScene scene, const Eigen::Vector3f& o, const Eigen::Vector3f& d,
                     float tnear, float tfar) {
    RTCRayHit rh = SingleRay(o, d, tnear, tfar);
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    rtcOccluded1(scene, &context, &rh.ray);
    return rh.ray.tfar < 0;
}

}  // namespace mocapnav::render
