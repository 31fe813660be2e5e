#include "planner/roadmap.h"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <utility>

#include <fmt/format.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/planners/prm/PRM.h>

#include "core/atomic_file.h"
#include "core/budget.h"
#include "core/byte_reader.h"
#include "core/error.h"
#include "core/rng.h"
#include "core/stage.h"
#include "planner/planning_context.h"

namespace mocapnav::planner {
namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace {

constexpr char kMagic[8] = {'M', 'N', 'A', 'V', 'R', 'M', 'A', 'P'};

struct UnionFind {
    std::vector<int> parent;
    explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
    int Find(int x) {
        while (parent[static_cast<size_t>(x)] != x)
            x = parent[static_cast<size_t>(x)] =
                parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
        return x;
    }
    void Unite(int a, int b) { parent[static_cast<size_t>(Find(a))] = Find(b); }
};

std::uint64_t Mix(std::uint64_t h, double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, 8);
    return core::HashCombine(h, bits);
}

// OMPL's linear k-nearest search with each distance computed once. NearestNeighborsLinear
// sorts with a comparator that computes two distances a comparison, several a milestone.
// The same sort on the distances computed first
// makes the same comparisons with the same outcomes, so the neighbours, and their order,
// are exactly OMPL's.
template <typename T>
class OnceDistancedNeighbors : public ompl::NearestNeighborsLinear<T> {
  public:
    void nearestK(const T& query, std::size_t k, std::vector<T>& nbh) const override {
        using Entry = std::pair<double, T>;
        std::vector<Entry> e;
        e.reserve(this->data_.size());
        // distFun_(element, query): the argument order of OMPL's comparator.
        for (const T& d : this->data_) e.emplace_back(this->distFun_(d, query), d);
        const auto nearer = [](const Entry& a, const Entry& b) { return a.first < b.first; };
        if (e.size() > k) {
            std::partial_sort(e.begin(), e.begin() + static_cast<long>(k), e.end(), nearer);
            e.resize(k);
        } else {
            std::sort(e.begin(), e.end(), nearer);
        }
        nbh.clear();
        for (const Entry& x : e) nbh.push_back(x.second);
    }
};

// OMPL's PRM with linear nearest neighbours. GNAT, the default, picks pivots with OMPL's
// process-wide RNG, which would make the roadmap depend on what else ran in the process; and
// PRM::setNearestNeighbors() leaves the new structure without a distance function (OMPL
// 1.5), which only a subclass can set.
class DeterministicPrm : public og::PRM {
  public:
    using og::PRM::PRM;
    void UseLinearNearestNeighbors() {
        setNearestNeighbors<OnceDistancedNeighbors>();
        nn_->setDistanceFunction(
            [this](const Vertex a, const Vertex b) { return distanceFunction(a, b); });
    }
};

template <typename T>
void Put(std::string& out, const T& v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

}  // namespace

std::vector<std::vector<int>> Roadmap::Adjacency() const {
    std::vector<std::vector<int>> adj(milestones.size());
    for (size_t e = 0; e < edges.size(); ++e) {
        adj[static_cast<size_t>(edges[e].a)].push_back(static_cast<int>(e));
        adj[static_cast<size_t>(edges[e].b)].push_back(static_cast<int>(e));
    }
    return adj;
}

long Roadmap::Components() const {
    UnionFind uf(milestones.size());
    for (const RoadmapEdge& e : edges) uf.Unite(e.a, e.b);
    long n = 0;
    for (size_t i = 0; i < milestones.size(); ++i)
        n += uf.Find(static_cast<int>(i)) == static_cast<int>(i) ? 1 : 0;
    return n;
}

std::uint64_t RoadmapFingerprint(const PlanningContext& c) {
    std::uint64_t h = core::HashString("roadmap-v1");
    h = Mix(
        Mix(Mix(Mix(h, c.scene().floor_min.x()), c.scene().floor_min.y()), c.scene().floor_max.x()),
        c.scene().floor_max.y());
    for (const scene::Obstacle& o : c.scene().obstacles) {
        for (const Eigen::Vector3d& v : o.mesh.vertices) h = Mix(Mix(Mix(h, v.x()), v.y()), v.z());
    }
    for (const BoxParams& b : c.params().boxes) {
        for (double v : {b.neutral_m, b.below_m, b.above_m, b.half_depth_m, b.half_width_m,
                         b.lowest_m, b.highest_m, b.bend_lowest_m, b.crawl_m})
            h = Mix(h, v);
    }
    for (const LinkParams& l : c.params().links)
        h = Mix(Mix(Mix(h, l.compress_from_below_m), l.compress_from_above_m), l.stretch_m);
    const PlannerSettings& s = c.settings();
    for (double v : {static_cast<double>(s.kind), static_cast<double>(s.milestones),
                     static_cast<double>(s.neighbours), s.resolution_m, s.limits.handle_ratio,
                     s.limits.max_tangent_angle_rad, s.limits.min_turn_radius_m, s.walk_speed_mps,
                     c.params().max_rise_mps, c.params().max_sink_mps}) {
        h = Mix(h, v);
    }
    return core::HashCombine(h, s.seed);
}

Roadmap LearnRoadmap(PlanningContext& context) {
    const core::Stopwatch watch;
    const PlannerSettings& s = context.settings();
    const long tests_before = context.world().tests();
    auto prm = std::make_shared<DeterministicPrm>(context.si(), false);
    prm->UseLinearNearestNeighbors();
    prm->setMaxNearestNeighbors(static_cast<unsigned>(s.neighbours));
    prm->setProblemDefinition(std::make_shared<ob::ProblemDefinition>(context.si()));
    prm->setup();
    // Grow to a milestone count (not a time); give up if the free space is almost empty.
    const long attempt_cap = 500L * s.milestones;
    prm->growRoadmap(ob::PlannerTerminationCondition([&] {
        return prm->milestoneCount() >= static_cast<unsigned long>(s.milestones) ||
               context.sampler_stats().attempts.load() >= attempt_cap || core::StopRequested();
    }));

    Roadmap map;
    const og::PRM::Graph& g = prm->getRoadmap();
    const auto n = static_cast<size_t>(boost::num_vertices(g));
    map.milestones.resize(n);
    for (size_t v = 0; v < n; ++v) {
        const ob::State* st = boost::get(og::PRM::vertex_state_t(), g, v);
        map.milestones[v] = {BoxModelStateSpace::Position(st), BoxModelStateSpace::Heading(st),
                             BoxModelStateSpace::Heights(st)};
    }
    for (auto [it, end] = boost::edges(g); it != end; ++it) {
        const auto a = static_cast<int>(boost::source(*it, g)),
                   b = static_cast<int>(boost::target(*it, g));
        const Milestone& ma = map.milestones[static_cast<size_t>(a)];
        const Milestone& mb = map.milestones[static_cast<size_t>(b)];
        const double len =
            LocalPath(ma.position, ma.heading_rad, mb.position, mb.heading_rad, s.limits).Length();
        map.edges.push_back({std::min(a, b), std::max(a, b), len});
    }
    map.fingerprint = RoadmapFingerprint(context);
    LearningStats& st = map.stats;
    st.seconds = watch.Elapsed();
    st.milestones = static_cast<long>(map.milestones.size());
    st.edges = static_cast<long>(map.edges.size());
    st.components = map.Components();
    st.sampler_attempts = context.sampler_stats().attempts.load();
    st.repaired_samples = context.sampler_stats().repaired.load();
    st.rejected_samples = context.sampler_stats().rejected.load();
    st.curve_checks = context.curves().stats().curves.load();
    st.curve_samples = context.curves().stats().samples.load();
    st.collision_tests = context.world().tests() - tests_before;
    return map;
}

void Roadmap::Save(const std::filesystem::path& path) const {
    std::string out(kMagic, sizeof(kMagic));
    Put(out, kFileVersion);
    Put(out, fingerprint);
    Put(out, static_cast<std::uint64_t>(milestones.size()));
    Put(out, static_cast<std::uint64_t>(edges.size()));
    Put(out, stats);
    for (const Milestone& m : milestones) {
        Put(out, m.position.x());
        Put(out, m.position.y());
        Put(out, m.heading_rad);
        for (double h : m.heights) Put(out, h);
    }
    for (const RoadmapEdge& e : edges) {
        Put(out, static_cast<std::int32_t>(e.a));
        Put(out, static_cast<std::int32_t>(e.b));
        Put(out, e.length_m);
    }
    Put(out, core::HashString(out));
    core::WriteFileAtomic(path, out);
}

Roadmap Roadmap::Load(const std::filesystem::path& path) {
    const std::string bytes = core::ReadFile(path);
    core::ByteReader r(bytes, path.string());
    r.ExpectHeader(kMagic, kFileVersion, "mocapnav roadmap");
    Roadmap map;
    map.fingerprint = r.Get<decltype(map.fingerprint)>("fingerprint");
    const size_t counts_at = r.pos();
    const auto n = r.Get<std::uint64_t>("milestone count");
    const auto m = r.Get<std::uint64_t>("edge count");
    map.stats = r.Get<decltype(map.stats)>("learning statistics");
    constexpr std::uint64_t kMilestoneBytes = 8 * (3 + kNumBoxes), kEdgeBytes = 16;
    r.ExpectRoom(n, kMilestoneBytes, 8, counts_at, "milestone count");
    r.ExpectRoom(m, kEdgeBytes, 8 + n * kMilestoneBytes, counts_at + 8, "edge count");
    if (r.Left() != n * kMilestoneBytes + m * kEdgeBytes + 8)
        r.Fail(counts_at, fmt::format("{} milestones and {} edges leave {} bytes unread", n, m,
                                      r.Left() - n * kMilestoneBytes - m * kEdgeBytes - 8));
    r.ExpectChecksum(core::HashString);
    map.milestones.resize(n);
    for (Milestone& ms : map.milestones) {
        const size_t at = r.pos();
        const double x = r.Get<double>("milestone"), y = r.Get<double>("milestone");
        ms.position = {x, y};
        ms.heading_rad = r.Get<double>("milestone");
        for (double& h : ms.heights) h = r.Get<double>("milestone");
        if (!ms.position.allFinite() || !std::isfinite(ms.heading_rad))
            r.Fail(at, "a milestone's position or heading is NaN or infinite");
    }
    map.edges.resize(m);
    for (RoadmapEdge& e : map.edges) {
        const size_t at = r.pos();
        const auto a = r.Get<std::int32_t>("edge"), b = r.Get<std::int32_t>("edge");
        e.length_m = r.Get<double>("edge");
        if (a < 0 || b < 0 || static_cast<std::uint64_t>(a) >= n ||
            static_cast<std::uint64_t>(b) >= n)
            r.Fail(at, fmt::format("edge {}-{}: the roadmap has milestones 0 to {}", a, b,
                                   static_cast<std::int64_t>(n) - 1));
        if (!(e.length_m >= 0) || !std::isfinite(e.length_m))
            r.Fail(at + 8, fmt::format("edge length {}: expected a finite length", e.length_m));
        e.a = a;
        e.b = b;
    }
    return map;
}

}  // namespace mocapnav::planner
