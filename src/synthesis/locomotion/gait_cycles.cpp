#include "synthesis/locomotion/gait_cycles.h"

#include <algorithm>
#include <array>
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
    const int samples = static_cast<int>(c.poses.size());
    const double x = (phase - std::floor(phase)) * samples;
    const int i = static_cast<int>(x) % samples;
    return Interpolate(c.poses[static_cast<size_t>(i)],
                       c.poses[static_cast<size_t>((i + 1) % samples)], x - std::floor(x));
}

// Where a cycle's root track is at `phase`: the circular arc from `from` that leaves along
// `chord_yaw - turn / 2`, turns by `turn` at a constant rate and ends `chord` further along
// `chord_yaw`. The pelvis sways about this track; measured from the straight chord instead, a
// turning cycle's sway would leave its end sideways at a different speed than it started.
Eigen::Vector3d ArcTrack(const Eigen::Vector3d& from, double chord_yaw, double chord, double turn,
                         double phase) {
    if (std::abs(turn) < 1e-6)
        return from + phase * chord * Eigen::Vector3d(std::sin(chord_yaw), 0, std::cos(chord_yaw));
    const double h0 = chord_yaw - turn / 2, h = h0 + turn * phase;
    const double radius = chord / (2 * std::sin(turn / 2));  // arc length / turn
    return from +
           radius * Eigen::Vector3d(std::cos(h0) - std::cos(h), 0, std::sin(h) - std::sin(h0));
}

// The length of that arc.
double ArcLength(double chord, double turn) {
    return std::abs(turn) < 1e-6 ? chord : chord * (turn / 2) / std::sin(turn / 2);
}

// A cycle cut at two heel strikes does not quite repeat (the pelvis ends off its start height).
// The ends' mismatch is spread over the cycle, so phase 1 is phase 0 again: each
// joint's rotation and the pelvis height move by the share of the residual their phase has
// reached, and the root's velocity is made the same at both ends (their mean) by a parabola
// that is zero at the ends. The pelvis then neither steps nor lurches at the wrap.
void CloseLoop(std::vector<Pose>& loop, const Pose& end) {
    const Pose& start = loop.front();
    const Eigen::Vector3d v_start = loop[1].root_position - start.root_position;
    const Eigen::Vector3d v_end = end.root_position - loop.back().root_position;
    const int samples = static_cast<int>(loop.size());
    const Eigen::Vector3d bow = 0.5 * samples * (v_end - v_start);
    for (int s = 1; s < samples; ++s) {
        const double phase = static_cast<double>(s) / samples;
        Pose& p = loop[static_cast<size_t>(s)];
        p.root_position.y() -= phase * (end.root_position.y() - start.root_position.y());
        p.root_position += bow * phase * (1 - phase);
        for (size_t j = 0; j < p.rotations.size(); ++j) {
            const Eigen::Quaterniond residual = end.rotations[j].inverse() * start.rotations[j];
            p.rotations[j] =
                (p.rotations[j] * Eigen::Quaterniond::Identity().slerp(phase, residual))
                    .normalized();
        }
    }
}

}  // namespace

Pose HeadingFree(const SourceMotion& m, int f, YawOf yaw_of) {
    Pose p = m.poses[static_cast<size_t>(f)];
    p.rotations[0] = YawRotation(-yaw_of(p.rotations[0])) * p.rotations[0];
    return p;
}

int BestMatchingFrame(const SourceMotion& ref, int a, const SourceMotion& m, int from, int to,
                      double unit_to_m, YawOf yaw_of) {
    const int dt = std::max(1, static_cast<int>(std::lround(m.fps / 30)));
    from = std::max(from, dt);
    to = std::min(to, m.num_frames() - 1 - dt);
    if (a < dt || a + dt >= ref.num_frames() || from > to) return -1;
    const std::array<Pose, 3> start = {HeadingFree(ref, a - dt, yaw_of),
                                       HeadingFree(ref, a, yaw_of),
                                       HeadingFree(ref, a + dt, yaw_of)};
    // Every candidate frame's pose, heading taken out once: the windows overlap.
    std::vector<Pose> near;
    for (int f = from - dt; f <= to + dt; ++f) near.push_back(HeadingFree(m, f, yaw_of));
    auto at = [&](int f) -> const Pose& { return near[static_cast<size_t>(f - (from - dt))]; };
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (int e = from; e <= to; ++e) {
        double d = 0;
        for (int o = -1; o <= 1; ++o)
            d += PoseDistance(start[static_cast<size_t>(o + 1)], at(e + o * dt), unit_to_m);
        if (d < best_d) {
            best_d = d;
            best = e;
        }
    }
    return best;
}

namespace {

// The end frame within `reach` of `strike` that best matches the cycle's start `a`
// (BestMatchingFrame); the strike itself where there is nothing to search. A cycle cut there
// loops with the least residual for CloseLoop to spread over it.
int BestMatchingEnd(const SourceMotion& m, double unit_to_m, int a, int strike, int reach) {
    const int dt = std::max(1, static_cast<int>(std::lround(m.fps / 30)));
    const int from = std::max(a + 2, strike - reach);
    const int to = std::min(m.num_frames() - 1 - dt, strike + reach);
    if (a < dt || from > to) return strike;
    return BestMatchingFrame(m, a, m, from, to, unit_to_m);
}

}  // namespace

std::string GaitCycle::ToString() const {
    return fmt::format("GaitCycle({}{} frames {}-{}, {:.2f} m/s, {:+.1f} deg/s, {:.2f} s)", clip,
                       mirrored ? " (mirrored)" : "", first_frame, last_frame, speed_mps,
                       turn_rate_rps * 180 / M_PI, duration_s);
}

std::optional<double> GaitPhaseAt(const SourceMotion& m, double frame) {
    struct Strike {
        int frame, side;
    };
    std::vector<Strike> strikes;
    for (int f = 1; f < m.num_frames(); ++f) {
        for (int side = 0; side < 2; ++side) {
            const auto& now = m.contacts[static_cast<size_t>(f)];
            const auto& before = m.contacts[static_cast<size_t>(f - 1)];
            if (now[static_cast<size_t>(side)] && !before[static_cast<size_t>(side)])
                strikes.push_back({f, side});
        }
    }
    // The last strike at or before the frame, and the other foot's next (or, at the clip's end,
    // the step before as the measure of this one).
    const auto last = std::find_if(strikes.rbegin(), strikes.rend(),
                                   [&](const Strike& s) { return s.frame <= frame; });
    if (last == strikes.rend()) return std::nullopt;
    const auto other = [&](const Strike& s) { return s.side != last->side; };
    double step = 0;
    if (const auto next = std::find_if(last.base(), strikes.end(), other); next != strikes.end())
        step = next->frame - last->frame;
    else if (const auto prev = std::find_if(last + 1, strikes.rend(), other);
             prev != strikes.rend())
        step = last->frame - prev->frame;
    if (step < 0.2 * m.fps || step > 1.0 * m.fps || frame - last->frame > step) return std::nullopt;
    return 0.5 * last->side + 0.5 * (frame - last->frame) / step;
}

GaitCycle CutCycle(const CharacterRig& rig, const SourceMotion& m, int a, int b,
                   const std::function<double(double)>& warp, std::optional<double> turn_rad,
                   int samples) {
    GaitCycle c;
    c.clip = m.clip;
    c.mirrored = m.mirrored;
    c.first_frame = a;
    c.last_frame = b;
    c.duration_s = (b - a) / m.fps;
    const Pose& pa = m.poses[static_cast<size_t>(a)];
    const Pose& pb = m.poses[static_cast<size_t>(b)];
    Eigen::Vector3d travel = pb.root_position - pa.root_position;
    travel.y() = 0;
    const double turn = turn_rad.value_or(
        std::remainder(FacingYaw(pb.rotations[0]) - FacingYaw(pa.rotations[0]), 2 * M_PI));
    c.speed_mps = ArcLength(travel.norm(), turn) * rig.unit_to_m / c.duration_s;
    c.turn_rate_rps = turn / c.duration_s;
    const double heading_mid = std::atan2(travel.x(), travel.z());
    // The pose at `phase` of the cycle, in its heading frame.
    auto local_at = [&](double phase) {
        const double x = warp(phase);
        const int f = static_cast<int>(x);
        const Pose p = Interpolate(m.poses[static_cast<size_t>(f)],
                                   m.poses[static_cast<size_t>(std::min(f + 1, b))], x - f);
        const Eigen::Quaterniond heading = YawRotation(heading_mid + turn * (phase - 0.5));
        Pose local = p;
        Eigen::Vector3d offset =
            p.root_position - ArcTrack(pa.root_position, heading_mid, travel.norm(), turn, phase);
        offset.y() = 0;
        local.root_position = heading.inverse() * offset;
        local.root_position.y() = p.root_position.y();
        local.rotations[0] = heading.inverse() * p.rotations[0];
        return local;
    };
    for (int s = 0; s < samples; ++s) {
        const double phase = static_cast<double>(s) / samples;
        c.poses.push_back(local_at(phase));
        const double x = warp(phase);
        const auto& contact = m.contacts[static_cast<size_t>(std::lround(x))];
        c.contact.push_back({contact[0] ? 1.0 : 0.0, contact[1] ? 1.0 : 0.0});
    }
    const Pose end = local_at(1.0);
    c.loop_residual_rad = PoseDistance(c.poses.front(), end, rig.unit_to_m);
    CloseLoop(c.poses, end);
    return c;
}

std::vector<GaitCycle> ExtractGaitCycles(const CharacterRig& rig, const SourceMotion& m,
                                         double match_reach_s) {
    std::vector<int> strikes;
    for (int f = 1; f < m.num_frames(); ++f) {
        if (m.contacts[static_cast<size_t>(f)][0] && !m.contacts[static_cast<size_t>(f - 1)][0])
            strikes.push_back(f);
    }
    std::vector<GaitCycle> cycles;
    const int reach = static_cast<int>(std::lround(match_reach_s * m.fps));
    for (size_t k = 0; k + 1 < strikes.size(); ++k) {
        const int a = strikes[k];
        const int b = BestMatchingEnd(m, rig.unit_to_m, a, strikes[k + 1], reach), period = b - a;
        const double duration = period / m.fps;
        if (duration < 0.5 || duration > 1.8) continue;
        // The right heel strike, registered to phase 0.5: blended cycles then agree on when
        // each foot lands (cut at the left strikes alone, a turning cycle's right strike came
        // up to a quarter of a cycle off the others', and the blend's feet slid between them).
        int r = a + 1;
        while (r < b && !(m.contacts[static_cast<size_t>(r)][1] &&
                          !m.contacts[static_cast<size_t>(r - 1)][1]))
            ++r;
        if (r >= b || r - a < period / 4 || b - r < period / 4) continue;  // no clean right step
        // A smooth warp (its rate equal at both ends, so the cycle still loops without a kink):
        // phase + (rho - 1/2) sin^2(pi phase), monotone while |rho - 1/2| < 1/pi.
        const double rho = static_cast<double>(r - a) / period;
        auto warp = [&](double phase) {
            const double sn = std::sin(M_PI * phase);
            return a + period * (phase + (rho - 0.5) * sn * sn);
        };
        GaitCycle c = CutCycle(rig, m, a, b, warp);
        if (c.speed_mps < 0.3) continue;  // standing or shuffling, not a gait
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
            w.cycle.assign(cyc.begin(), cyc.end());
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

void LocomotionBlender::EaseToward(Weights& state, const Weights& target, double rate) {
    Weights out;
    out.cycle.clear();
    out.weight.clear();
    auto add = [&](int cycle, double w) {
        const auto it = std::find(out.cycle.begin(), out.cycle.end(), cycle);
        if (it != out.cycle.end()) {
            out.weight[static_cast<size_t>(it - out.cycle.begin())] += w;
        } else {
            out.cycle.push_back(cycle);
            out.weight.push_back(w);
        }
    };
    for (size_t i = 0; i < state.cycle.size(); ++i)
        add(state.cycle[i], (1 - rate) * state.weight[i]);
    for (size_t i = 0; i < target.cycle.size(); ++i) add(target.cycle[i], rate * target.weight[i]);
    // Cycles faded below 0.1% are dropped; the rest still sum to one.
    double sum = 0;
    for (size_t i = out.cycle.size(); i-- > 0;) {
        if (out.weight[i] < 1e-3) {
            out.cycle.erase(out.cycle.begin() + static_cast<long>(i));
            out.weight.erase(out.weight.begin() + static_cast<long>(i));
        } else {
            sum += out.weight[i];
        }
    }
    for (double& w : out.weight) w /= sum;
    out.speed_mps = target.speed_mps;
    out.turn_rate_rps = target.turn_rate_rps;
    out.clamped = target.clamped;
    state = std::move(out);
}

double LocomotionBlender::Duration(const Weights& w) const {
    double d = 0;
    for (size_t i = 0; i < w.cycle.size(); ++i)
        d += w.weight[i] * cycles_[static_cast<size_t>(w.cycle[i])].duration_s;
    return d;
}

double LocomotionBlender::Stride(const Weights& w) const {
    double d = 0;
    for (size_t i = 0; i < w.cycle.size(); ++i) {
        const GaitCycle& c = cycles_[static_cast<size_t>(w.cycle[i])];
        d += w.weight[i] * c.speed_mps * c.duration_s;
    }
    return d;
}

Pose LocomotionBlender::Sample(const Weights& w, double phase) const {
    std::vector<Pose> poses;
    poses.reserve(w.cycle.size());
    for (int c : w.cycle) poses.push_back(PhaseSample(cycles_[static_cast<size_t>(c)], phase));
    std::vector<const Pose*> ptrs;
    for (const Pose& p : poses) ptrs.push_back(&p);
    std::vector<double> weights = w.weight;
    weights[0] += 1e-12;  // a blend whose weights are all zero is the first pose
    return Blend(ptrs, weights);
}

std::array<double, 2> LocomotionBlender::Contact(const Weights& w, double phase) const {
    std::array<double, 2> out{0, 0};
    for (size_t k = 0; k < w.cycle.size(); ++k) {
        const GaitCycle& cycle = cycles_[static_cast<size_t>(w.cycle[k])];
        const auto samples = static_cast<int>(cycle.contact.size());
        const int i = static_cast<int>((phase - std::floor(phase)) * samples) % samples;
        const auto& c = cycle.contact[static_cast<size_t>(i)];
        out[0] += w.weight[k] * c[0];
        out[1] += w.weight[k] * c[1];
    }
    return out;
}

}  // namespace mocapnav::synthesis
