#include "anim/pose.h"

#include <cmath>

#include "mocap/forward_kinematics.h"

namespace mocapnav::anim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadToDeg = 180.0 / kPi;

double WrapNear(double angle, double reference) {
    return angle + 2 * kPi * std::round((reference - angle) / (2 * kPi));
}

}  // namespace

Pose PoseFromChannels(const mocap::Skeleton& s, const double* row) {
    Pose p;
    p.rotations.resize(static_cast<size_t>(s.num_joints()));
    for (int j = 0; j < s.num_joints(); ++j)
        p.rotations[static_cast<size_t>(j)] = Eigen::Quaterniond(mocap::LocalRotation(s, row, j));
    p.root_position = mocap::LocalTranslation(s, row, 0);
    return p;
}

void PoseToChannels(const mocap::Skeleton& s, const Pose& p, const double* previous, double* row) {
    for (int j = 0; j < s.num_joints(); ++j) {
        const mocap::JointChannels& jc = s.channels(j);
        for (int a = 0; a < 3; ++a) {
            const int idx = jc.position[static_cast<size_t>(a)];
            if (idx >= 0) row[idx] = j == 0 ? p.root_position[a] : s.offset(j)[a];
        }
        if (jc.num_rotations != 3) continue;
        const Eigen::Matrix3d r = p.rotations[static_cast<size_t>(j)].toRotationMatrix();
        const int a0 = jc.rotation_axis[0], a1 = jc.rotation_axis[1], a2 = jc.rotation_axis[2];
        const Eigen::Vector3d e = r.eulerAngles(a0, a1, a2);  // r = R_a0(e0) R_a1(e1) R_a2(e2)
        // The other solution of a Tait-Bryan decomposition: (e0 + pi, pi - e1, e2 + pi).
        Eigen::Vector3d candidates[2] = {e, Eigen::Vector3d(e[0] + kPi, kPi - e[1], e[2] + kPi)};
        int best = 0;
        if (previous) {
            double best_cost = 1e300;
            for (int c = 0; c < 2; ++c) {
                double cost = 0;
                for (int k = 0; k < 3; ++k) {
                    const double ref =
                        previous[jc.rotation_index[static_cast<size_t>(k)]] / kRadToDeg;
                    candidates[c][k] = WrapNear(candidates[c][k], ref);
                    cost += std::abs(candidates[c][k] - ref);
                }
                if (cost < best_cost) {
                    best_cost = cost;
                    best = c;
                }
            }
        } else {
            for (int c = 0; c < 2; ++c) {
                for (int k = 0; k < 3; ++k)
                    candidates[c][k] = std::remainder(candidates[c][k], 2 * kPi);
            }
            best = candidates[1].cwiseAbs().sum() < candidates[0].cwiseAbs().sum() ? 1 : 0;
        }
        for (int k = 0; k < 3; ++k)
            row[jc.rotation_index[static_cast<size_t>(k)]] = candidates[best][k] * kRadToDeg;
    }
}

void PoseJointRotations(const mocap::Skeleton& s, const Pose& p,
                        std::vector<Eigen::Quaterniond>& out) {
    out.resize(static_cast<size_t>(s.num_joints()));
    for (int j = 0; j < s.num_joints(); ++j) {
        const int parent = s.parent(j);
        out[static_cast<size_t>(j)] =
            parent < 0 ? p.rotations[0]
                       : out[static_cast<size_t>(parent)] * p.rotations[static_cast<size_t>(j)];
    }
}

void PoseJointPositions(const mocap::Skeleton& s, const Pose& p, Eigen::Matrix3Xd& out) {
    thread_local std::vector<Eigen::Quaterniond> world;
    PoseJointRotations(s, p, world);
    out.resize(3, s.num_joints());
    for (int j = 0; j < s.num_joints(); ++j) {
        const int parent = s.parent(j);
        out.col(j) = parent < 0 ? p.root_position
                                : Eigen::Vector3d(out.col(parent) +
                                                  world[static_cast<size_t>(parent)] * s.offset(j));
    }
}

Pose Interpolate(const Pose& a, const Pose& b, double t) {
    Pose out;
    out.root_position = (1 - t) * a.root_position + t * b.root_position;
    out.rotations.resize(a.rotations.size());
    for (size_t j = 0; j < a.rotations.size(); ++j)
        out.rotations[j] = a.rotations[j].slerp(t, b.rotations[j]);
    return out;
}

Pose Blend(const std::vector<const Pose*>& poses, const std::vector<double>& weights) {
    Pose out;
    const size_t joints = poses[0]->rotations.size();
    out.rotations.assign(joints, Eigen::Quaterniond(0, 0, 0, 0));
    double total = 0;
    for (double w : weights) total += w;
    for (size_t i = 0; i < poses.size(); ++i) {
        const double w = weights[i] / total;
        out.root_position += w * poses[i]->root_position;
        for (size_t j = 0; j < joints; ++j) {
            Eigen::Quaterniond q = poses[i]->rotations[j];
            if (q.dot(poses[0]->rotations[j]) < 0) q.coeffs() = -q.coeffs();
            out.rotations[j].coeffs() += w * q.coeffs();
        }
    }
    for (auto& q : out.rotations) q.normalize();
    return out;
}

double PoseDistance(const Pose& a, const Pose& b, double unit_to_m) {
    double d = 10 * std::abs(a.root_position.y() - b.root_position.y()) * unit_to_m;
    for (size_t j = 0; j < a.rotations.size(); ++j)
        d += a.rotations[j].angularDistance(b.rotations[j]);
    return d;
}

double FacingYaw(const Eigen::Quaterniond& q) {
    const Eigen::Vector3d f = q * Eigen::Vector3d::UnitZ();
    return std::atan2(f.x(), f.z());
}

double TwistYaw(const Eigen::Quaterniond& q) { return 2 * std::atan2(q.y(), q.w()); }

Eigen::Quaterniond YawRotation(double yaw) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()));
}

}  // namespace mocapnav::anim
