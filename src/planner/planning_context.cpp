#include "planner/planning_context.h"

#include <fmt/format.h>
#include <ompl/util/Console.h>

#include "core/error.h"
#include "planner/bezier_motion_validator.h"

namespace mocapnav::planner {

std::string_view PlannerKindName(PlannerKind kind) {
    switch (kind) {
        case PlannerKind::kChainmailPrm:
            return "chainmail-prm";
        case PlannerKind::kPrm2d:
            return "prm2d";
        case PlannerKind::kRrtConnect:
            return "rrtconnect";
        case PlannerKind::kLazyPrm:
            return "lazyprm";
        case PlannerKind::kBitStar:
            return "bitstar";
        case PlannerKind::kRrtStar:
            return "rrtstar";
        case PlannerKind::kRrt:
            return "rrt";
    }
    return "?";
}

bool IsOmplBaseline(PlannerKind kind) {
    return kind == PlannerKind::kRrtConnect || kind == PlannerKind::kLazyPrm ||
           kind == PlannerKind::kBitStar || kind == PlannerKind::kRrtStar ||
           kind == PlannerKind::kRrt;
}

bool ParsePlannerKind(std::string_view name, PlannerKind& kind) {
    for (PlannerKind k : kPlannerKinds) {
        if (PlannerKindName(k) == name) {
            kind = k;
            return true;
        }
    }
    return false;
}

std::string PlannerKindNames() {
    std::string out;
    const size_t n = std::size(kPlannerKinds);
    for (size_t i = 0; i < n; ++i)
        out += std::string(i == 0       ? ""
                           : i + 1 == n ? " or "
                                        : ", ") +
               std::string(PlannerKindName(kPlannerKinds[i]));
    return out;
}

PlannerKind PlannerKindOption(std::string_view option, std::string_view name) {
    PlannerKind kind{};
    if (!ParsePlannerKind(name, kind))
        throw core::InputError(fmt::format("{} {}: expected {}", option, name, PlannerKindNames()));
    return kind;
}

std::string PlannerSettings::ToString() const {
    return fmt::format("PlannerSettings({}, {} milestones, k = {}, resolution {} m, seed {})",
                       PlannerKindName(kind), milestones, neighbours, resolution_m, seed);
}

PlanningContext::PlanningContext(const scene::Scene& scene, const BoxModelParams& params,
                                 const PlannerSettings& settings)
    : scene_(scene),
      params_(params),
      settings_(settings),
      mode_(settings.kind == PlannerKind::kPrm2d ? RepairMode::kNone : RepairMode::kChainmail),
      world_(scene),
      checker_(world_, params_),
      curves_(checker_, settings.limits, settings.resolution_m, mode_,
              {params.max_rise_mps / settings.walk_speed_mps,
               params.max_sink_mps / settings.walk_speed_mps}) {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);  // OMPL's progress lines are not ours to print
    space_ = std::make_shared<BoxModelStateSpace>(scene.floor_min, scene.floor_max, params,
                                                  settings.limits);
    si_ = std::make_shared<ompl::base::SpaceInformation>(space_);
    si_->setStateValidityChecker(std::make_shared<BoxModelValidityChecker>(si_, checker_));
    if (!IsOmplBaseline(settings.kind)) {
        si_->setMotionValidator(std::make_shared<BezierMotionValidator>(si_, curves_));
    }
    // OMPL checks the baselines' motions at this fraction of the space's extent.
    si_->setStateValidityCheckingResolution(settings.resolution_m / space_->getMaximumExtent());
    const std::uint64_t seed = settings.seed;
    si_->setValidStateSamplerAllocator([this, seed](const ompl::base::SpaceInformation* si) {
        return std::make_shared<ChainmailSampler>(si, checker_, mode_, seed, sampler_stats_);
    });
    si_->setup();
}

}  // namespace mocapnav::planner
