#pragma once
// The one scene convention of mocapnav, named once: metres, right-handed, Z up, floor z = 0.
// Every module works in it; data in other conventions (BVH: +Y up, file units) is converted
// when it is loaded.

#include <Eigen/Core>

namespace mocapnav::core {

// Index of the up axis in scene coordinates.
inline constexpr int kUpAxis = 2;

// The rotation that takes a right-handed +Y-up frame (BVH) into the scene's Z-up frame:
// (x, y, z) -> (x, -z, y). Forward +Z in a BVH file becomes -Y in the scene.
inline Eigen::Matrix3d SceneFromYUp() {
    Eigen::Matrix3d m;
    m << 1, 0, 0,  //
        0, 0, -1,  //
        0, 1, 0;
    return m;
}

// Height of a scene point.
inline double Height(const Eigen::Vector3d& p) { return p[kUpAxis]; }

}  // namespace mocapnav::core
