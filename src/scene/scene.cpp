#include "scene/scene.h"

#include <cmath>

#include <fmt/format.h>

namespace mocapnav::scene {

Eigen::Vector3d TriangleMesh::Min() const {
    Eigen::Vector3d m = Eigen::Vector3d::Constant(1e300);
    for (const auto& v : vertices) m = m.cwiseMin(v);
    return m;
}

Eigen::Vector3d TriangleMesh::Max() const {
    Eigen::Vector3d m = Eigen::Vector3d::Constant(-1e300);
    for (const auto& v : vertices) m = m.cwiseMax(v);
    return m;
}

TriangleMesh BoxMesh(const Eigen::Vector3d& center, const Eigen::Vector3d& size, double yaw_rad) {
    TriangleMesh m;
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d local(((i & 1) ? 0.5 : -0.5) * size.x(),
                                    ((i & 2) ? 0.5 : -0.5) * size.y(),
                                    ((i & 4) ? 0.5 : -0.5) * size.z());
        m.vertices.push_back(center + Eigen::Vector3d(c * local.x() - s * local.y(),
                                                      s * local.x() + c * local.y(), local.z()));
    }
    // Outward-facing quads split into triangles (counter-clockwise seen from outside).
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        m.triangles.push_back({q[0], q[1], q[2]});
        m.triangles.push_back({q[0], q[2], q[3]});
    }
    return m;
}

std::string Obstacle::ToString() const {
    return fmt::format(
        "Obstacle({} at ({:.2f}, {:.2f}, {:.2f}) size ({:.2f}, {:.2f}, {:.2f}), {} triangles, {})",
        kind == Kind::kBox ? "box" : "mesh " + file.filename().string(), center.x(), center.y(),
        center.z(), size.x(), size.y(), size.z(), mesh.triangles.size(), where.ToString());
}

std::string Scene::ToString() const {
    return fmt::format("Scene('{}', floor [{}, {}] x [{}, {}], {} obstacles, seed {})", name,
                       floor_min.x(), floor_max.x(), floor_min.y(), floor_max.y(), obstacles.size(),
                       seed);
}

}  // namespace mocapnav::scene
