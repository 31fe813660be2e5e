#include "crowd/crowd_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/error.h"
#include "core/stage.h"
#include "crowd/space_time_table.h"
#include "planner/bezier.h"
#include "planner/planning_context.h"
#include "planner/roadmap_query.h"
#include "scene/floor_grid.h"

namespace mocapnav::crowd {

std::string_view AgentStatusName(AgentStatus status) {
    switch (status) {
        case AgentStatus::kSolved:
            return "solved";
        case AgentStatus::kStartBlocked:
            return "start_blocked";
        case AgentStatus::kGoalBlocked:
            return "goal_blocked";
        case AgentStatus::kNoRoute:
            return "no_route";
        case AgentStatus::kDeadlock:
            return "deadlock";
    }
    return "?";
}

namespace {
int Solved(const std::vector<AgentPlan>& plans) {
    return static_cast<int>(
        std::count_if(plans.begin(), plans.end(), [](const AgentPlan& a) { return a.solved(); }));
}
}  // namespace

int CrowdPlan::solved() const { return Solved(agents); }

std::vector<scene::CharacterSpec> CharactersOf(const scene::Scene& scene) {
    if (!scene.characters.empty()) return scene.characters;
    scene::CharacterSpec one;
    one.name = "character";
    one.start = scene.start;
    one.goal = scene.goal;
    return {one};
}

namespace {

using Points = std::vector<Eigen::Vector2d>;

// A character standing still, as the planner sees it: a box around it that the footprint of
// one walking by keeps the spacing from, too tall to jump and reaching the floor.
constexpr double kStandingHeightM = 2.5;
// Its half side: 7 cm more than the spacing (what the space-time check adds, against one
// standing still, for motion between its steps: half a step of 0.1 s at 1.2 m/s), less the
// footprint's half width.
double StandingHalf(double spacing_m) { return spacing_m + 0.07 - scene::kCharacterFootprintM; }
scene::Obstacle StandingBox(const Eigen::Vector2d& p, double spacing_m) {
    scene::Obstacle o;
    const double side = 2 * StandingHalf(spacing_m);
    o.center = {p.x(), p.y(), 0.5 * kStandingHeightM};
    o.size = {side, side, kStandingHeightM};
    o.mesh = scene::BoxMesh(o.center, o.size, 0);
    o.where.file = "(a character standing still)";
    return o;
}

// Every roadmap edge's local path as points about 0.2 m apart, in a floor grid, to find the
// edges that pass near a point.
class EdgeIndex {
  public:
    EdgeIndex(const planner::Roadmap& map, const planner::LocalPathLimits& limits, double cell_m)
        : grid_(cell_m) {
        const auto line = [](double h) { return Eigen::Vector2d(std::cos(h), std::sin(h)); };
        for (size_t e = 0; e < map.edges.size(); ++e) {
            const planner::RoadmapEdge& edge = map.edges[e];
            const planner::Milestone& a = map.milestones[static_cast<size_t>(edge.a)];
            const planner::Milestone& b = map.milestones[static_cast<size_t>(edge.b)];
            const planner::BezierCurve curve = planner::DirectedCurve(
                a.position, planner::DirectionTowards(line(a.heading_rad), a.position, b.position),
                b.position, planner::DirectionTowards(line(b.heading_rad), a.position, b.position),
                limits);
            const int n = std::max(2, static_cast<int>(std::ceil(edge.length_m / 0.2)) + 1);
            for (int i = 0; i < n; ++i) {
                const Eigen::Vector2d p = curve.Point(i / double(n - 1));
                grid_.Insert(static_cast<int>(points_.size()), p, p);
                points_.push_back({static_cast<int>(e), p});
            }
        }
    }
    // Marks every edge that passes within `reach` of `q`.
    void MarkNear(const Eigen::Vector2d& q, double reach, std::vector<char>& marked) const {
        std::vector<int> near;
        grid_.Query(q.array() - reach, q.array() + reach, near);
        for (int id : near) {
            const auto& [e, p] = points_[static_cast<size_t>(id)];
            if ((p - q).squaredNorm() < reach * reach) marked[static_cast<size_t>(e)] = 1;
        }
    }

  private:
    scene::FloorGrid grid_;
    std::vector<std::pair<int, Eigen::Vector2d>> points_;  // edge, point
};

// The samples of a path walked at `speed` instead: positions and headings between the old
// samples, heights and hints of the nearest.
std::vector<planner::PathSample> AtSpeed(const std::vector<planner::PathSample>& in, double speed,
                                         double fps) {
    const double length = in.back().s_m, step = speed / fps;
    const int frames = std::max(2, static_cast<int>(std::ceil(length / step)) + 1);
    std::vector<planner::PathSample> out;
    size_t i = 1;
    for (int f = 0; f < frames; ++f) {
        const double s = std::min(length, f * step);
        while (i + 1 < in.size() && in[i].s_m < s) ++i;
        const planner::PathSample &a = in[i - 1], &b = in[i];
        const double w = b.s_m > a.s_m ? std::clamp((s - a.s_m) / (b.s_m - a.s_m), 0.0, 1.0) : 1.0;
        planner::PathSample p = w < 0.5 ? a : b;
        p.s_m = s;
        p.t_s = s / speed;
        p.position = (1 - w) * a.position + w * b.position;
        p.heading_rad = a.heading_rad + w * std::remainder(b.heading_rad - a.heading_rad, 2 * M_PI);
        out.push_back(p);
    }
    return out;
}

// The path of `samples` leaving at `depart_s` at `speed_mps`.
TimedPath TimedPathOf(const std::vector<planner::PathSample>& samples, double depart_s,
                      double speed_mps, bool leaves) {
    TimedPath t;
    t.depart_s = depart_s;
    t.speed_mps = speed_mps;
    t.leaves = leaves;
    for (const planner::PathSample& s : samples) {
        if (!t.s_m.empty() && s.s_m <= t.s_m.back()) continue;
        t.points.push_back(s.position);
        t.s_m.push_back(s.s_m);
    }
    return t;
}

// Plans the characters in one order.
class OrderPlanner {
  public:
    OrderPlanner(const planner::Planner& planner, const scene::Scene& scene,
                 const std::vector<scene::CharacterSpec>& agents, const CrowdSettings& settings)
        : planner_(planner),
          scene_(scene),
          agents_(agents),
          settings_(settings),
          edges_(planner.roadmap(), planner.context().settings().limits, Reach(settings)) {}

    // Plans the characters in `order`; `moves` says, per character, whether another order
    // should plan it earlier (-1: it met characters planned before it, or their goals wall it
    // in), later (+1: characters still at their starts wall it in) or where it is (0).
    std::vector<AgentPlan> Plan(const std::vector<int>& order, std::vector<int>& moves) const {
        std::vector<AgentPlan> plans(agents_.size());
        moves.assign(agents_.size(), 0);
        SpaceTimeTable table(settings_.spacing_m, settings_.time_step_s);
        for (size_t rank = 0; rank < order.size(); ++rank) {
            const auto i = static_cast<size_t>(order[rank]);
            AgentPlan& a = plans[i];
            a.name = agents_[i].name;
            a.priority = static_cast<int>(rank);
            const scene::CharacterSpec& c = agents_[i];
            a.straight_m =
                (Eigen::Vector2d(c.goal.x, c.goal.y) - Eigen::Vector2d(c.start.x, c.start.y))
                    .norm();
            moves[i] = PlanAgent(c, Standing(order, rank, plans), table, a);
            table.Reserve(a.solved() ? TimedPathOf(a.plan.samples, a.depart_s, a.speed_mps,
                                                   scene_.arrivals_leave)
                                     : StandingAt({c.start.x, c.start.y}));
        }
        return plans;
    }

  private:
    struct Still {
        Points waiting, arrived;  // at their starts (planned after it), at their ends (before)
        // At their ends, but not before it could pass there; or at their starts, but gone by then.
        Points later;
        Points All() const {
            Points all = waiting;
            all.insert(all.end(), arrived.begin(), arrived.end());
            return all;
        }
    };
    // How long a character planned later stands at its start once it may go: one waiting longer
    // than that where this one passes finds no plan, and the next order plans it earlier.
    static constexpr double kLeaving = 3.0;
    // Where the others stand still while character order[rank] walks: those after it at their
    // starts; those before it at their goals (or starts, unsolved), unless it can pass there
    // before they arrive (the space-time check then sees whether it does). Those that stand at
    // its own start or goal are left to the space-time check.
    Still Standing(const std::vector<int>& order, size_t rank,
                   const std::vector<AgentPlan>& plans) const {
        const scene::CharacterSpec& me = agents_[static_cast<size_t>(order[rank])];
        const Eigen::Vector2d s(me.start.x, me.start.y), g(me.goal.x, me.goal.y);
        // Nearer than this, a standing character's box (a square, its corner reaching out) may
        // cover its start or goal.
        const double keep = StandingHalf(settings_.spacing_m) * std::sqrt(2.0) + 0.3;
        const double fastest = me.speed_mps.value_or(planner_.context().settings().walk_speed_mps);
        Still out;
        for (size_t r = 0; r < order.size(); ++r) {
            if (r == rank) continue;
            const auto j = static_cast<size_t>(order[r]);
            const bool arrived = r < rank && plans[j].solved();
            if (arrived && scene_.arrivals_leave) continue;
            const scene::FloorPose& at = arrived ? agents_[j].goal : agents_[j].start;
            const Eigen::Vector2d p(at.x, at.y);
            if ((p - s).norm() < keep || (p - g).norm() < keep) continue;
            // The earliest it could be there, against when the other arrives or has left.
            const double reach_s = me.start_time_s + (p - s).norm() / fastest;
            const bool later = arrived ? reach_s < plans[j].arrive_s
                                       : r > rank && reach_s > agents_[j].start_time_s + kLeaving;
            (later ? out.later : r > rank ? out.waiting : out.arrived).push_back(p);
        }
        return out;
    }

    // How near a standing character a roadmap edge is blocked: the spacing and the footprint's
    // half diagonal, and what an edge's points 0.2 m apart can miss between them.
    static double Reach(const CrowdSettings& s) { return s.spacing_m + 0.25; }

    // The roadmap's edges but those that pass by a standing character.
    std::vector<std::vector<int>> AdjacencyAvoiding(const Points& standing) const {
        std::vector<char> blocked(planner_.roadmap().edges.size(), 0);
        for (const Eigen::Vector2d& p : standing) edges_.MarkNear(p, Reach(settings_), blocked);
        std::vector<std::vector<int>> adjacency = planner_.adjacency();
        for (std::vector<int>& edges : adjacency)
            edges.erase(std::remove_if(edges.begin(), edges.end(),
                                       [&](int e) { return blocked[static_cast<size_t>(e)] != 0; }),
                        edges.end());
        return adjacency;
    }

    // Queries the roadmap around the characters standing still, then schedules the path. Where
    // it would meet a character planned before it, the query is made again around the place
    // that one was (a detour rather than a wait), up to kDetours times: the earliest arrival
    // of these is kept.
    int PlanAgent(const scene::CharacterSpec& c, const Still& still, const SpaceTimeTable& table,
                  AgentPlan& a) const {
        static constexpr int kDetours = 3;
        planner::PlannerSettings ps = planner_.context().settings();
        const double speed = c.speed_mps.value_or(ps.walk_speed_mps);
        ps.walk_speed_mps = speed;
        // Among characters standing close, most of the nearest milestones are behind one.
        ps.query_neighbours = std::max(ps.query_neighbours, settings_.query_neighbours);
        Points standing = still.All();
        // The detours, then a last route around every character that will have arrived: waiting
        // at its start until they all have, it goes clear of them all.
        for (int round = 0; round <= kDetours + 1; ++round) {
            if (round == kDetours + 1) {
                if (a.solved()) break;
                standing = still.All();
                standing.insert(standing.end(), still.later.begin(), still.later.end());
            }
            AgentPlan tried = a;
            tried.plan = Query(c, standing, ps);
            if (!tried.plan.solved()) {
                if (round > 0) continue;
                Refuse(c, tried.plan, a);
                if (a.status != AgentStatus::kDeadlock) return 0;
                return Query(c, still.arrived, ps).solved() ? +1 : -1;
            }
            // Leaving at once at its own speed, first; then whatever Schedule finds clear.
            TimedPath path =
                TimedPathOf(tried.plan.samples, c.start_time_s, speed, scene_.arrivals_leave);
            const std::optional<Eigen::Vector2d> met = table.FirstConflict(path);
            if (Schedule(c, speed, table, path, tried) &&
                (!a.solved() || tried.arrive_s < a.arrive_s)) {
                a = std::move(tried);
                a.status = AgentStatus::kSolved;
            }
            if (!met) break;  // leaving at once at its own speed: nothing arrives earlier
            if (round < kDetours) standing.push_back(*met);
        }
        if (!a.solved()) {
            a.status = AgentStatus::kDeadlock;
            a.reason = fmt::format(
                "no departure up to {:.1f} s, at {:.2f} m/s or slower, on any of {} routes keeps "
                "{:g} m from the characters planned before it",
                table.last_arrival_s() + settings_.wait_step_s, speed, kDetours + 1,
                settings_.spacing_m);
            return -1;
        }
        if (a.speed_mps != speed) a.plan.samples = AtSpeed(a.plan.samples, a.speed_mps, ps.fps);
        return 0;
    }

    planner::PlanResult Query(const scene::CharacterSpec& c, const Points& standing,
                              const planner::PlannerSettings& ps) const {
        scene::Scene among = scene_;
        among.start = c.start;
        among.goal = c.goal;
        for (const Eigen::Vector2d& p : standing)
            among.obstacles.push_back(StandingBox(p, settings_.spacing_m));
        const planner::PlanningContext context(among, planner_.context().params(), ps);
        const planner::QueryResult q = planner::QueryRoadmap(
            context, planner_.roadmap(), AdjacencyAvoiding(standing), c.start, c.goal);
        planner::PlanResult r;
        planner::FinishQuery(context, q, r);
        r.query = q.stats;
        return r;
    }

    // Why the query failed: the obstacles alone, or the characters standing in the way.
    void Refuse(const scene::CharacterSpec& c, const planner::PlanResult& among,
                AgentPlan& a) const {
        const planner::QueryResult alone = planner::QueryRoadmap(
            planner_.context(), planner_.roadmap(), planner_.adjacency(), c.start, c.goal);
        using planner::PlanStatus;
        a.plan = among;
        a.status = alone.status == PlanStatus::kSolved         ? AgentStatus::kDeadlock
                   : alone.status == PlanStatus::kStartBlocked ? AgentStatus::kStartBlocked
                   : alone.status == PlanStatus::kGoalBlocked  ? AgentStatus::kGoalBlocked
                                                               : AgentStatus::kNoRoute;
        a.reason = a.status == AgentStatus::kDeadlock
                       ? "characters standing still block every route: " + among.reason
                       : alone.reason;
    }

    // The earliest arrival among the departures and speeds tried whose timed path is clear.
    bool Schedule(const scene::CharacterSpec& c, double speed, const SpaceTimeTable& table,
                  TimedPath& path, AgentPlan& a) const {
        struct Try {
            double arrive, depart, speed;
        };
        std::vector<Try> tries;
        std::vector<double> speeds;
        for (double f : settings_.speed_factors) {
            const double v = std::max(settings_.min_speed_mps, f * speed);
            if (std::find(speeds.begin(), speeds.end(), v) == speeds.end()) speeds.push_back(v);
        }
        const double last =
            std::max(c.start_time_s, table.last_arrival_s()) + settings_.wait_step_s;
        for (int k = 0;; ++k) {
            const double d = c.start_time_s + k * settings_.wait_step_s;
            if (d > last) break;
            for (double v : speeds) tries.push_back({d + path.length_m() / v, d, v});
        }
        std::stable_sort(tries.begin(), tries.end(),
                         [](const Try& x, const Try& y) { return x.arrive < y.arrive; });
        for (const Try& t : tries) {
            path.depart_s = t.depart;
            path.speed_mps = t.speed;
            if (!table.Clear(path)) continue;
            a.depart_s = t.depart;
            a.speed_mps = t.speed;
            a.arrive_s = t.arrive;
            return true;
        }
        return false;
    }

    const planner::Planner& planner_;
    const scene::Scene& scene_;
    const std::vector<scene::CharacterSpec>& agents_;
    const CrowdSettings& settings_;
    const EdgeIndex edges_;
};

// The smallest distance between two solved characters' centres, every time step.
double MinCentreDistance(const std::vector<AgentPlan>& plans, const CrowdSettings& s, bool leave) {
    SpaceTimeTable table(s.spacing_m, s.time_step_s);
    double best = std::numeric_limits<double>::infinity();
    for (const AgentPlan& a : plans) {
        if (!a.solved()) continue;
        const TimedPath t = TimedPathOf(a.plan.samples, a.depart_s, a.speed_mps, leave);
        best = std::min(best, table.Closest(t));
        table.Reserve(t);
    }
    return best;
}

}  // namespace

CrowdPlan PlanCrowd(const planner::Planner& planner, const scene::Scene& scene,
                    const CrowdSettings& settings) {
    MOCAPNAV_CHECK(planner.has_roadmap(), "PlanCrowd needs the roadmap learned");
    const core::Stopwatch watch;
    const std::vector<scene::CharacterSpec> agents = CharactersOf(scene);
    const OrderPlanner planner_of(planner, scene, agents, settings);
    std::vector<int> order(agents.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    // Those starting nearest the floor's middle first: the front row of a group leaves first,
    // and (walking to the far side) parks behind those who follow it.
    const Eigen::Vector2d middle = 0.5 * (scene.floor_min + scene.floor_max);
    const auto inward = [&](int i) {
        const scene::CharacterSpec& c = agents[static_cast<size_t>(i)];
        return (Eigen::Vector2d(c.start.x, c.start.y) - middle).norm();
    };
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return inward(a) < inward(b); });
    CrowdPlan best;
    std::vector<int> moves;
    best.agents = planner_of.Plan(order, moves);
    for (int attempt = 0; attempt < settings.reorders; ++attempt) {
        // Those to go earlier first, then those that stay, then those to go later, each in
        // the order they had.
        std::vector<int> next;
        for (int move : {-1, 0, +1})
            for (int i : order)
                if (moves[static_cast<size_t>(i)] == move) next.push_back(i);
        if (next == order) break;
        order = std::move(next);
        std::vector<AgentPlan> again = planner_of.Plan(order, moves);
        ++best.orders_tried;
        if (Solved(again) > Solved(best.agents)) best.agents = std::move(again);
    }
    best.min_centre_distance_m = MinCentreDistance(best.agents, settings, scene.arrivals_leave);
    best.seconds = watch.Elapsed();
    return best;
}

}  // namespace mocapnav::crowd
