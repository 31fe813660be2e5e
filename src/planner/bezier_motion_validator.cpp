#include "planner/bezier_motion_validator.h"

#include <cmath>

#include <ompl/base/SpaceInformation.h>

namespace mocapnav::planner {
namespace ob = ompl::base;

BezierMotionValidator::BezierMotionValidator(const ob::SpaceInformationPtr& si,
                                             const CurveChecker& checker)
    : ob::MotionValidator(si),
      space_(*si->getStateSpace()->as<BoxModelStateSpace>()),
      checker_(checker) {}

bool BezierMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
    const BezierCurve c = space_.Curve(s1, s2);
    const bool ok = checker_.Check(c, c.Direction(0), c.Direction(1));
    if (ok) {
        ++valid_;
    } else {
        ++invalid_;
    }
    return ok;
}

bool BezierMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                        std::pair<ob::State*, double>& last_valid) const {
    if (checkMotion(s1, s2)) return true;
    const double f = checker_.ValidFraction(space_.Curve(s1, s2));
    if (last_valid.first) space_.interpolate(s1, s2, f, last_valid.first);
    last_valid.second = f;
    return false;
}

}  // namespace mocapnav::planner
