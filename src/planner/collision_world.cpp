#include "planner/collision_world.h"

#include <algorithm>
#include <cmath>

namespace mocapnav::planner {
namespace {

// Separating-axis test of two oriented rectangles.
bool RectanglesOverlap(const Footprint& f, const Eigen::Vector2d& c, const Eigen::Vector2d& ax,
                       const Eigen::Vector2d& ay, double hx, double hy) {
    const Eigen::Vector2d fy(-f.forward.y(), f.forward.x());
    const Eigen::Vector2d d = c - f.center;
    const Eigen::Vector2d axes[4] = {f.forward, fy, ax, ay};
    for (const Eigen::Vector2d& n : axes) {
        const double rf =
            f.half_depth * std::abs(n.dot(f.forward)) + f.half_width * std::abs(n.dot(fy));
        const double ro = hx * std::abs(n.dot(ax)) + hy * std::abs(n.dot(ay));
        if (std::abs(n.dot(d)) > rf + ro) return false;
    }
    return true;
}

// Clips a triangle to the footprint's prism; extends [lo, hi] by the z range of what is left.
void ClipTriangle(const Footprint& f, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                  const Eigen::Vector3d& c, double& lo, double& hi) {
    const Eigen::Vector2d fy(-f.forward.y(), f.forward.x());
    // Four half-planes: n.p <= n.center + half.
    const std::pair<Eigen::Vector2d, double> planes[4] = {
        {f.forward, f.forward.dot(f.center) + f.half_depth},
        {-f.forward, -f.forward.dot(f.center) + f.half_depth},
        {fy, fy.dot(f.center) + f.half_width},
        {-fy, -fy.dot(f.center) + f.half_width}};
    Eigen::Vector3d poly[12] = {a, b, c};
    int n = 3;
    for (const auto& [normal, offset] : planes) {
        Eigen::Vector3d out[12];
        int m = 0;
        for (int i = 0; i < n; ++i) {
            const Eigen::Vector3d& p = poly[i];
            const Eigen::Vector3d& q = poly[(i + 1) % n];
            const double dp = normal.dot(p.head<2>()) - offset,
                         dq = normal.dot(q.head<2>()) - offset;
            if (dp <= 0) out[m++] = p;
            if ((dp < 0) != (dq < 0) && dp != dq) out[m++] = p + (q - p) * (dp / (dp - dq));
        }
        n = m;
        if (n == 0) return;
        std::copy(out, out + n, poly);
    }
    for (int i = 0; i < n; ++i) {
        lo = std::min(lo, poly[i].z());
        hi = std::max(hi, poly[i].z());
    }
}

}  // namespace

std::array<Eigen::Vector2d, 4> Footprint::Corners() const {
    const Eigen::Vector2d side(-forward.y(), forward.x());
    const Eigen::Vector2d a = forward * half_depth, b = side * half_width;
    return {center + a + b, center + a - b, center - a - b, center - a + b};
}

// A mesh's triangles, each in a grid of its floor bounds: a footprint clips the few triangles
// near it (cells of about the triangles' mean spacing, 0.1 to 1 m), not all of a room's.
CollisionWorld::MeshObstacle CollisionWorld::MeshObstacleOf(const scene::TriangleMesh& mesh) {
    const Eigen::Vector2d lo = mesh.Min().head<2>(), hi = mesh.Max().head<2>();
    const double area = std::max(1e-6, (hi - lo).prod());
    MeshObstacle m{
        {},
        {},
        {},
        lo,
        hi,
        scene::FloorGrid(std::clamp(
            std::sqrt(area / static_cast<double>(std::max<size_t>(1, mesh.triangles.size()))), 0.1,
            1.0))};
    for (const auto& t : mesh.triangles) {
        const Eigen::Vector3d& a = mesh.vertices[static_cast<size_t>(t[0])];
        const Eigen::Vector3d& b = mesh.vertices[static_cast<size_t>(t[1])];
        const Eigen::Vector3d& c = mesh.vertices[static_cast<size_t>(t[2])];
        m.triangles.Insert(static_cast<int>(m.a.size()),
                           a.head<2>().cwiseMin(b.head<2>()).cwiseMin(c.head<2>()),
                           a.head<2>().cwiseMax(b.head<2>()).cwiseMax(c.head<2>()));
        m.a.push_back(a);
        m.b.push_back(b);
        m.c.push_back(c);
    }
    return m;
}

CollisionWorld::CollisionWorld(const scene::Scene& scene)
    : floor_min_(scene.floor_min), floor_max_(scene.floor_max) {
    for (const scene::Obstacle& o : scene.obstacles) {
        if (o.kind == scene::Obstacle::Kind::kBox) {
            BoxObstacle b;
            b.center = o.center.head<2>();
            b.axis_x = Eigen::Vector2d(std::cos(o.yaw_rad), std::sin(o.yaw_rad));
            b.axis_y = Eigen::Vector2d(-b.axis_x.y(), b.axis_x.x());
            b.half_x = 0.5 * o.size.x();
            b.half_y = 0.5 * o.size.y();
            b.z = {o.center.z() - 0.5 * o.size.z(), o.center.z() + 0.5 * o.size.z()};
            b.radius = std::hypot(b.half_x, b.half_y);
            box_grid_.Insert(static_cast<int>(boxes_.size()),
                             b.center - Eigen::Vector2d::Constant(b.radius),
                             b.center + Eigen::Vector2d::Constant(b.radius));
            boxes_.push_back(b);
        } else {
            meshes_.push_back(MeshObstacleOf(o.mesh));
        }
    }
}

void CollisionWorld::TestBox(const BoxObstacle& b, const Footprint& f, double fr,
                             std::vector<Interval>& out) const {
    tests_.fetch_add(1, std::memory_order_relaxed);
    if ((b.center - f.center).squaredNorm() > (b.radius + fr) * (b.radius + fr)) return;
    if (RectanglesOverlap(f, b.center, b.axis_x, b.axis_y, b.half_x, b.half_y)) out.push_back(b.z);
}

void CollisionWorld::TestMesh(const MeshObstacle& m, const Footprint& f, double fr,
                              std::vector<Interval>& out) const {
    tests_.fetch_add(1, std::memory_order_relaxed);
    if (f.center.x() + fr < m.min.x() || f.center.x() - fr > m.max.x() ||
        f.center.y() + fr < m.min.y() || f.center.y() - fr > m.max.y()) {
        return;
    }
    double lo = 1e300, hi = -1e300;
    thread_local std::vector<int> near;
    m.triangles.Query(f.center - Eigen::Vector2d::Constant(fr),
                      f.center + Eigen::Vector2d::Constant(fr), near);
    for (const int i : near) {
        const auto t = static_cast<size_t>(i);
        ClipTriangle(f, m.a[t], m.b[t], m.c[t], lo, hi);
    }
    if (lo <= hi) out.push_back({lo, hi});
}

void CollisionWorld::Intervals(const Footprint& f, std::vector<Interval>& out) const {
    const double fr = std::sqrt(f.half_depth * f.half_depth + f.half_width * f.half_width);
    thread_local std::vector<int> near;
    box_grid_.Query(f.center - Eigen::Vector2d::Constant(fr),
                    f.center + Eigen::Vector2d::Constant(fr), near);
    for (const int i : near) TestBox(boxes_[static_cast<size_t>(i)], f, fr, out);
    for (const MeshObstacle& m : meshes_) TestMesh(m, f, fr, out);
}

void CollisionWorld::Near(const Eigen::Vector2d& center, double radius, Candidates& out) const {
    out.boxes.clear();
    out.meshes.clear();
    thread_local std::vector<int> near;
    box_grid_.Query(center - Eigen::Vector2d::Constant(radius),
                    center + Eigen::Vector2d::Constant(radius), near);
    tests_.fetch_add(static_cast<long>(near.size() + meshes_.size()), std::memory_order_relaxed);
    for (const int i : near) {
        const BoxObstacle& b = boxes_[static_cast<size_t>(i)];
        const double r = b.radius + radius;
        if ((b.center - center).squaredNorm() <= r * r) out.boxes.push_back(i);
    }
    for (size_t i = 0; i < meshes_.size(); ++i) {
        const MeshObstacle& m = meshes_[i];
        if (center.x() + radius >= m.min.x() && center.x() - radius <= m.max.x() &&
            center.y() + radius >= m.min.y() && center.y() - radius <= m.max.y()) {
            out.meshes.push_back(static_cast<int>(i));
        }
    }
}

void CollisionWorld::Intervals(const Footprint& f, const Candidates& c,
                               std::vector<Interval>& out) const {
    const double fr = std::sqrt(f.half_depth * f.half_depth + f.half_width * f.half_width);
    for (int i : c.boxes) TestBox(boxes_[static_cast<size_t>(i)], f, fr, out);
    for (int i : c.meshes) TestMesh(meshes_[static_cast<size_t>(i)], f, fr, out);
}

bool CollisionWorld::InsideFloor(const Footprint& f) const {
    for (const Eigen::Vector2d& c : f.Corners()) {
        if (c.x() < floor_min_.x() || c.y() < floor_min_.y() || c.x() > floor_max_.x() ||
            c.y() > floor_max_.y()) {
            return false;
        }
    }
    return true;
}

bool Overlaps(const std::vector<Interval>& intervals, double h, double below, double above) {
    for (const Interval& i : intervals) {
        if (h - below < i.high - kContactM && h + above > i.low + kContactM) return true;
    }
    return false;
}

double FreeHeightAbove(const std::vector<Interval>& intervals, double h, double below,
                       double above) {
    // Each overlap pushes the box up to the interval's top; repeat until nothing overlaps.
    for (size_t guard = 0; guard <= intervals.size(); ++guard) {
        bool moved = false;
        for (const Interval& i : intervals) {
            if (h - below < i.high - kContactM && h + above > i.low + kContactM) {
                h = i.high + below + kContactM;
                moved = true;
            }
        }
        if (!moved) return h;
    }
    return h;
}

double FreeHeightBelow(const std::vector<Interval>& intervals, double h, double below,
                       double above) {
    for (size_t guard = 0; guard <= intervals.size(); ++guard) {
        bool moved = false;
        for (const Interval& i : intervals) {
            if (h - below < i.high - kContactM && h + above > i.low + kContactM) {
                h = i.low - above - kContactM;
                moved = true;
            }
        }
        if (!moved) return h;
    }
    return h;
}

}  // namespace mocapnav::planner
