#include "planner/bezier.h"

#include <algorithm>
#include <cmath>

namespace mocapnav::planner {

Eigen::Vector2d BezierCurve::Point(double t) const {
    const double u = 1 - t;
    return u * u * u * p[0] + 3 * u * u * t * p[1] + 3 * u * t * t * p[2] + t * t * t * p[3];
}

Eigen::Vector2d BezierCurve::Derivative(double t) const {
    const double u = 1 - t;
    return 3 * u * u * (p[1] - p[0]) + 6 * u * t * (p[2] - p[1]) + 3 * t * t * (p[3] - p[2]);
}

Eigen::Vector2d BezierCurve::SecondDerivative(double t) const {
    return 6 * (1 - t) * (p[2] - 2 * p[1] + p[0]) + 6 * t * (p[3] - 2 * p[2] + p[1]);
}

Eigen::Vector2d BezierCurve::Direction(double t) const {
    Eigen::Vector2d d = Derivative(t);
    double n = d.norm();
    if (n < 1e-12) {  // degenerate handle: fall back to the chord
        d = p[3] - p[0];
        n = d.norm();
    }
    return n > 1e-12 ? Eigen::Vector2d(d / n) : Eigen::Vector2d::UnitX();
}

double BezierCurve::Curvature(double t) const {
    const Eigen::Vector2d d = Derivative(t), dd = SecondDerivative(t);
    const double n = d.norm();
    return n > 1e-9 ? (d.x() * dd.y() - d.y() * dd.x()) / (n * n * n) : 0.0;
}

double BezierCurve::MaxAbsCurvature(int samples) const {
    double k = 0;
    for (int i = 0; i <= samples; ++i)
        k = std::max(k, std::abs(Curvature(static_cast<double>(i) / samples)));
    return k;
}

double BezierCurve::Length() const {
    static constexpr double kX[8] = {0.0950125098376374, 0.2816035507792589, 0.4580167776572274,
                                     0.6178762444026438, 0.7554044083550030, 0.8656312023878318,
                                     0.9445750230732326, 0.9894009349916499};
    static constexpr double kW[8] = {0.1894506104550685, 0.1826034150449236, 0.1691565193950025,
                                     0.1495959888165767, 0.1246289712555339, 0.0951585116824928,
                                     0.0622535239386479, 0.0271524594117541};
    double s = 0;
    for (int i = 0; i < 8; ++i) {
        s += kW[i] * (Derivative(0.5 * (1 + kX[i])).norm() + Derivative(0.5 * (1 - kX[i])).norm());
    }
    return 0.5 * s;
}

Eigen::Vector2d DirectionTowards(const Eigen::Vector2d& line, const Eigen::Vector2d& from,
                                 const Eigen::Vector2d& to) {
    return line.dot(to - from) >= 0 ? line : Eigen::Vector2d(-line);
}

BezierCurve DirectedCurve(const Eigen::Vector2d& a, const Eigen::Vector2d& dir_a,
                          const Eigen::Vector2d& b, const Eigen::Vector2d& dir_b,
                          const LocalPathLimits& limits) {
    const double handle = limits.handle_ratio * (b - a).norm();
    return {{a, a + handle * dir_a, b - handle * dir_b, b}};
}

BezierCurve LocalPath(const Eigen::Vector2d& a, double heading_a, const Eigen::Vector2d& b,
                      double heading_b, const LocalPathLimits& limits) {
    const Eigen::Vector2d la(std::cos(heading_a), std::sin(heading_a)),
        lb(std::cos(heading_b), std::sin(heading_b));
    return DirectedCurve(a, DirectionTowards(la, a, b), b, DirectionTowards(lb, a, b), limits);
}

bool Admissible(const BezierCurve& curve, const Eigen::Vector2d& dir_a,
                const Eigen::Vector2d& dir_b, const LocalPathLimits& limits) {
    const Eigen::Vector2d chord = curve.p[3] - curve.p[0];
    const double len = chord.norm();
    if (len < 1e-9) return false;
    const double cos_max = std::cos(limits.max_tangent_angle_rad);
    if (dir_a.dot(chord) < cos_max * len || dir_b.dot(chord) < cos_max * len) return false;
    return curve.MaxAbsCurvature() <= 1.0 / limits.min_turn_radius_m;
}

ArcLengthTable::ArcLengthTable(const BezierCurve& curve, int resolution)
    : n_(std::clamp(resolution, 2, 64)) {
    Eigen::Vector2d prev = curve.p[0];
    s_[0] = 0;
    for (int i = 1; i <= n_; ++i) {
        const Eigen::Vector2d q = curve.Point(static_cast<double>(i) / n_);
        s_[static_cast<size_t>(i)] = s_[static_cast<size_t>(i - 1)] + (q - prev).norm();
        prev = q;
    }
}

double ArcLengthTable::ParameterAt(double s) const {
    const double total = s_[static_cast<size_t>(n_)];
    if (s <= 0 || total <= 0) return 0;
    if (s >= total) return 1;
    const auto it = std::upper_bound(s_.begin(), s_.begin() + n_ + 1, s);
    const auto i = static_cast<int>(it - s_.begin()) - 1;
    const double seg = s_[static_cast<size_t>(i + 1)] - s_[static_cast<size_t>(i)];
    const double f = seg > 0 ? (s - s_[static_cast<size_t>(i)]) / seg : 0;
    return (i + f) / n_;
}

}  // namespace mocapnav::planner
