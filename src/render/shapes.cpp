#include "render/shapes.h"

#include <cmath>

namespace mocapnav::render {

void DynamicShapes::Append(const DynamicShapes& other) {
    capsules.insert(capsules.end(), other.capsules.begin(), other.capsules.end());
    spheres.insert(spheres.end(), other.spheres.begin(), other.spheres.end());
    meshes.insert(meshes.end(), other.meshes.begin(), other.meshes.end());
}

Mesh FloorStrip(const std::vector<Eigen::Vector2f>& points, float width_m, float lift_m,
                const std::vector<Rgb>& segment_colors, const Rgb& color) {
    Mesh m;
    m.color = color;
    const int n = static_cast<int>(points.size());
    if (n < 2) return m;
    // Left and right edge points, offset along the averaged normal of the adjacent segments
    // so consecutive quads share edges (no gaps or overlaps at bends).
    for (int i = 0; i < n; ++i) {
        const Eigen::Vector2f prev = points[static_cast<size_t>(std::max(0, i - 1))];
        const Eigen::Vector2f next = points[static_cast<size_t>(std::min(n - 1, i + 1))];
        Eigen::Vector2f t = next - prev;
        if (t.norm() < 1e-9f) t = Eigen::Vector2f::UnitX();
        t.normalize();
        const Eigen::Vector2f normal(-t.y(), t.x());
        const Eigen::Vector2f p = points[static_cast<size_t>(i)];
        const Eigen::Vector2f l = p + 0.5f * width_m * normal, r = p - 0.5f * width_m * normal;
        m.vertices.emplace_back(l.x(), l.y(), lift_m);
        m.vertices.emplace_back(r.x(), r.y(), lift_m);
    }
    for (int i = 0; i + 1 < n; ++i) {
        const int a = 2 * i, b = 2 * i + 1, c = 2 * i + 2, d = 2 * i + 3;
        m.triangles.emplace_back(a, b, d);
        m.triangles.emplace_back(a, d, c);
        if (!segment_colors.empty()) {
            const Rgb& col =
                segment_colors[std::min(segment_colors.size() - 1, static_cast<size_t>(i))];
            m.triangle_colors.push_back(col);
            m.triangle_colors.push_back(col);
        }
    }
    return m;
}

void AppendWireBox(const Eigen::Vector3f& center, const Eigen::Vector3f& size, float yaw_rad,
                   float radius_m, const Rgb& color, DynamicShapes& out) {
    const float c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    auto corner = [&](int k) {
        const Eigen::Vector3f local(((k & 1) ? 0.5f : -0.5f) * size.x(),
                                    ((k & 2) ? 0.5f : -0.5f) * size.y(),
                                    ((k & 4) ? 0.5f : -0.5f) * size.z());
        return Eigen::Vector3f(center.x() + c * local.x() - s * local.y(),
                               center.y() + s * local.x() + c * local.y(), center.z() + local.z());
    };
    for (int k = 0; k < 8; ++k) {
        for (int bit : {1, 2, 4}) {
            if (k & bit) continue;  // each edge once, from its lower corner
            out.capsules.push_back({corner(k), corner(k | bit), radius_m, radius_m, color});
        }
    }
}

}  // namespace mocapnav::render
