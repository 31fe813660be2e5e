// RRT-Connect baseline over all 8 DOF (OMPL), for comparison with the Chainmail PRM.

#include <cmath>

#include <fmt/format.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/StateSampler.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "core/rng.h"
#include "core/stage.h"
#include "planner/planner.h"

namespace mocapnav::planner {
namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace {

// A uniform sampler of all 8 DOF with its own seeded stream (OMPL's default sampler draws
// from the process-wide RNG).
class SeededUniformSampler : public ob::StateSampler {
  public:
    SeededUniformSampler(const ob::StateSpace* space, const BoxModelParams& params,
                         Eigen::Vector2d lo, Eigen::Vector2d hi, std::uint64_t seed)
        : ob::StateSampler(space), params_(params), lo_(lo), hi_(hi), rng_(seed, "rrt-connect") {}
    void sampleUniform(ob::State* s) override {
        BoxHeights h;
        for (int i = 0; i < kNumBoxes; ++i) {
            const BoxParams& b = params_.boxes[static_cast<size_t>(i)];
            h[static_cast<size_t>(i)] = rng_.Uniform(b.lowest_m, b.highest_m);
        }
        const Eigen::Vector2d p(rng_.Uniform(lo_.x(), hi_.x()), rng_.Uniform(lo_.y(), hi_.y()));
        BoxModelStateSpace::Set(s, p, rng_.Uniform(-M_PI, M_PI), h);
    }
    void sampleUniformNear(ob::State* s, const ob::State* near, double distance) override {
        sampleUniform(s);
        space_->interpolate(near, s,
                            std::min(1.0, distance / std::max(1e-9, space_->distance(near, s))), s);
    }
    void sampleGaussian(ob::State* s, const ob::State* mean, double stddev) override {
        sampleUniformNear(s, mean, stddev);
    }

  private:
    const BoxModelParams& params_;
    Eigen::Vector2d lo_, hi_;
    core::RngStream rng_;
};

}  // namespace

PlanResult PlanRrtConnect(const scene::Scene& scene, const BoxModelParams& params,
                          const PlannerSettings& settings) {
    PlannerSettings s = settings;
    s.kind = PlannerKind::kRrtConnect;
    PlanningContext context(scene, params, s);
    PlanResult r;
    r.kind = PlannerKind::kRrtConnect;
    const core::Stopwatch watch;
    auto& space = const_cast<BoxModelStateSpace&>(context.space());
    space.setStateSamplerAllocator([&params, &scene, seed = s.seed](const ob::StateSpace* sp) {
        return std::make_shared<SeededUniformSampler>(sp, params, scene.floor_min, scene.floor_max,
                                                      seed);
    });
    auto pdef = std::make_shared<ob::ProblemDefinition>(context.si());
    ob::ScopedState<> start(context.si()), goal(context.si());
    // Start and goal keep the heights a Chainmail repair gives them (neutral where free).
    for (auto [pose, state] :
         {std::pair{scene.start, start.get()}, std::pair{scene.goal, goal.get()}}) {
        const Eigen::Vector2d p(pose.x, pose.y),
            d(std::cos(pose.heading_rad), std::sin(pose.heading_rad));
        BoxModelStateSpace::Set(state, p, pose.heading_rad, context.checker().Repair(p, d).heights);
    }
    if (!context.si()->isValid(start.get())) {
        r.status = PlanStatus::kStartBlocked;
        r.reason = "the start collides";
        return r;
    }
    if (!context.si()->isValid(goal.get())) {
        r.status = PlanStatus::kGoalBlocked;
        r.reason = "the goal collides";
        return r;
    }
    pdef->setStartAndGoalStates(start, goal);
    auto rrt = std::make_shared<og::RRTConnect>(context.si());
    rrt->setNearestNeighbors<ompl::NearestNeighborsLinear>();
    rrt->setRange(s.rrt_range_m);
    rrt->setProblemDefinition(pdef);
    long iterations = 0;
    const ob::PlannerStatus status = rrt->solve(
        ob::PlannerTerminationCondition([&] { return ++iterations > s.rrt_max_iterations; }));
    r.learning.seconds = watch.Elapsed();
    ob::PlannerData data(context.si());
    rrt->getPlannerData(data);
    r.rrt_states = static_cast<long>(data.numVertices());
    r.learning.milestones = r.rrt_states;
    r.learning.collision_tests = context.world().tests();
    if (status != ob::PlannerStatus::EXACT_SOLUTION) {
        r.status = PlanStatus::kNoConnection;
        r.reason = fmt::format("RRT-Connect found no path in {} iterations", s.rrt_max_iterations);
        return r;
    }
    const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    for (size_t i = 0; i < path->getStateCount(); ++i) {
        const ob::State* st = path->getState(i);
        const double h = BoxModelStateSpace::Heading(st);
        r.raw.push_back(
            {BoxModelStateSpace::Position(st), Eigen::Vector2d(std::cos(h), std::sin(h))});
    }
    r.raw_length_m = path->length();
    // Samples at the frame rate along OMPL's own interpolation, heights as RRT-Connect left them.
    og::PathGeometric dense = *path;
    dense.interpolate(std::max<unsigned>(
        2, static_cast<unsigned>(std::ceil(path->length() * s.fps / s.walk_speed_mps))));
    double arc = 0;
    for (size_t i = 0; i < dense.getStateCount(); ++i) {
        const ob::State* st = dense.getState(i);
        if (i > 0)
            arc += (BoxModelStateSpace::Position(st) -
                    BoxModelStateSpace::Position(dense.getState(i - 1)))
                       .norm();
        PathSample ps;
        ps.s_m = arc;
        ps.t_s = arc / s.walk_speed_mps;
        ps.position = BoxModelStateSpace::Position(st);
        ps.heading_rad = BoxModelStateSpace::Heading(st);
        ps.heights = BoxModelStateSpace::Heights(st);
        r.samples.push_back(ps);
    }
    r.status = PlanStatus::kSolved;
    return r;
}

}  // namespace mocapnav::planner
