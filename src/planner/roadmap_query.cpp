#include "planner/roadmap_query.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include <fmt/format.h>

#include "core/stage.h"
#include "planner/planning_context.h"

namespace mocapnav::planner {
namespace {

Eigen::Vector2d Line(double heading) { return {std::cos(heading), std::sin(heading)}; }

struct Link {
    int milestone;
    int sign;  // direction along the milestone's line: +1 or -1
    double length;
};

// Local paths from a fixed pose to the nearest milestones (towards them, or from them when
// `into` is true, i.e. milestone -> pose).
std::vector<Link> Connect(const PlanningContext& c, const Roadmap& map, const Eigen::Vector2d& p,
                          const Eigen::Vector2d& dir, bool into, QueryStats& stats) {
    std::vector<int> order(map.milestones.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
        const double da = (map.milestones[static_cast<size_t>(a)].position - p).squaredNorm();
        const double db = (map.milestones[static_cast<size_t>(b)].position - p).squaredNorm();
        return da < db || (da == db && a < b);
    });
    std::vector<Link> links;
    int tried = 0;
    for (int m : order) {
        if (tried >= c.settings().query_neighbours) break;
        const Milestone& ms = map.milestones[static_cast<size_t>(m)];
        const Eigen::Vector2d from = into ? ms.position : p, to = into ? p : ms.position;
        const Eigen::Vector2d md = DirectionTowards(Line(ms.heading_rad), from, to);
        const Eigen::Vector2d da = into ? md : dir, db = into ? dir : md;
        const BezierCurve curve = DirectedCurve(from, da, to, db, c.settings().limits);
        if (!Admissible(curve, da, db, c.settings().limits))
            continue;  // not counted: geometry only
        ++tried;
        ++stats.connection_checks;
        if (c.curves().Check(curve, da, db)) {
            links.push_back({m, md.dot(Line(ms.heading_rad)) > 0 ? 1 : -1, curve.Length()});
        }
    }
    return links;
}

}  // namespace

std::string_view PlanStatusName(PlanStatus status) {
    switch (status) {
        case PlanStatus::kSolved:
            return "solved";
        case PlanStatus::kStartBlocked:
            return "start_blocked";
        case PlanStatus::kGoalBlocked:
            return "goal_blocked";
        case PlanStatus::kNoConnection:
            return "no_connection";
        case PlanStatus::kInvalidPath:
            return "invalid_path";
        case PlanStatus::kPlanningBudget:
            return "planning_budget";
    }
    return "?";
}

core::ScenarioStatus ScenarioStatusOf(PlanStatus status) {
    using S = core::ScenarioStatus;
    switch (status) {
        case PlanStatus::kSolved:
            return S::kOk;
        case PlanStatus::kStartBlocked:
            return S::kStartBlocked;
        case PlanStatus::kGoalBlocked:
            return S::kGoalBlocked;
        case PlanStatus::kNoConnection:
            return S::kNoConnection;
        case PlanStatus::kInvalidPath:
            return S::kInvalidPath;
        case PlanStatus::kPlanningBudget:
            return S::kPlanningBudget;
    }
    return S::kFailed;
}

namespace {

// Whether start and goal stand where the box model fits; if not, the status that says which.
bool EndsFree(const PlanningContext& c, const scene::FloorPose& start, const scene::FloorPose& goal,
              QueryResult& r) {
    const RepairResult rs =
        c.checker().Repair({start.x, start.y}, Line(start.heading_rad), c.mode());
    if (!rs.freed) {
        r.status = PlanStatus::kStartBlocked;
        r.reason =
            fmt::format("the start ({:.2f}, {:.2f}) cannot be freed: {}", start.x, start.y, rs.why);
        return false;
    }
    const RepairResult rg = c.checker().Repair({goal.x, goal.y}, Line(goal.heading_rad), c.mode());
    if (!rg.freed) {
        r.status = PlanStatus::kGoalBlocked;
        r.reason =
            fmt::format("the goal ({:.2f}, {:.2f}) cannot be freed: {}", goal.x, goal.y, rg.why);
        return false;
    }
    return true;
}

// The local path straight from start to goal, if it is admissible and holds.
bool DirectPathHolds(const PlanningContext& c, const Waypoint& s, const Waypoint& g,
                     QueryStats& stats, double& length) {
    const BezierCurve direct =
        DirectedCurve(s.position, s.direction, g.position, g.direction, c.settings().limits);
    if (!Admissible(direct, s.direction, g.direction, c.settings().limits)) return false;
    ++stats.connection_checks;
    length = direct.Length();
    return c.curves().Check(direct, s.direction, g.direction);
}

}  // namespace

QueryResult ConnectDirectly(const PlanningContext& c, const scene::FloorPose& start,
                            const scene::FloorPose& goal) {
    const core::Stopwatch watch;
    QueryResult r;
    const Waypoint s{{start.x, start.y}, Line(start.heading_rad)},
        g{{goal.x, goal.y}, Line(goal.heading_rad)};
    double length = 0;
    if (EndsFree(c, start, goal, r) && DirectPathHolds(c, s, g, r.stats, length)) {
        r.status = PlanStatus::kSolved;
        r.waypoints = {s, g};
        r.length_m = length;
    } else if (r.reason.empty()) {
        r.reason = "start and goal are not in plain sight of each other";
    }
    r.stats.seconds = watch.Elapsed();
    return r;
}

namespace {

// Dijkstra over two nodes per milestone (one per direction of travel through it), plus the
// start and the goal. An edge is taken only without reversing at its milestone.
class DirectedSearch {
  public:
    DirectedSearch(const Roadmap& map, const std::vector<std::vector<int>>& adjacency)
        : map_(map),
          adjacency_(adjacency),
          n_(static_cast<int>(map.milestones.size())),
          dist_(static_cast<size_t>(2 * n_ + 2), std::numeric_limits<double>::infinity()),
          prev_(static_cast<size_t>(2 * n_ + 2), -1),
          goal_len_(static_cast<size_t>(2 * n_), -1) {
        dist_[static_cast<size_t>(start_node())] = 0;
    }
    int start_node() const { return 2 * n_; }
    int goal_node() const { return 2 * n_ + 1; }
    static int Node(int m, int sign) { return 2 * m + (sign > 0 ? 0 : 1); }
    void Relax(int from, int to, double len) {
        const double d = dist_[static_cast<size_t>(from)] + len;
        if (d < dist_[static_cast<size_t>(to)]) {
            dist_[static_cast<size_t>(to)] = d;
            prev_[static_cast<size_t>(to)] = from;
            open_.push({d, to});
        }
    }
    void LinkToGoal(int node, double len) { goal_len_[static_cast<size_t>(node)] = len; }
    double GoalDistance() const { return dist_[static_cast<size_t>(goal_node())]; }

    // Expands nodes until the goal's distance is final; counts the expansions.
    void Run(long& expanded) {
        while (!open_.empty()) {
            const auto [d, u] = open_.top();
            open_.pop();
            if (d > dist_[static_cast<size_t>(u)]) continue;
            if (u == goal_node()) break;
            ++expanded;
            if (u >= 2 * n_) continue;
            if (goal_len_[static_cast<size_t>(u)] >= 0)
                Relax(u, goal_node(), goal_len_[static_cast<size_t>(u)]);
            Expand(u);
        }
    }

    // The nodes from the start to the goal.
    std::vector<int> Chain() const {
        std::vector<int> chain;
        for (int u = goal_node(); u != -1; u = prev_[static_cast<size_t>(u)]) chain.push_back(u);
        std::reverse(chain.begin(), chain.end());
        return chain;
    }

  private:
    void Expand(int u) {
        const int m = u / 2, sign = (u % 2 == 0) ? 1 : -1;
        const Milestone& mu = map_.milestones[static_cast<size_t>(m)];
        const Eigen::Vector2d leave = sign * Line(mu.heading_rad);
        for (int e : adjacency_[static_cast<size_t>(m)]) {
            const RoadmapEdge& edge = map_.edges[static_cast<size_t>(e)];
            const int v = edge.a == m ? edge.b : edge.a;
            const Milestone& mv = map_.milestones[static_cast<size_t>(v)];
            if (leave.dot(mv.position - mu.position) <= 0) continue;  // would reverse at m
            const Eigen::Vector2d arrive =
                DirectionTowards(Line(mv.heading_rad), mu.position, mv.position);
            Relax(u, Node(v, arrive.dot(Line(mv.heading_rad)) > 0 ? 1 : -1), edge.length_m);
        }
    }

    using Item = std::pair<double, int>;
    const Roadmap& map_;
    const std::vector<std::vector<int>>& adjacency_;
    const int n_;
    std::vector<double> dist_;
    std::vector<int> prev_;
    std::vector<double> goal_len_;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open_;
};

}  // namespace

QueryResult QueryRoadmap(const PlanningContext& c, const Roadmap& map,
                         const std::vector<std::vector<int>>& adjacency,
                         const scene::FloorPose& start, const scene::FloorPose& goal) {
    const core::Stopwatch watch;
    QueryResult r;
    const Eigen::Vector2d ps(start.x, start.y), pg(goal.x, goal.y);
    const Eigen::Vector2d ds = Line(start.heading_rad), dg = Line(goal.heading_rad);
    if (!EndsFree(c, start, goal, r)) return r;
    const std::vector<Link> from_start = Connect(c, map, ps, ds, false, r.stats);
    const std::vector<Link> to_goal = Connect(c, map, pg, dg, true, r.stats);
    r.stats.start_connections = static_cast<long>(from_start.size());
    r.stats.goal_connections = static_cast<long>(to_goal.size());
    DirectedSearch search(map, adjacency);
    for (const Link& l : from_start)
        search.Relax(search.start_node(), DirectedSearch::Node(l.milestone, l.sign), l.length);
    if (double length = 0; DirectPathHolds(c, {ps, ds}, {pg, dg}, r.stats, length))
        search.Relax(search.start_node(), search.goal_node(), length);
    for (const Link& l : to_goal)
        search.LinkToGoal(DirectedSearch::Node(l.milestone, l.sign), l.length);
    search.Run(r.stats.expanded);
    r.stats.seconds = watch.Elapsed();
    if (!std::isfinite(search.GoalDistance())) {
        r.status = PlanStatus::kNoConnection;
        r.reason = from_start.empty() ? "the start connects to no milestone"
                   : to_goal.empty()  ? "the goal connects to no milestone"
                                      : "start and goal are not connected in the roadmap";
        return r;
    }
    for (int u : search.Chain()) {
        if (u == search.start_node()) {
            r.waypoints.push_back({ps, ds});
        } else if (u == search.goal_node()) {
            r.waypoints.push_back({pg, dg});
        } else {
            const Milestone& ms = map.milestones[static_cast<size_t>(u / 2)];
            r.waypoints.push_back(
                {ms.position, ((u % 2 == 0) ? 1.0 : -1.0) * Line(ms.heading_rad)});
        }
    }
    r.length_m = search.GoalDistance();
    r.status = PlanStatus::kSolved;
    r.stats.seconds = watch.Elapsed();
    return r;
}

}  // namespace mocapnav::planner
