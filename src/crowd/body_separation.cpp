#include "crowd/body_separation.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.h"

namespace mocapnav::crowd {
namespace {

// The distance between segments p0-p1 and q0-q1 (Ericson, Real-Time Collision Detection 5.1.9).
double SegmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                       const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
    const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    constexpr double kTiny = 1e-12;
    double s = 0, t = 0;
    if (a <= kTiny && e <= kTiny) return r.norm();
    if (a <= kTiny) {
        t = std::clamp(f / e, 0.0, 1.0);
    } else {
        const double c = d1.dot(r);
        if (e <= kTiny) {
            s = std::clamp(-c / a, 0.0, 1.0);
        } else {
            const double b = d1.dot(d2), denom = a * e - b * b;
            s = denom > kTiny ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
            t = (b * s + f) / e;
            if (t < 0) {
                t = 0;
                s = std::clamp(-c / a, 0.0, 1.0);
            } else if (t > 1) {
                t = 1;
                s = std::clamp((b - c) / a, 0.0, 1.0);
            }
        }
    }
    return ((p0 + s * d1) - (q0 + t * d2)).norm();
}

struct Sphere {
    Eigen::Vector3d centre;
    double radius;
};

Sphere Bound(const std::vector<Capsule>& body) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = -lo;
    for (const Capsule& c : body) {
        lo = lo.cwiseMin(c.a).cwiseMin(c.b);
        hi = hi.cwiseMax(c.a).cwiseMax(c.b);
    }
    Sphere s{0.5 * (lo + hi), 0};
    for (const Capsule& c : body)
        s.radius = std::max(
            {s.radius, (c.a - s.centre).norm() + c.radius_m, (c.b - s.centre).norm() + c.radius_m});
    return s;
}

double BodyGap(const std::vector<Capsule>& x, const std::vector<Capsule>& y) {
    double best = std::numeric_limits<double>::infinity();
    for (const Capsule& c : x)
        for (const Capsule& d : y) best = std::min(best, CapsuleGap(c, d));
    return best;
}

}  // namespace

int LocalFrame(int frame, int first, int frames, bool leaves) {
    if (leaves && frame - first >= frames) return -1;
    return std::clamp(frame - first, 0, frames - 1);
}

const std::vector<Capsule>* BodyTrack::At(int frame) const {
    const int k = LocalFrame(frame, first_frame, static_cast<int>(poses.size()), leaves);
    return k < 0 ? nullptr : &poses[static_cast<size_t>(k)];
}

double CapsuleGap(const Capsule& x, const Capsule& y) {
    return SegmentDistance(x.a, x.b, y.a, y.b) - x.radius_m - y.radius_m;
}

SeparationReport CheckSeparation(const std::vector<BodyTrack>& bodies, int frames,
                                 double margin_m) {
    SeparationReport r;
    for (const BodyTrack& b : bodies) MOCAPNAV_CHECK(!b.poses.empty(), "a body needs a pose");
    std::map<std::pair<int, int>, size_t> open;  // pair -> its run in r.under_margin
    std::vector<Sphere> spheres(bodies.size());
    for (int f = 0; f < frames; ++f) {
        for (size_t i = 0; i < bodies.size(); ++i)
            spheres[i] = bodies[i].At(f) ? Bound(*bodies[i].At(f)) : Sphere{{}, -1};
        std::map<std::pair<int, int>, size_t> still;
        for (size_t i = 0; i < bodies.size(); ++i) {
            for (size_t j = i + 1; j < bodies.size(); ++j) {
                if (spheres[i].radius < 0 || spheres[j].radius < 0) continue;  // one has left
                const double reach = spheres[i].radius + spheres[j].radius + margin_m;
                if ((spheres[i].centre - spheres[j].centre).squaredNorm() >= reach * reach)
                    continue;
                ++r.pairs_measured;
                const double gap = BodyGap(*bodies[i].At(f), *bodies[j].At(f));
                const int a = static_cast<int>(i), b = static_cast<int>(j), fi = f;
                if (gap < r.min_m) {
                    r.min_m = gap;
                    r.a = a;
                    r.b = b;
                    r.frame = fi;
                }
                if (gap >= margin_m) continue;
                auto it = open.find({a, b});
                if (it == open.end()) {
                    r.under_margin.push_back({a, b, fi, fi, gap});
                    still[{a, b}] = r.under_margin.size() - 1;
                } else {
                    SeparationReport::Run& run = r.under_margin[it->second];
                    run.last_frame = fi;
                    run.min_m = std::min(run.min_m, gap);
                    still[{a, b}] = it->second;
                }
            }
        }
        open = std::move(still);
    }
    return r;
}

}  // namespace mocapnav::crowd
