#pragma once
// What every planning stage of one scene shares: the collision world, the box-model checker,
// the curve checker and OMPL's space information (state space, validity, motion validator).

#include <memory>

#include <ompl/base/SpaceInformation.h>

#include "planner/box_model_checker.h"
#include "planner/box_model_state_space.h"
#include "planner/chainmail_sampler.h"
#include "planner/curve_checker.h"
#include "planner/planner_settings.h"
#include "scene/scene.h"

namespace mocapnav::planner {

class PlanningContext {
  public:
    // The scene and params must outlive the context.
    PlanningContext(const scene::Scene& scene, const BoxModelParams& params,
                    const PlannerSettings& settings);

    const scene::Scene& scene() const { return scene_; }
    const BoxModelParams& params() const { return params_; }
    const PlannerSettings& settings() const { return settings_; }
    const CollisionWorld& world() const { return world_; }
    const BoxModelChecker& checker() const { return checker_; }
    const CurveChecker& curves() const { return curves_; }
    const ompl::base::SpaceInformationPtr& si() const { return si_; }
    const BoxModelStateSpace& space() const { return *space_; }
    SamplerStats& sampler_stats() { return sampler_stats_; }
    const SamplerStats& sampler_stats() const { return sampler_stats_; }
    RepairMode mode() const { return mode_; }

  private:
    const scene::Scene& scene_;
    const BoxModelParams& params_;
    PlannerSettings settings_;
    RepairMode mode_;
    CollisionWorld world_;
    BoxModelChecker checker_;
    CurveChecker curves_;
    std::shared_ptr<BoxModelStateSpace> space_;
    ompl::base::SpaceInformationPtr si_;
    SamplerStats sampler_stats_;
};

}  // namespace mocapnav::planner
