#pragma once
// OMPL's local path check for the box model: walks the Bezier between two states and repairs
// the heights along it (CurveChecker), like a motion validator for a custom curve family.

#include <ompl/base/MotionValidator.h>

#include "planner/box_model_state_space.h"
#include "planner/curve_checker.h"

namespace mocapnav::planner {

class BezierMotionValidator : public ompl::base::MotionValidator {
  public:
    BezierMotionValidator(const ompl::base::SpaceInformationPtr& si, const CurveChecker& checker);
    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                     std::pair<ompl::base::State*, double>& last_valid) const override;

  private:
    const BoxModelStateSpace& space_;
    const CurveChecker& checker_;
};

}  // namespace mocapnav::planner
