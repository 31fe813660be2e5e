#pragma once
// The planner of the paper (Sec. 6.1) as one object per scene: a learning phase that builds
// (or loads) the roadmap once, and queries that connect, search, shortcut, smooth and sample.
// Planning failure is a status, never an exception; bad input (a roadmap of another scene)
// is an InputError.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/path_postprocess.h"
#include "planner/planning_context.h"
#include "planner/roadmap.h"
#include "planner/roadmap_query.h"

namespace mocapnav::planner {

struct PlanResult {
    PlanStatus status = PlanStatus::kNoConnection;
    std::string reason;
    PlannerKind kind = PlannerKind::kChainmailPrm;
    std::vector<Waypoint> raw, shortcut, smoothed;  // Fig. 9: searched, detours removed, smoothed
    double raw_length_m = 0, shortcut_length_m = 0, smoothed_length_m = 0;
    std::vector<PathSample> samples;  // at the animation frame rate
    LearningStats learning;
    bool roadmap_loaded = false;
    int grown_from_milestones = 0;  // the milestones the roadmap had before a query grew it
    bool plain_sight = false;       // solved by the straight local path, with no roadmap
    QueryStats query;
    SmoothingStats smoothing;
    long rrt_states = 0;  // RRT-Connect tree sizes
    bool solved() const { return status == PlanStatus::kSolved; }
};

class Planner {
  public:
    // The scene and params must outlive the planner. `settings.kind` must not be rrtconnect.
    Planner(const scene::Scene& scene, const BoxModelParams& params,
            const PlannerSettings& settings);

    // The learning phase: builds the roadmap unless one is loaded already.
    const Roadmap& Learn();
    // Uses a saved roadmap instead of learning; throws InputError when it was built for
    // another scene, box model or settings.
    void LoadRoadmap(const std::filesystem::path& path);
    bool has_roadmap() const { return roadmap_.has_value(); }
    const Roadmap& roadmap() const { return *roadmap_; }
    const Roadmap* roadmap_or_null() const { return roadmap_ ? &*roadmap_ : nullptr; }
    // The roadmap's edges at each milestone (with a roadmap).
    const std::vector<std::vector<int>>& adjacency() const { return adjacency_; }
    const PlanningContext& context() const { return context_; }

    // A query on the roadmap (learning first if needed). Where it finds no connection, the
    // roadmap is learned again with twice the milestones (up to settings.grow_factor times) and
    // kept: it is the same scene's, box model's and settings' roadmap, grown. With no roadmap
    // yet and settings.plain_sight, the straight local path is tried first: if it holds, no
    // roadmap is learned (has_roadmap() stays false), nor where start or goal is blocked.
    // Within the time and memory budgets.
    PlanResult Plan(const scene::FloorPose& start, const scene::FloorPose& goal);

  private:
    // Solved by the straight local path, or refused for a blocked end; nullopt: a roadmap may
    // connect them.
    std::optional<PlanResult> PlanInPlainSight(const scene::FloorPose& start,
                                               const scene::FloorPose& goal) const;
    PlanResult PlanOnRoadmap(const scene::FloorPose& start, const scene::FloorPose& goal);

    PlanningContext context_;
    std::optional<Roadmap> roadmap_;
    std::vector<std::vector<int>> adjacency_;
    bool loaded_ = false;
};

// Shortcuts, smooths and samples a query's waypoints with `context`'s checks into `r` (its
// status and reason too): a path that fails the dense check falls back to the one before
// smoothing, then to the roadmap's own.
void FinishQuery(const PlanningContext& context, const QueryResult& q, PlanResult& r);

// One of OMPL's planners over all 8 DOF (settings.kind: RRT-Connect, LazyPRM or BIT*; heights
// sampled within their limits like x, y and the heading), with a seeded sampler and a cap on
// termination checks, so it is deterministic too; stopped at the first exact solution.
PlanResult PlanOmplBaseline(const scene::Scene& scene, const BoxModelParams& params,
                            const PlannerSettings& settings);

}  // namespace mocapnav::planner
