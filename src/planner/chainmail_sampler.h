#pragma once
// The paper's learning-phase sampler (Sec. 6.1) as an OMPL ValidStateSampler: it draws
// (x, y, heading) only; a colliding sample is not rejected but repaired by Chainmail (boxes
// raised over low obstacles, lowered under high ones) and kept if it can be freed. Each
// sampler owns its random stream, seeded from the scene seed, so a roadmap depends only on
// the seed (never on OMPL's process-wide seeding or on other threads).

#include <atomic>

#include <ompl/base/ValidStateSampler.h>

#include "core/rng.h"
#include "planner/box_model_checker.h"

namespace mocapnav::planner {

struct SamplerStats {
    std::atomic<long> attempts{0}, accepted{0}, repaired{0}, rejected{0};
};

class ChainmailSampler : public ompl::base::ValidStateSampler {
  public:
    ChainmailSampler(const ompl::base::SpaceInformation* si, const BoxModelChecker& checker,
                     RepairMode mode, std::uint64_t seed, SamplerStats& stats);
    bool sample(ompl::base::State* state) override;
    bool sampleNear(ompl::base::State* state, const ompl::base::State* near,
                    double distance) override;

  private:
    bool Finish(ompl::base::State* state, const Eigen::Vector2d& p, double heading);
    const BoxModelChecker& checker_;
    RepairMode mode_;
    core::RngStream rng_;
    SamplerStats& stats_;
};

}  // namespace mocapnav::planner
