#include "planner/planner.h"

#include <fmt/format.h>

#include "core/budget.h"
#include "core/error.h"
#include "core/stage.h"
#include "planner/roadmap.h"

namespace mocapnav::planner {

Planner::Planner(const scene::Scene& scene, const BoxModelParams& params,
                 const PlannerSettings& settings)
    : context_(scene, params, settings) {
    MOCAPNAV_CHECK(!IsOmplBaseline(settings.kind),
                   "an OMPL baseline has no roadmap of ours: use PlanOmplBaseline");
}

const Roadmap& Planner::Learn() {
    if (!roadmap_) {
        roadmap_ = LearnRoadmap(context_);
        adjacency_ = roadmap_->Adjacency();
    }
    return *roadmap_;
}

void Planner::LoadRoadmap(const std::filesystem::path& path) {
    Roadmap map = Roadmap::Load(path);
    if (map.fingerprint != RoadmapFingerprint(context_)) {
        throw core::InputError(
            {path.string()},
            "this roadmap was built for another scene, box model or planner "
            "settings (its fingerprint differs): delete it or pass another --roadmap");
    }
    roadmap_ = std::move(map);
    adjacency_ = roadmap_->Adjacency();
    loaded_ = true;
}

namespace {

// Where the budget ran out or an interrupt came: an interrupt throws (the run ends as
// interrupted), a budget ends the query with what it got to.
void OutOfBudget(const PlannerSettings& s, const Roadmap* map, PlanResult& r) {
    core::ThrowIfInterrupted();
    const core::Budget spent = core::BudgetSpent();
    if (spent == core::Budget::kLeft) return;
    r.status = PlanStatus::kPlanningBudget;
    r.reason = spent == core::Budget::kTime
                   ? fmt::format("the planning budget of {:g} s (--max-planning-s) ran out",
                                 s.max_planning_s)
                   : fmt::format("the planning budget of {:g} MB (--max-planning-mb) ran out",
                                 s.max_planning_mb);
    if (map)
        r.reason += fmt::format(
            ": {} milestones and {} edges learned{}", map->milestones.size(), map->edges.size(),
            r.grown_from_milestones > 0 ? fmt::format(" (grown from {})", r.grown_from_milestones)
                                        : "");
    r.samples.clear();
}

}  // namespace

PlanResult Planner::Plan(const scene::FloorPose& start, const scene::FloorPose& goal) {
    const PlannerSettings& s = context_.settings();
    const core::BudgetScope budget(s.max_planning_s, s.max_planning_mb);
    std::optional<PlanResult> r;
    if (!roadmap_ && s.plain_sight) r = PlanInPlainSight(start, goal);
    if (!r) {
        Learn();
        r = PlanOnRoadmap(start, goal);
    }
    // Past the budget the query's checks fail at once; then the result says why.
    OutOfBudget(s, roadmap_ ? &*roadmap_ : nullptr, *r);
    return *r;
}

std::optional<PlanResult> Planner::PlanInPlainSight(const scene::FloorPose& start,
                                                    const scene::FloorPose& goal) const {
    const QueryResult q = ConnectDirectly(context_, start, goal);
    const bool blocked =
        q.status == PlanStatus::kStartBlocked || q.status == PlanStatus::kGoalBlocked;
    if (q.status != PlanStatus::kSolved && !blocked) return std::nullopt;  // a roadmap may
    PlanResult r;
    r.kind = context_.settings().kind;
    r.query = q.stats;
    r.plain_sight = q.status == PlanStatus::kSolved;
    FinishQuery(context_, q, r);  // a blocked end needs no roadmap to be refused
    return r;
}

PlanResult Planner::PlanOnRoadmap(const scene::FloorPose& start, const scene::FloorPose& goal) {
    PlanResult r;
    r.kind = context_.settings().kind;
    r.learning = roadmap_->stats;
    r.roadmap_loaded = loaded_;
    QueryResult q = QueryRoadmap(context_, *roadmap_, adjacency_, start, goal);
    const int base = context_.settings().milestones;
    for (int m = 2 * base; q.status == PlanStatus::kNoConnection && !loaded_ &&
                           m <= base * context_.settings().grow_factor && !core::StopRequested();
         m *= 2) {
        PlannerSettings grown = context_.settings();
        grown.milestones = m;
        PlanningContext bigger(context_.scene(), context_.params(), grown);
        Roadmap map = LearnRoadmap(bigger);
        map.fingerprint = RoadmapFingerprint(context_);
        std::vector<std::vector<int>> adjacency = map.Adjacency();
        QueryResult again = QueryRoadmap(context_, map, adjacency, start, goal);
        again.stats.seconds += q.stats.seconds;
        if (r.grown_from_milestones == 0) r.grown_from_milestones = base;
        roadmap_ = std::move(map);
        adjacency_ = std::move(adjacency);
        const double learned_s = r.learning.seconds;
        r.learning = roadmap_->stats;
        r.learning.seconds += learned_s;
        q = std::move(again);
    }
    if (r.grown_from_milestones > 0 && q.status == PlanStatus::kNoConnection)
        q.reason += fmt::format(" (nor when grown from {} to {} milestones)", base,
                                roadmap_->milestones.size());
    r.query = q.stats;
    FinishQuery(context_, q, r);
    return r;
}

void FinishQuery(const PlanningContext& context, const QueryResult& q, PlanResult& r) {
    r.status = q.status;
    r.reason = q.reason;
    if (!q.waypoints.empty()) {
        r.raw = q.waypoints;
        r.raw_length_m = PathLength(r.raw, context.settings().limits);
    }
    if (q.status != PlanStatus::kSolved) return;
    const core::Stopwatch watch;
    r.shortcut = ShortcutPath(context.curves(), r.raw, r.smoothing);
    r.shortcut_length_m = PathLength(r.shortcut, context.settings().limits);
    r.smoothed =
        SmoothPath(context.curves(), r.shortcut, context.settings().smoothing_passes, r.smoothing);
    r.smoothed_length_m = PathLength(r.smoothed, context.settings().limits);
    SampledPath sampled = SamplePath(context, r.smoothed);
    // Sampled densely, a smoothed or shortcut path can graze what the roadmap's coarser edge
    // checks passed: then the path before smoothing, then the roadmap's own, if either holds.
    for (const std::vector<Waypoint>* fallback : {&r.shortcut, &r.raw}) {
        if (sampled.valid) break;
        SampledPath other = SamplePath(context, *fallback);
        if (!other.valid) continue;
        r.smoothed = *fallback;
        r.smoothed_length_m = PathLength(r.smoothed, context.settings().limits);
        sampled = std::move(other);
    }
    r.smoothing.seconds = watch.Elapsed();
    if (!sampled.valid) {
        r.status = PlanStatus::kInvalidPath;
        r.reason = sampled.reason;
        return;
    }
    r.samples = std::move(sampled.samples);
}

}  // namespace mocapnav::planner
