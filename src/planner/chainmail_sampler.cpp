#include "planner/chainmail_sampler.h"

#include <cmath>

#include "core/log.h"
#include "planner/box_model_state_space.h"

namespace mocapnav::planner {

ChainmailSampler::ChainmailSampler(const ompl::base::SpaceInformation* si,
                                   const BoxModelChecker& checker, RepairMode mode,
                                   std::uint64_t seed, SamplerStats& stats)
    : ompl::base::ValidStateSampler(si),
      checker_(checker),
      mode_(mode),
      rng_(seed, "chainmail-sampler"),
      stats_(stats) {
    name_ = mode == RepairMode::kChainmail ? "chainmail" : "uniform-2d";
}

bool ChainmailSampler::Finish(ompl::base::State* state, const Eigen::Vector2d& p, double heading) {
    stats_.attempts.fetch_add(1, std::memory_order_relaxed);
    const RepairResult r =
        checker_.Repair(p, Eigen::Vector2d(std::cos(heading), std::sin(heading)), mode_);
    if (!r.freed) {
        stats_.rejected.fetch_add(1, std::memory_order_relaxed);
        core::Log().trace("sample ({:.2f}, {:.2f}) heading {:.0f} deg rejected: {}", p.x(), p.y(),
                          heading * 57.2958, r.why);
        return false;
    }
    if (r.moved) stats_.repaired.fetch_add(1, std::memory_order_relaxed);
    stats_.accepted.fetch_add(1, std::memory_order_relaxed);
    BoxModelStateSpace::Set(state, p, heading, r.heights);
    return true;
}

bool ChainmailSampler::sample(ompl::base::State* state) {
    const auto& lo = checker_.world().floor_min();
    const auto& hi = checker_.world().floor_max();
    // One draw at a time: the order of a call's arguments is unspecified (GCC evaluates the
    // last first, clang the first), and a roadmap must not depend on the compiler. y first
    // keeps the roadmaps GCC has always built.
    const double y = rng_.Uniform(lo.y(), hi.y());
    const double x = rng_.Uniform(lo.x(), hi.x());
    const Eigen::Vector2d p(x, y);
    return Finish(state, p, rng_.Uniform(-3.14159265358979323846, 3.14159265358979323846));
}

bool ChainmailSampler::sampleNear(ompl::base::State* state, const ompl::base::State* near,
                                  double distance) {
    const double r = distance * std::sqrt(rng_.Uniform01()),
                 a = rng_.Uniform(0, 2 * 3.14159265358979323846);
    const Eigen::Vector2d p =
        BoxModelStateSpace::Position(near) + r * Eigen::Vector2d(std::cos(a), std::sin(a));
    return Finish(state, p, BoxModelStateSpace::Heading(near) + rng_.Uniform(-0.5, 0.5));
}

}  // namespace mocapnav::planner
