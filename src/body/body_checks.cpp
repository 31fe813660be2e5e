#include "body/body_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace mocapnav::body {
namespace {

// Parameters (s, t) of the closest points of segments p0 + s (p1 - p0) and q0 + t (q1 - q0)
// (Ericson, Real-Time Collision Detection, 5.1.9).
std::pair<double, double> ClosestParameters(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                            const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
    const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    constexpr double kTiny = 1e-12;
    if (a <= kTiny && e <= kTiny) return {0, 0};
    if (a <= kTiny) return {0, std::clamp(f / e, 0.0, 1.0)};
    const double c = d1.dot(r);
    if (e <= kTiny) return {std::clamp(-c / a, 0.0, 1.0), 0};
    const double b = d1.dot(d2), denom = a * e - b * b;
    double s = denom > kTiny ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
    double t = (b * s + f) / e;
    if (t < 0) {
        t = 0, s = std::clamp(-c / a, 0.0, 1.0);
    } else if (t > 1) {
        t = 1, s = std::clamp((b - c) / a, 0.0, 1.0);
    }
    return {s, t};
}

std::string PieceName(const BodyPiece& p) {
    const char* side = p.side == Side::kLeft ? "_left" : p.side == Side::kRight ? "_right" : "";
    return RegionName(p.region) + side;
}

// The name of a part the joint carries (its first piece's).
std::string PartOfJoint(const BodyPlan& plan, int joint) {
    for (const BodyPiece& p : plan.pieces) {
        if (p.joint == joint) return PieceName(p);
    }
    return "?";
}

// Frame f's deepest limb in a part and deepest fold, kept where deeper than so far.
void KeepDeepestOverlaps(const std::vector<BodyPiece>& pieces, const std::vector<int>& parents,
                         int f, BodyMotionCheck& out) {
    const Interpenetration deepest = DeepestInterpenetration(pieces, parents);
    const auto names = [&](int a, int b) {
        return PieceName(pieces[static_cast<size_t>(a)]) + " in " +
               PieceName(pieces[static_cast<size_t>(b)]);
    };
    if (deepest.depth_m > out.interpenetration_max_m) {
        out.interpenetration_max_m = deepest.depth_m;
        out.interpenetration_frame = f;
        out.interpenetration_parts = names(deepest.piece_a, deepest.piece_b);
    }
    if (deepest.fold_m > out.fold_max_m) {
        out.fold_max_m = deepest.fold_m;
        out.fold_frame = f;
        out.fold_parts = names(deepest.fold_a, deepest.fold_b);
    }
}

// A limb's root piece against the trunk, closest within the root's radius of its joint.
bool FoldAtTheJoint(const BodyPiece& limb, const BodyPiece& other, double s) {
    const bool root = limb.region == Region::kThigh || limb.region == Region::kUpperArm;
    return root && !other.is_limb() && s * (limb.b - limb.a).norm() <= limb.radius_a;
}

}  // namespace

bool PiecesJoin(const BodyPiece& a, const BodyPiece& b, const std::vector<int>& parents) {
    for (int x : {a.joint, a.from, a.to}) {
        for (int y : {b.joint, b.from, b.to}) {
            if (x == y) return true;
        }
    }
    // Fingers of one hand, and the next part down a limb (the hand on its forearm).
    const int step = std::abs(static_cast<int>(a.region) - static_cast<int>(b.region));
    const bool arm = a.region <= Region::kHand && b.region <= Region::kHand;
    const bool leg = a.region >= Region::kThigh && b.region >= Region::kThigh;
    if (a.is_limb() && b.is_limb() && a.side == b.side && (arm || leg) && step <= 1) return true;
    // A limb meets the trunk over more than its joint: the thigh the belly, the upper arm the
    // chest.
    const bool trunk = !a.is_limb() || !b.is_limb();
    return BoneDistance(parents, a.joint, b.joint) <= (trunk ? 3 : 2);
}

double PieceOverlap(const BodyPiece& a, const BodyPiece& b, double* s_out, double* t_out) {
    const auto [s, t] = ClosestParameters(a.a, a.b, b.a, b.b);
    if (s_out) *s_out = s;
    if (t_out) *t_out = t;
    const double ra = a.radius_a + s * (a.radius_b - a.radius_a);
    const double rb = b.radius_a + t * (b.radius_b - b.radius_a);
    return ra + rb - ((a.a + s * (a.b - a.a)) - (b.a + t * (b.b - b.a))).norm();
}

MeshTopology CheckTopology(const std::vector<Eigen::Vector3i>& triangles) {
    // Each undirected edge: how many triangles use it, and the sum of +1 (low to high) and
    // -1 (high to low) over them; a consistently wound manifold edge has 2 and 0.
    std::map<std::pair<int, int>, std::pair<int, int>> edges;
    for (const Eigen::Vector3i& t : triangles) {
        for (int k = 0; k < 3; ++k) {
            const int a = t[k], b = t[(k + 1) % 3];
            auto& e = edges[{std::min(a, b), std::max(a, b)}];
            ++e.first;
            e.second += a < b ? 1 : -1;
        }
    }
    MeshTopology out;
    for (const auto& [edge, use] : edges) {
        if (use.first == 1) ++out.boundary_edges;
        if (use.first > 2) ++out.non_manifold_edges;
        if (use.first == 2 && use.second != 0) ++out.misoriented_edges;
    }
    return out;
}

double MeshVolume(const std::vector<Eigen::Vector3f>& v, const std::vector<Eigen::Vector3i>& tris) {
    double six = 0;
    for (const Eigen::Vector3i& t : tris) {
        six += v[static_cast<size_t>(t[0])].cast<double>().dot(
            v[static_cast<size_t>(t[1])].cast<double>().cross(
                v[static_cast<size_t>(t[2])].cast<double>()));
    }
    return six / 6.0;
}

Interpenetration DeepestInterpenetration(const std::vector<BodyPiece>& posed,
                                         const std::vector<int>& parents) {
    Interpenetration out;
    for (size_t i = 0; i < posed.size(); ++i) {
        if (!posed[i].is_limb()) continue;
        for (size_t k = 0; k < posed.size(); ++k) {
            if (k == i || (posed[k].is_limb() && k < i) || PiecesJoin(posed[i], posed[k], parents))
                continue;
            double s = 0;
            const double depth = PieceOverlap(posed[i], posed[k], &s);
            out.Keep(FoldAtTheJoint(posed[i], posed[k], s), depth, static_cast<int>(i),
                     static_cast<int>(k));
        }
    }
    return out;
}

BodyMotionCheck CheckBodyMotion(const SkinnedBody& body, const mocap::Clip& clip) {
    BodyMotionCheck out;
    const BodyMesh& mesh = body.mesh();
    const double bind_volume = MeshVolume(mesh.vertices, mesh.triangles);
    out.lowest_point_m = std::numeric_limits<double>::infinity();
    const Eigen::Affine3d scene_from_file = clip.SceneFromFile();
    mocap::JointTransforms frame;
    std::vector<Eigen::Vector3f> vertices;
    for (int f = 0; f < clip.num_frames(); ++f) {
        mocap::ComputeFrameTransforms(*clip.skeleton, clip.row(f), scene_from_file, frame);
        body.Pose(frame, vertices);
        const double deviation = std::abs(MeshVolume(vertices, mesh.triangles) / bind_volume - 1);
        out.volume_deviation_max = std::max(out.volume_deviation_max, deviation);
        for (size_t i = 0; i < vertices.size(); ++i) {
            if (static_cast<double>(vertices[i].z()) >= out.lowest_point_m) continue;
            out.lowest_point_m = static_cast<double>(vertices[i].z()), out.lowest_frame = f;
            out.lowest_part = PartOfJoint(body.plan(), mesh.weights[i].joint[0]);
        }
        KeepDeepestOverlaps(body.PosePieces(frame), body.plan().parents, f, out);
        ++out.frames;
    }
    return out;
}

}  // namespace mocapnav::body
