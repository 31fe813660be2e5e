#pragma once
// Rotations as rotation vectors (axis * angle): the quaternion log and exp that offsets between
// orientations are averaged, carried and eased in.

#include <Eigen/Geometry>

namespace mocapnav::anim {

// Rotation vector of q, taking the short way round.
inline Eigen::Vector3d Log(Eigen::Quaterniond q) {
    if (q.w() < 0) q.coeffs() = -q.coeffs();
    const Eigen::AngleAxisd aa(q);
    return aa.axis() * aa.angle();
}

inline Eigen::Quaterniond Exp(const Eigen::Vector3d& v) {
    const double angle = v.norm();
    return angle < 1e-12 ? Eigen::Quaterniond::Identity()
                         : Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle));
}

}  // namespace mocapnav::anim
