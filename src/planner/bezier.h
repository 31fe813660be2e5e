#pragma once
// Cubic Bezier local paths (paper Sec. 6.1, after Pettre et al.): humans walk forwards, so a
// local path leaves and reaches each configuration along its heading. A configuration's
// heading is used as a line: the direction along it is the one that points towards the other
// end, which makes a curve and its reverse the same (a symmetric interpolation, as PRM's
// undirected roadmap needs); the query then forbids reversing at a milestone.

#include <array>

#include <Eigen/Core>

namespace mocapnav::planner {

struct BezierCurve {
    std::array<Eigen::Vector2d, 4> p;

    Eigen::Vector2d Point(double t) const;
    Eigen::Vector2d Derivative(double t) const;
    Eigen::Vector2d SecondDerivative(double t) const;
    // Unit tangent (the travel direction) at t.
    Eigen::Vector2d Direction(double t) const;
    // Signed curvature at t (1/m, left turns positive).
    double Curvature(double t) const;
    double MaxAbsCurvature(int samples = 24) const;
    // Arc length (16-point Gauss-Legendre).
    double Length() const;
};

// Limits on local paths: forward walking with bounded curvature.
struct LocalPathLimits {
    double handle_ratio = 1.0 / 3.0;     // handle length as a share of the chord
    double max_tangent_angle_rad = 1.3;  // between each end's direction and the chord (~75 deg)
    double min_turn_radius_m = 0.3;      // humans turn in about a body width while walking slowly
};

// A curve from a to b leaving a along dir_a and arriving at b along dir_b (unit vectors).
BezierCurve DirectedCurve(const Eigen::Vector2d& a, const Eigen::Vector2d& dir_a,
                          const Eigen::Vector2d& b, const Eigen::Vector2d& dir_b,
                          const LocalPathLimits& limits);
// The travel direction along a heading line (unit `line`) that heads from `from` towards `to`.
Eigen::Vector2d DirectionTowards(const Eigen::Vector2d& line, const Eigen::Vector2d& from,
                                 const Eigen::Vector2d& to);
// The symmetric local path between two configurations given by position and heading angle.
BezierCurve LocalPath(const Eigen::Vector2d& a, double heading_a, const Eigen::Vector2d& b,
                      double heading_b, const LocalPathLimits& limits);
// Whether a curve (built from these end directions) respects the limits.
bool Admissible(const BezierCurve& curve, const Eigen::Vector2d& dir_a,
                const Eigen::Vector2d& dir_b, const LocalPathLimits& limits);

// Samples a curve at (roughly) equal arc-length steps: parameter values t_0 = 0 .. t_n = 1.
class ArcLengthTable {
  public:
    explicit ArcLengthTable(const BezierCurve& curve, int resolution = 64);
    double length() const { return s_.back(); }
    // The parameter at arc length s (clamped).
    double ParameterAt(double s) const;

  private:
    std::array<double, 65> s_{};
    int n_ = 64;
};

}  // namespace mocapnav::planner
