#pragma once
// Walks a local path and finds the box heights along it: at every sample the Chainmail
// repair gives the heights the obstacles require, then the heights are limited in rate so
// that boxes rise and sink no faster than a character can (they start moving before the
// obstacle), and the limited heights are checked again.

#include <atomic>
#include <vector>

#include "planner/bezier.h"
#include "planner/box_model_checker.h"

namespace mocapnav::planner {

// Per-metre rates from per-second ones at a walking speed.
struct HeightRates {
    double rise_per_m = 1.25;
    double sink_per_m = 1.0;
};

// Raises each box's height profile to respect the rates: a box that must be up by u at one
// sample is up by at least u - rate * distance around it (a forward and a backward pass).
// Heights are taken relative to `neutral`; rises and sinks are limited separately.
void LimitHeightRates(std::vector<BoxHeights>& heights, const BoxHeights& neutral, double step_m,
                      const HeightRates& rates);

// Whether consecutive boxes keep their link limits and stay within their joint limits.
bool ChainConsistent(const BoxModelParams& params, const BoxHeights& h);

struct CurveCheckStats {
    std::atomic<long> curves{0}, samples{0}, repaired_samples{0};
};

class CurveChecker {
  public:
    CurveChecker(const BoxModelChecker& checker, const LocalPathLimits& limits, double resolution_m,
                 RepairMode mode, HeightRates rates)
        : checker_(checker),
          limits_(limits),
          resolution_m_(resolution_m),
          mode_(mode),
          rates_(rates) {}

    // Whether the curve is admissible (forward, bounded curvature) and every sample can be
    // freed, with rate-limited heights. `heights`, when given, receives the heights at
    // samples every `resolution_m` of arc length (both ends included).
    bool Check(const BezierCurve& curve, const Eigen::Vector2d& dir_a, const Eigen::Vector2d& dir_b,
               std::vector<BoxHeights>* heights = nullptr) const;
    // Only the first `fraction` of the curve's arc length (for OMPL's lastValid query).
    double ValidFraction(const BezierCurve& curve) const;

    const BoxModelChecker& checker() const { return checker_; }
    const LocalPathLimits& limits() const { return limits_; }
    double resolution_m() const { return resolution_m_; }
    RepairMode mode() const { return mode_; }
    const HeightRates& rates() const { return rates_; }
    CurveCheckStats& stats() const { return stats_; }

  private:
    const BoxModelChecker& checker_;
    LocalPathLimits limits_;
    double resolution_m_;
    RepairMode mode_;
    HeightRates rates_;
    mutable CurveCheckStats stats_;
};

}  // namespace mocapnav::planner
