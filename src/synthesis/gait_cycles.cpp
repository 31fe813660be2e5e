#include "synthesis/gait_cycles.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <vtkCellArray.h>
#include <vtkDelaunay2D.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include "core/error.h"

namespace mocapnav::synthesis {
namespace {

// Barycentric coordinates of p in triangle (a, b, c); false when degenerate.
bool Barycentric(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                 const Eigen::Vector2d& c, Eigen::Vector3d& out) {
    const Eigen::Vector2d v0 = b - a, v1 = c - a, v2 = p - a;
    const double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1), d20 = v2.dot(v0),
                 d21 = v2.dot(v1);
    const double den = d00 * d11 - d01 * d01;
    if (std::abs(den) < 1e-14) return false;
    out[1] = (d11 * d20 - d01 * d21) / den;
    out[2] = (d00 * d21 - d01 * d20) / den;
    out[0] = 1 - out[1] - out[2];
    return true;
}

// The closest point to p on segment ab, as the parameter along it.
double SegmentParameter(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) {
    const Eigen::Vector2d d = b - a;
    const double l = d.squaredNorm();
    return l > 0 ? std::clamp((p - a).dot(d) / l, 0.0, 1.0) : 0.0;
}

Pose PhaseSample(const GaitCycle& c, double phase) {
    const double x = (phase - std::floor(phase)) * kPhaseSamples;
    const int i = static_cast<int>(x) % kPhaseSamples;
    return Interpolate(c.poses[static_cast<size_t>(i)],
                       c.poses[static_cast<size_t>((i + 1) % kPhaseSamples)], x - std::floor(x));
}

}  // namespace

std::string GaitCycle::ToString() const {
    return fmt::format("GaitCycle({}{} frames {}-{}, {:.2f} m/s, {:+.1f} deg/s, {:.2f} s)", clip,
                       mirrored ? " (mirrored)" : "", first_frame, last_frame, speed_mps,
                       turn_rate_rps * 180 / M_PI, duration_s);
}

std::vector<GaitCycle> ExtractGaitCycles(const CharacterRig& rig, const SourceMotion& m) {
    std::vector<int> strikes;
    for (int f = 1; f < m.num_frames(); ++f) {
        if (m.contacts[static_cast<size_t>(f)][0] && !m.contacts[static_cast<size_t>(f - 1)][0])
            strikes.push_back(f);
    }
    std::vector<GaitCycle> cycles;
    for (size_t k = 0; k + 1 < strikes.size(); ++k) {
        const int a = strikes[k], b = strikes[k + 1];
        const double duration = (b - a) / m.fps;
        if (duration < 0.5 || duration > 1.8) continue;
        GaitCycle c;
        c.clip = m.clip;
        c.mirrored = m.mirrored;
        c.first_frame = a;
        c.last_frame = b;
        c.duration_s = duration;
        const Pose& pa = m.poses[static_cast<size_t>(a)];
        const Pose& pb = m.poses[static_cast<size_t>(b)];
        Eigen::Vector3d travel = pb.root_position - pa.root_position;
        travel.y() = 0;
        c.speed_mps = travel.norm() * rig.unit_to_m / duration;
        if (c.speed_mps < 0.3) continue;  // standing or shuffling, not a gait
        const double turn =
            std::remainder(FacingYaw(pb.rotations[0]) - FacingYaw(pa.rotations[0]), 2 * M_PI);
        c.turn_rate_rps = turn / duration;
        const double heading_mid = std::atan2(travel.x(), travel.z());
        for (int s = 0; s < kPhaseSamples; ++s) {
            const double phase = static_cast<double>(s) / kPhaseSamples;
            const double x = a + phase * (b - a);
            const int f = static_cast<int>(x);
            const Pose p = Interpolate(m.poses[static_cast<size_t>(f)],
                                       m.poses[static_cast<size_t>(std::min(f + 1, b))], x - f);
            const Eigen::Quaterniond heading = YawRotation(heading_mid + turn * (phase - 0.5));
            Pose local = p;
            Eigen::Vector3d offset = p.root_position - (pa.root_position + phase * travel);
            offset.y() = 0;
            local.root_position = heading.inverse() * offset;
            local.root_position.y() = p.root_position.y();
            local.rotations[0] = heading.inverse() * p.rotations[0];
            c.poses.push_back(std::move(local));
            const auto& contact = m.contacts[static_cast<size_t>(std::lround(x))];
            c.contact.push_back({contact[0] ? 1.0 : 0.0, contact[1] ? 1.0 : 0.0});
        }
        cycles.push_back(std::move(c));
    }
    return cycles;
}

LocomotionBlender::LocomotionBlender(std::vector<GaitCycle> cycles, double turn_scale)
    : cycles_(std::move(cycles)), turn_scale_(turn_scale) {
    if (cycles_.empty())
        throw core::InputError("no gait cycles: the locomotion controller needs walking clips");
    min_speed_ = 1e300;
    for (const GaitCycle& c : cycles_) {
        points_.emplace_back(c.speed_mps, turn_scale_ * c.turn_rate_rps);
        min_speed_ = std::min(min_speed_, c.speed_mps);
        max_speed_ = std::max(max_speed_, c.speed_mps);
        max_turn_ = std::max(max_turn_, std::abs(c.turn_rate_rps));
    }
    if (points_.size() < 3) return;
    vtkNew<vtkPoints> pts;
    for (const Eigen::Vector2d& p : points_) pts->InsertNextPoint(p.x(), p.y(), 0);
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(pts);
    vtkNew<vtkDelaunay2D> delaunay;
    delaunay->SetInputData(poly);
    delaunay->Update();
    vtkCellArray* cells = delaunay->GetOutput()->GetPolys();
    cells->InitTraversal();
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    while (cells->GetNextCell(n, ids)) {
        if (n == 3)
            triangles_.push_back(
                {static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2])});
    }
}

LocomotionBlender::Weights LocomotionBlender::Query(double speed_mps, double turn_rate_rps) const {
    const Eigen::Vector2d q(speed_mps, turn_scale_ * turn_rate_rps);
    Weights w;
    double best = std::numeric_limits<double>::infinity();
    auto consider = [&](const std::array<int, 3>& cyc, const Eigen::Vector3d& bary) {
        const Eigen::Vector2d p = bary[0] * points_[static_cast<size_t>(cyc[0])] +
                                  bary[1] * points_[static_cast<size_t>(cyc[1])] +
                                  bary[2] * points_[static_cast<size_t>(cyc[2])];
        const double d = (p - q).norm();
        if (d < best - 1e-12) {
            best = d;
            w.cycle = cyc;
            w.weight = {bary[0], bary[1], bary[2]};
            w.speed_mps = p.x();
            w.turn_rate_rps = p.y() / turn_scale_;
        }
    };
    for (const auto& t : triangles_) {
        Eigen::Vector3d b;
        const auto& a = points_[static_cast<size_t>(t[0])];
        const auto& bb = points_[static_cast<size_t>(t[1])];
        const auto& c = points_[static_cast<size_t>(t[2])];
        if (Barycentric(q, a, bb, c, b) && b.minCoeff() >= -1e-9) {
            consider(t, b.cwiseMax(0.0) / b.cwiseMax(0.0).sum());
            w.clamped = false;
            return w;
        }
        // Outside: the closest point on each edge is a candidate for clamping.
        const std::array<std::pair<int, int>, 3> edges = {{{0, 1}, {1, 2}, {2, 0}}};
        for (const auto& [i, j] : edges) {
            const auto& pi = points_[static_cast<size_t>(t[static_cast<size_t>(i)])];
            const auto& pj = points_[static_cast<size_t>(t[static_cast<size_t>(j)])];
            const double s = SegmentParameter(q, pi, pj);
            Eigen::Vector3d bary = Eigen::Vector3d::Zero();
            bary[i] = 1 - s;
            bary[j] = s;
            consider(t, bary);
        }
    }
    if (triangles_.empty()) {  // fewer than 3 usable cycles: the nearest one
        for (size_t i = 0; i < points_.size(); ++i)
            consider({static_cast<int>(i), static_cast<int>(i), static_cast<int>(i)}, {1, 0, 0});
    }
    w.clamped = true;
    return w;
}

double LocomotionBlender::Duration(const Weights& w) const {
    double d = 0;
    for (int i = 0; i < 3; ++i)
        d += w.weight[static_cast<size_t>(i)] *
             cycles_[static_cast<size_t>(w.cycle[static_cast<size_t>(i)])].duration_s;
    return d;
}

double LocomotionBlender::Stride(const Weights& w) const {
    double d = 0;
    for (int i = 0; i < 3; ++i) {
        const GaitCycle& c = cycles_[static_cast<size_t>(w.cycle[static_cast<size_t>(i)])];
        d += w.weight[static_cast<size_t>(i)] * c.speed_mps * c.duration_s;
    }
    return d;
}

Pose LocomotionBlender::Sample(const Weights& w, double phase) const {
    const Pose a = PhaseSample(cycles_[static_cast<size_t>(w.cycle[0])], phase);
    const Pose b = PhaseSample(cycles_[static_cast<size_t>(w.cycle[1])], phase);
    const Pose c = PhaseSample(cycles_[static_cast<size_t>(w.cycle[2])], phase);
    return Blend({&a, &b, &c}, {w.weight[0] + 1e-12, w.weight[1], w.weight[2]});
}

std::array<double, 2> LocomotionBlender::Contact(const Weights& w, double phase) const {
    std::array<double, 2> out{0, 0};
    const int i = static_cast<int>((phase - std::floor(phase)) * kPhaseSamples) % kPhaseSamples;
    for (int k = 0; k < 3; ++k) {
        const auto& c = cycles_[static_cast<size_t>(w.cycle[static_cast<size_t>(k)])]
                            .contact[static_cast<size_t>(i)];
        out[0] += w.weight[static_cast<size_t>(k)] * c[0];
        out[1] += w.weight[static_cast<size_t>(k)] * c[1];
    }
    return out;
}

}  // namespace mocapnav::synthesis
