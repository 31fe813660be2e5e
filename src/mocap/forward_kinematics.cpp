#include "mocap/forward_kinematics.h"

#include <cmath>
#include <vector>

namespace mocapnav::mocap {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

Eigen::Matrix3d AxisRotation(int axis, double degrees) {
    const double a = degrees * kDegToRad;
    const double c = std::cos(a), s = std::sin(a);
    Eigen::Matrix3d r;
    switch (axis) {
        case 0:
            r << 1, 0, 0, 0, c, -s, 0, s, c;
            break;
        case 1:
            r << c, 0, s, 0, 1, 0, -s, 0, c;
            break;
        default:
            r << c, -s, 0, s, c, 0, 0, 0, 1;
            break;
    }
    return r;
}

}  // namespace

Eigen::Matrix3d LocalRotation(const Skeleton& skeleton, const double* row, int j) {
    const JointChannels& jc = skeleton.channels(j);
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    for (int k = 0; k < jc.num_rotations; ++k) {
        const auto kk = static_cast<size_t>(k);
        r = r * AxisRotation(jc.rotation_axis[kk], row[jc.rotation_index[kk]]);
    }
    return r;
}

Eigen::Vector3d LocalTranslation(const Skeleton& skeleton, const double* row, int j) {
    const JointChannels& jc = skeleton.channels(j);
    Eigen::Vector3d t = skeleton.offset(j);
    for (int a = 0; a < 3; ++a) {
        const int idx = jc.position[static_cast<size_t>(a)];
        if (idx >= 0) t[a] = row[idx];
    }
    return t;
}

namespace {

// World rotation and position of every joint in the file's axes and units.
void FileFrameKinematics(const Skeleton& skeleton, const double* row,
                         std::vector<Eigen::Matrix3d>& rotation,
                         std::vector<Eigen::Vector3d>& position) {
    const int n = skeleton.num_joints();
    rotation.resize(static_cast<size_t>(n));
    position.resize(static_cast<size_t>(n));
    for (int j = 0; j < n; ++j) {
        const auto jj = static_cast<size_t>(j);
        const int p = skeleton.parent(j);
        const Eigen::Vector3d t = LocalTranslation(skeleton, row, j);
        if (p < 0) {
            position[jj] = t;
            rotation[jj] = LocalRotation(skeleton, row, j);
        } else {
            const auto pp = static_cast<size_t>(p);
            position[jj] = position[pp] + rotation[pp] * t;
            rotation[jj] = skeleton.channels(j).num_rotations
                               ? Eigen::Matrix3d(rotation[pp] * LocalRotation(skeleton, row, j))
                               : rotation[pp];
        }
    }
}

}  // namespace

void ComputeFramePositions(const Skeleton& skeleton, const double* row,
                           const Eigen::Affine3d& scene_from_file,
                           Eigen::Ref<Eigen::Matrix3Xd> out) {
    thread_local std::vector<Eigen::Matrix3d> rotation;
    thread_local std::vector<Eigen::Vector3d> position;
    FileFrameKinematics(skeleton, row, rotation, position);
    for (size_t j = 0; j < position.size(); ++j)
        out.col(static_cast<long>(j)) = scene_from_file * position[j];
}

void ComputeFrameTransforms(const Skeleton& skeleton, const double* row,
                            const Eigen::Affine3d& scene_from_file, JointTransforms& out) {
    thread_local std::vector<Eigen::Matrix3d> rotation;
    thread_local std::vector<Eigen::Vector3d> position;
    FileFrameKinematics(skeleton, row, rotation, position);
    // The file's axes turn into the scene's by a rotation times a scale; conjugating by the
    // rotation alone gives the joint's rotation in scene axes.
    const Eigen::Matrix3d linear = scene_from_file.linear();
    const Eigen::Matrix3d axes = linear / std::cbrt(linear.determinant());
    out.rotation.resize(position.size());
    out.position.resize(3, static_cast<long>(position.size()));
    for (size_t j = 0; j < position.size(); ++j) {
        out.rotation[j] = Eigen::Quaterniond(axes * rotation[j] * axes.transpose()).normalized();
        out.position.col(static_cast<long>(j)) = scene_from_file * position[j];
    }
}

JointPositions ComputeJointPositions(const Clip& clip) {
    const Skeleton& s = *clip.skeleton;
    JointPositions out(clip.num_frames(), s.num_joints());
    const Eigen::Affine3d scene_from_file = clip.SceneFromFile();
    for (int f = 0; f < clip.num_frames(); ++f) {
        ComputeFramePositions(s, clip.row(f), scene_from_file, out.Frame(f));
    }
    return out;
}

}  // namespace mocapnav::mocap
