#pragma once
// Unit dual quaternions for skinning (Kavan et al., "Geometric skinning with approximate dual
// quaternion blending", 2008): a rigid transform as real + eps dual, blended linearly with the
// signs of the real parts aligned, then normalised. Unlike blended matrices it keeps the
// volume at twisted forearms and bent elbows.

#include <Eigen/Geometry>

namespace mocapnav::body {

struct DualQuaternion {
    Eigen::Vector4f real{0, 0, 0, 1};  // x, y, z, w
    Eigen::Vector4f dual{0, 0, 0, 0};

    static DualQuaternion FromRigid(const Eigen::Quaternionf& q, const Eigen::Vector3f& t) {
        DualQuaternion d;
        d.real = q.coeffs();
        // dual = 0.5 * (t, 0) * q
        const Eigen::Quaternionf tq(0, t.x(), t.y(), t.z());
        d.dual = 0.5f * (tq * q).coeffs();
        return d;
    }
    void AddWeighted(const DualQuaternion& d, float w) {
        const float sign = real.dot(d.real) < 0 ? -1.0f : 1.0f;
        real += sign * w * d.real;
        dual += sign * w * d.dual;
    }
    // Normalises the blend and applies it to a point and a direction.
    void Apply(Eigen::Vector3f& point) const {
        const float len = real.norm();
        const Eigen::Vector3f r = real.head<3>() / len, dv = dual.head<3>() / len;
        const float rw = real.w() / len, dw = dual.w() / len;
        // Rotation: p + 2 r x (r x p + w p); translation: 2 (w_r d - w_d r + r x d).
        point += 2.0f * r.cross(r.cross(point) + rw * point);
        point += 2.0f * (rw * dv - dw * r + r.cross(dv));
    }
};

}  // namespace mocapnav::body
