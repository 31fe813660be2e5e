#pragma once
// The 8-DOF configuration space of the box model as an OMPL state space: (x, y, heading)
// on the floor plus the five box heights (paper Sec. 4.2). Its interpolation follows the
// forward-walking cubic Bezier local path (Sec. 6.1), as OMPL's DubinsStateSpace follows
// Dubins curves; heights are interpolated linearly.

#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include "planner/bezier.h"
#include "planner/box_model.h"
#include "planner/box_model_checker.h"

namespace mocapnav::planner {

class BoxModelStateSpace : public ompl::base::CompoundStateSpace {
  public:
    BoxModelStateSpace(const Eigen::Vector2d& floor_min, const Eigen::Vector2d& floor_max,
                       const BoxModelParams& params, const LocalPathLimits& limits);

    static Eigen::Vector2d Position(const ompl::base::State* s);
    static double Heading(const ompl::base::State* s);
    static BoxHeights Heights(const ompl::base::State* s);
    static void Set(ompl::base::State* s, const Eigen::Vector2d& p, double heading,
                    const BoxHeights& h);

    // The local path between two states.
    BezierCurve Curve(const ompl::base::State* a, const ompl::base::State* b) const;

    // Chord length, plus how far each heading line is from the chord (|sin| of the angle,
    // weighted), plus the height changes: cheap, symmetric, and small when the Bezier between
    // them is short.
    double distance(const ompl::base::State* a, const ompl::base::State* b) const override;
    void interpolate(const ompl::base::State* from, const ompl::base::State* to, double t,
                     ompl::base::State* state) const override;
    double getMaximumExtent() const override;
    bool isMetricSpace() const override { return false; }
    bool hasSymmetricDistance() const override { return true; }
    bool hasSymmetricInterpolate() const override { return true; }

  private:
    LocalPathLimits limits_;
    double extent_;
};

// A state is valid when its heights keep the chain's limits and every box is free.
class BoxModelValidityChecker : public ompl::base::StateValidityChecker {
  public:
    BoxModelValidityChecker(const ompl::base::SpaceInformationPtr& si,
                            const BoxModelChecker& checker)
        : ompl::base::StateValidityChecker(si), checker_(checker) {}
    bool isValid(const ompl::base::State* state) const override;

  private:
    const BoxModelChecker& checker_;
};

}  // namespace mocapnav::planner
