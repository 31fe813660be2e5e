// OMPL's own planners over all 8 DOF (RRT-Connect, LazyPRM, BIT*), the baselines the
// Chainmail PRM is compared with.

#include <cmath>

#include <fmt/format.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/informed/RejectionInfSampler.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include "core/error.h"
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
        : ob::StateSampler(space), params_(params), lo_(lo), hi_(hi), rng_(seed, "ompl-baseline") {}
    void sampleUniform(ob::State* s) override {
        BoxHeights h;
        for (int i = 0; i < kNumBoxes; ++i) {
            const BoxParams& b = params_.boxes[static_cast<size_t>(i)];
            h[static_cast<size_t>(i)] = rng_.Uniform(b.lowest_m, b.highest_m);
        }
        // y first, as GCC evaluated the two arguments (their order is unspecified).
        const double y = rng_.Uniform(lo_.y(), hi_.y());
        const double x = rng_.Uniform(lo_.x(), hi_.x());
        const Eigen::Vector2d p(x, y);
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

// Path length, with informed sampling by rejection from the seeded sampler: OMPL's direct
// informed sampler knows only real-vector and SE(2)/SE(3) spaces.
class PathLengthRejectionInformed : public ob::PathLengthOptimizationObjective {
  public:
    using ob::PathLengthOptimizationObjective::PathLengthOptimizationObjective;
    ob::InformedSamplerPtr allocInformedStateSampler(const ob::ProblemDefinitionPtr& problem,
                                                     unsigned int max_calls) const override {
        return std::make_shared<ob::RejectionInfSampler>(problem, max_calls);
    }
};

// LazyPRM with a linear nearest-neighbour structure: OMPL's default GNAT picks its pivots with
// a process-wide random stream, so two runs with one seed would differ.
class LinearLazyPrm : public og::LazyPRM {
  public:
    using og::LazyPRM::LazyPRM;
    void setup() override {
        if (!nn_) {
            nn_ = std::make_shared<ompl::NearestNeighborsLinear<Vertex>>();
            nn_->setDistanceFunction(
                [this](const Vertex a, const Vertex b) { return distanceFunction(a, b); });
        }
        og::LazyPRM::setup();
    }
};

// An OMPL planner whose own random stream (RRT's and RRT*'s goal bias) starts from the run's
// seed instead of OMPL's process-wide one.
template <class Planner>
class Seeded : public Planner {
  public:
    Seeded(const ob::SpaceInformationPtr& si, std::uint64_t seed) : Planner(si) {
        this->rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed * 2654435761u + 1));
    }
};

ob::PlannerPtr MakeBaseline(const PlannerSettings& s, const ob::SpaceInformationPtr& si) {
    switch (s.kind) {
        case PlannerKind::kLazyPrm: {
            auto prm = std::make_shared<LinearLazyPrm>(si);
            return prm;
        }
        case PlannerKind::kRrt: {
            auto rrt = std::make_shared<Seeded<og::RRT>>(si, s.seed);
            rrt->setNearestNeighbors<ompl::NearestNeighborsLinear>();
            rrt->setRange(s.rrt_range_m);
            return rrt;
        }
        case PlannerKind::kRrtStar: {
            auto rrt = std::make_shared<Seeded<og::RRTstar>>(si, s.seed);
            rrt->setNearestNeighbors<ompl::NearestNeighborsLinear>();
            rrt->setRange(s.rrt_range_m);
            return rrt;
        }
        case PlannerKind::kBitStar: {
            auto bit = std::make_shared<og::BITstar>(si, "kBITstar");  // k-nearest BIT*
            bit->setStopOnSolnImprovement(true);  // the first solution, as the others
            return bit;
        }
        default: {
            auto rrt = std::make_shared<og::RRTConnect>(si);
            rrt->setNearestNeighbors<ompl::NearestNeighborsLinear>();
            rrt->setRange(s.rrt_range_m);
            return rrt;
        }
    }
}

// OMPL's solution path as the plan's: its states, its length, and samples at the frame rate
// along OMPL's own interpolation, the heights as the planner left them.
void TakeSolution(const og::PathGeometric& path, const PlannerSettings& s, PlanResult& r) {
    for (size_t i = 0; i < path.getStateCount(); ++i) {
        const ob::State* st = path.getState(i);
        const double h = BoxModelStateSpace::Heading(st);
        r.raw.push_back(
            {BoxModelStateSpace::Position(st), Eigen::Vector2d(std::cos(h), std::sin(h))});
    }
    r.raw_length_m = path.length();
    og::PathGeometric dense = path;
    dense.interpolate(std::max<unsigned>(
        2, static_cast<unsigned>(std::ceil(path.length() * s.fps / s.walk_speed_mps))));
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
}

// Start and goal, with the heights a Chainmail repair gives them (neutral where free); false,
// with the status said, when either collides.
bool SetStartAndGoal(const scene::Scene& scene, PlanningContext& context,
                     ob::ProblemDefinition& pdef, PlanResult& r) {
    ob::ScopedState<> start(context.si()), goal(context.si());
    for (auto [pose, state] :
         {std::pair{scene.start, start.get()}, std::pair{scene.goal, goal.get()}}) {
        const Eigen::Vector2d p(pose.x, pose.y),
            d(std::cos(pose.heading_rad), std::sin(pose.heading_rad));
        BoxModelStateSpace::Set(state, p, pose.heading_rad, context.checker().Repair(p, d).heights);
    }
    if (!context.si()->isValid(start.get())) {
        r.status = PlanStatus::kStartBlocked;
        r.reason = "the start collides";
        return false;
    }
    if (!context.si()->isValid(goal.get())) {
        r.status = PlanStatus::kGoalBlocked;
        r.reason = "the goal collides";
        return false;
    }
    pdef.setStartAndGoalStates(start, goal);
    return true;
}

// The roadmap or trees the planner grew, as learning statistics.
void TakeLearningStats(const ob::Planner& planner, const PlanningContext& context, double seconds,
                       PlanResult& r) {
    r.learning.seconds = seconds;
    ob::PlannerData data(context.si());
    planner.getPlannerData(data);
    r.rrt_states = static_cast<long>(data.numVertices());
    r.learning.milestones = r.rrt_states;
    r.learning.edges = static_cast<long>(data.numEdges());
    r.learning.collision_tests = context.world().tests();
}

}  // namespace

PlanResult PlanOmplBaseline(const scene::Scene& scene, const BoxModelParams& params,
                            const PlannerSettings& settings) {
    MOCAPNAV_CHECK(IsOmplBaseline(settings.kind), "not an OMPL baseline planner");
    const PlannerSettings& s = settings;
    const std::string name(PlannerKindName(s.kind));
    PlanningContext context(scene, params, s);
    PlanResult r;
    r.kind = s.kind;
    const core::Stopwatch watch;
    auto& space = const_cast<BoxModelStateSpace&>(context.space());
    space.setStateSamplerAllocator([&params, &scene, seed = s.seed](const ob::StateSpace* sp) {
        return std::make_shared<SeededUniformSampler>(sp, params, scene.floor_min, scene.floor_max,
                                                      seed);
    });
    auto pdef = std::make_shared<ob::ProblemDefinition>(context.si());
    if (!SetStartAndGoal(scene, context, *pdef, r)) return r;
    if (s.kind == PlannerKind::kBitStar || s.kind == PlannerKind::kRrtStar) {
        auto objective = std::make_shared<PathLengthRejectionInformed>(context.si());
        // Any solution satisfies it: the optimizing planners stop at their first, as the rest.
        objective->setCostThreshold(objective->infiniteCost());
        pdef->setOptimizationObjective(objective);
    }
    const ob::PlannerPtr planner = MakeBaseline(s, context.si());
    planner->setProblemDefinition(pdef);
    long checks = 0;
    bool timed_out = false;
    const ob::PlannerStatus status = planner->solve(ob::PlannerTerminationCondition([&] {
        timed_out = timed_out || watch.Elapsed() > s.ompl_max_time_s;
        return ++checks > s.rrt_max_iterations || timed_out;
    }));
    TakeLearningStats(*planner, context, watch.Elapsed(), r);
    if (status != ob::PlannerStatus::EXACT_SOLUTION) {
        r.status = PlanStatus::kNoConnection;
        r.reason = timed_out ? fmt::format("{} found no path in {} s", name, s.ompl_max_time_s)
                             : fmt::format("{} found no path in {} termination checks", name,
                                           s.rrt_max_iterations);
        return r;
    }
    TakeSolution(*pdef->getSolutionPath()->as<og::PathGeometric>(), s, r);
    r.status = PlanStatus::kSolved;
    return r;
}

}  // namespace mocapnav::planner
