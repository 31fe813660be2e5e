#include "body/skin_weights.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace mocapnav::body {
namespace {

// Joints within this many bones of the nearest piece's joint may share a vertex.
constexpr int kReachBones = 3;

double PieceDistance(const BodyPiece& p, const Eigen::Vector3d& q) {
    return RoundConeDistance(q, p.a, p.b, p.radius_a, p.radius_b);
}

SkinWeights VertexWeights(const BodyPlan& plan, const std::vector<std::vector<char>>& near,
                          const Eigen::Vector3d& v, double falloff_m) {
    // The nearest piece of each joint.
    std::vector<std::pair<double, int>> by_joint;  // (distance, joint)
    double best = std::numeric_limits<double>::infinity();
    int best_joint = 0;
    for (const BodyPiece& p : plan.pieces) {
        const double d = PieceDistance(p, v);
        auto it = std::find_if(by_joint.begin(), by_joint.end(),
                               [&](const auto& e) { return e.second == p.joint; });
        if (it == by_joint.end())
            by_joint.push_back({d, p.joint});
        else
            it->first = std::min(it->first, d);
        if (d < best) best = d, best_joint = p.joint;
    }
    const auto& reach = near[static_cast<size_t>(best_joint)];
    by_joint.erase(
        std::remove_if(by_joint.begin(), by_joint.end(),
                       [&](const auto& e) { return !reach[static_cast<size_t>(e.second)]; }),
        by_joint.end());
    std::sort(by_joint.begin(), by_joint.end());
    SkinWeights w;
    float sum = 0;
    for (size_t k = 0; k < std::min<size_t>(4, by_joint.size()); ++k) {
        const float weight = static_cast<float>(std::exp(-(by_joint[k].first - best) / falloff_m));
        if (weight < 0.01f) break;
        w.joint[k] = by_joint[k].second;
        w.weight[k] = weight;
        sum += weight;
    }
    for (float& x : w.weight) x /= sum;
    return w;
}

}  // namespace

void AssignSkinWeights(const BodyPlan& plan, double falloff_m, BodyMesh& mesh) {
    const size_t n = plan.parents.size();
    std::vector<std::vector<char>> near(n, std::vector<char>(n, 0));
    for (size_t a = 0; a < n; ++a) {
        for (size_t b = 0; b < n; ++b)
            near[a][b] =
                BoneDistance(plan.parents, static_cast<int>(a), static_cast<int>(b)) <= kReachBones;
    }
    mesh.weights.resize(mesh.vertices.size());
    for (size_t i = 0; i < mesh.vertices.size(); ++i)
        mesh.weights[i] = VertexWeights(plan, near, mesh.vertices[i].cast<double>(), falloff_m);
    mesh.piece.resize(mesh.triangles.size());
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
        const Eigen::Vector3i& f = mesh.triangles[t];
        const Eigen::Vector3d c =
            (mesh.vertices[static_cast<size_t>(f[0])] + mesh.vertices[static_cast<size_t>(f[1])] +
             mesh.vertices[static_cast<size_t>(f[2])])
                .cast<double>() /
            3.0;
        double best = std::numeric_limits<double>::infinity();
        for (size_t k = 0; k < plan.pieces.size(); ++k) {
            const double d = PieceDistance(plan.pieces[k], c);
            if (d < best) best = d, mesh.piece[t] = static_cast<int>(k);
        }
    }
}

}  // namespace mocapnav::body
