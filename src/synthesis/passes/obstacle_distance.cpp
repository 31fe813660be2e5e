#include "synthesis/passes/obstacle_distance.h"

#include <algorithm>
#include <cmath>

namespace mocapnav::synthesis {
namespace {

// Signed distance from a point to a box obstacle (negative inside).
double BoxDistance(const scene::Obstacle& o, const Eigen::Vector3d& p) {
    const double c = std::cos(o.yaw_rad), s = std::sin(o.yaw_rad);
    const Eigen::Vector3d d = p - o.center;
    const Eigen::Vector3d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z());
    const Eigen::Vector3d q = local.cwiseAbs() - 0.5 * o.size;
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

double TriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    // Ericson, Real-Time Collision Detection, closest point on a triangle.
    const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return (p - a).norm();
    const Eigen::Vector3d bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return (p - b).norm();
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + ab * (d1 / (d1 - d3)))).norm();
    const Eigen::Vector3d cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return (p - c).norm();
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + ac * (d2 / (d2 - d6)))).norm();
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return (p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))))).norm();
    const double den = 1.0 / (va + vb + vc);
    return (p - (a + ab * (vb * den) + ac * (vc * den))).norm();
}

}  // namespace

Eigen::Vector3d ScenePoint(const CharacterRig& rig, const Eigen::Vector3d& file) {
    return Eigen::Vector3d(file.x(), -file.z(), file.y()) * rig.unit_to_m;
}

Eigen::Vector3d FileMove(const CharacterRig& rig, const Eigen::Vector3d& m) {
    return Eigen::Vector3d(m.x(), m.z(), -m.y()) / rig.unit_to_m;
}

double ObstacleDistance(const scene::Obstacle& o, const Eigen::Vector3d& p, double reach) {
    if (o.kind == scene::Obstacle::Kind::kBox) return BoxDistance(o, p);
    const Eigen::Vector3d lo = o.mesh.Min(), hi = o.mesh.Max();
    if ((p.array() < lo.array() - reach).any() || (p.array() > hi.array() + reach).any())
        return 1e300;
    double best = 1e300;
    for (const auto& t : o.mesh.triangles) {
        best = std::min(best, TriangleDistance(p, o.mesh.vertices[static_cast<size_t>(t[0])],
                                               o.mesh.vertices[static_cast<size_t>(t[1])],
                                               o.mesh.vertices[static_cast<size_t>(t[2])]));
    }
    return best;
}

TriangleTree::TriangleTree(const scene::TriangleMesh& mesh) : mesh_(mesh) {
    const size_t n = mesh.triangles.size();
    std::vector<Eigen::Vector3d> centre(n);
    order_.resize(n);
    for (size_t t = 0; t < n; ++t) {
        centre[t] = Eigen::Vector3d::Zero();
        for (const int v : mesh.triangles[t])
            centre[t] += mesh.vertices[static_cast<size_t>(v)] / 3;
        order_[t] = static_cast<int>(t);
    }
    nodes_.reserve(2 * n / 4 + 2);
    Build(0, static_cast<int>(n), centre);
}

int TriangleTree::Build(int from, int to, const std::vector<Eigen::Vector3d>& centre) {
    const int index = static_cast<int>(nodes_.size());
    nodes_.emplace_back();
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo, clo = lo, chi = hi;
    for (int k = from; k < to; ++k) {
        const int t = order_[static_cast<size_t>(k)];
        for (const int v : mesh_.triangles[static_cast<size_t>(t)]) {
            lo = lo.cwiseMin(mesh_.vertices[static_cast<size_t>(v)]);
            hi = hi.cwiseMax(mesh_.vertices[static_cast<size_t>(v)]);
        }
        clo = clo.cwiseMin(centre[static_cast<size_t>(t)]);
        chi = chi.cwiseMax(centre[static_cast<size_t>(t)]);
    }
    nodes_[static_cast<size_t>(index)].lo = lo;
    nodes_[static_cast<size_t>(index)].hi = hi;
    if (to - from <= 4) {
        nodes_[static_cast<size_t>(index)].first = from;
        nodes_[static_cast<size_t>(index)].count = to - from;
        return index;
    }
    int axis = 0;
    (chi - clo).maxCoeff(&axis);
    const int mid = from + (to - from) / 2;
    std::nth_element(
        order_.begin() + from, order_.begin() + mid, order_.begin() + to, [&](int a, int b) {
            return centre[static_cast<size_t>(a)][axis] < centre[static_cast<size_t>(b)][axis];
        });
    const int left = Build(from, mid, centre), right = Build(mid, to, centre);
    nodes_[static_cast<size_t>(index)].left = left;
    nodes_[static_cast<size_t>(index)].right = right;
    return index;
}

double TriangleTree::Distance(const Eigen::Vector3d& p, double reach) const {
    auto box_distance2 = [&](const Node& n) {
        const Eigen::Vector3d d = (n.lo - p).cwiseMax(p - n.hi).cwiseMax(0.0);
        return d.squaredNorm();
    };
    double best = 1e300, bound = reach * reach;
    thread_local std::vector<int> stack;
    stack.assign(1, 0);
    while (!stack.empty()) {
        const Node& n = nodes_[static_cast<size_t>(stack.back())];
        stack.pop_back();
        if (box_distance2(n) > bound) continue;
        if (n.count > 0) {
            for (int k = n.first; k < n.first + n.count; ++k) {
                const auto& t =
                    mesh_.triangles[static_cast<size_t>(order_[static_cast<size_t>(k)])];
                const double d = TriangleDistance(p, mesh_.vertices[static_cast<size_t>(t[0])],
                                                  mesh_.vertices[static_cast<size_t>(t[1])],
                                                  mesh_.vertices[static_cast<size_t>(t[2])]);
                if (d < best) {
                    best = d;
                    bound = std::min(bound, d * d);
                }
            }
            continue;
        }
        // The nearer child first (pushed last), so that the bound shrinks early.
        const Node &l = nodes_[static_cast<size_t>(n.left)],
                   &r = nodes_[static_cast<size_t>(n.right)];
        const bool left_first = box_distance2(l) <= box_distance2(r);
        stack.push_back(left_first ? n.right : n.left);
        stack.push_back(left_first ? n.left : n.right);
    }
    return best <= reach ? best : 1e300;
}

ObstacleIndex::ObstacleIndex(const scene::Scene& scene) : scene_(scene) {
    for (size_t i = 0; i < scene.obstacles.size(); ++i) {
        const scene::Obstacle& o = scene.obstacles[i];
        Bounds b{o.center, o.center};
        if (o.kind == scene::Obstacle::Kind::kBox) {
            // The footprint's corners turned by the yaw (a box's mesh may not be built).
            const double c = std::cos(o.yaw_rad), s = std::sin(o.yaw_rad);
            const Eigen::Vector3d e(0.5 * (std::abs(c) * o.size.x() + std::abs(s) * o.size.y()),
                                    0.5 * (std::abs(s) * o.size.x() + std::abs(c) * o.size.y()),
                                    0.5 * o.size.z());
            b = {o.center - e, o.center + e};
        } else if (!o.mesh.vertices.empty()) {
            b = {o.mesh.Min(), o.mesh.Max()};
        }
        bounds_.push_back(b);
        grid_.Insert(static_cast<int>(i), b.lo.head<2>(), b.hi.head<2>());
        triangles_.push_back(o.kind == scene::Obstacle::Kind::kMesh && !o.mesh.triangles.empty()
                                 ? std::make_unique<TriangleTree>(o.mesh)
                                 : nullptr);
    }
}

std::vector<const scene::Obstacle*> ObstacleIndex::Near(const Eigen::Vector3d& lo,
                                                        const Eigen::Vector3d& hi,
                                                        double reach) const {
    std::vector<int> found;
    grid_.Query(lo.head<2>() - Eigen::Vector2d::Constant(reach),
                hi.head<2>() + Eigen::Vector2d::Constant(reach), found);
    std::vector<const scene::Obstacle*> out;
    for (const int i : found) {
        const Bounds& b = bounds_[static_cast<size_t>(i)];
        if ((b.lo.array() > hi.array() + reach).any() || (b.hi.array() < lo.array() - reach).any())
            continue;
        out.push_back(&scene_.obstacles[static_cast<size_t>(i)]);
    }
    return out;
}

double ObstacleIndex::Distance(const scene::Obstacle& o, const Eigen::Vector3d& p,
                               double reach) const {
    const auto i = static_cast<size_t>(&o - scene_.obstacles.data());
    if (o.kind == scene::Obstacle::Kind::kBox || i >= triangles_.size() || !triangles_[i])
        return ObstacleDistance(o, p, reach);
    const Bounds& b = bounds_[i];
    if ((p.array() < b.lo.array() - reach).any() || (p.array() > b.hi.array() + reach).any())
        return 1e300;
    return triangles_[i]->Distance(p, reach);
}

Eigen::Vector3d SideAway(const ObstacleIndex& index, const scene::Obstacle& o,
                         const Eigen::Vector3d& at) {
    constexpr double h = 1e-3;
    Eigen::Vector3d grad = Eigen::Vector3d::Zero();
    for (int axis = 0; axis < 2; ++axis) {
        const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis) * h;
        grad[axis] = (index.Distance(o, at + e, 1.0) - index.Distance(o, at - e, 1.0)) / (2 * h);
    }
    return grad.norm() < 0.5 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(grad.normalized());
}

Eigen::Vector3d SidewaysEscape(const ObstacleIndex& index,
                               const std::vector<const scene::Obstacle*>& obstacles,
                               std::vector<Ball> balls, double margin_m) {
    Eigen::Vector3d moved = Eigen::Vector3d::Zero();
    for (int step = 0; step < 4; ++step) {  // moved out of one obstacle, maybe into another
        double deepest = margin_m;
        const scene::Obstacle* nearest = nullptr;
        Eigen::Vector3d at = Eigen::Vector3d::Zero();
        for (const scene::Obstacle* o : obstacles) {
            for (const Ball& b : balls) {
                const double d = index.Distance(*o, b.center, b.radius_m + margin_m) - b.radius_m;
                if (d >= deepest) continue;
                deepest = d;
                nearest = o;
                at = b.center;
            }
        }
        if (!nearest) break;
        const Eigen::Vector3d away = SideAway(index, *nearest, at);
        if (away.isZero()) break;
        const Eigen::Vector3d move = away * (margin_m - deepest);
        for (Ball& b : balls) b.center += move;
        moved += move;
    }
    return moved;
}

}  // namespace mocapnav::synthesis
