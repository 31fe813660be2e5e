#include "scenegen/steerbench_import.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include <fmt/format.h>
#include <tinyxml2.h>

#include "core/error.h"
#include "core/rng.h"

namespace mocapnav::scenegen {
namespace {

using tinyxml2::XMLElement;

constexpr double kDegreesPerRadian = 180 / 3.14159265358979323846;

// Reads one test case, failing with the file and line.
class CaseReader {
  public:
    CaseReader(const std::filesystem::path& file, const SteerBenchImport& o)
        : file_(file.string()), o_(o), rng_(o.seed, "steerbench-" + file.stem().string()) {}

    [[noreturn]] void Fail(const XMLElement* at, const std::string& why) const {
        throw core::InputError({file_, at ? at->GetLineNum() : 0}, why);
    }

    const XMLElement& Child(const XMLElement& e, const char* name) const {
        const XMLElement* c = e.FirstChildElement(name);
        if (!c) Fail(&e, fmt::format("<{}> needs a <{}>", e.Name(), name));
        return *c;
    }
    double Number(const XMLElement& e, const char* name) const {
        const XMLElement& c = Child(e, name);
        double v = 0;
        if (c.QueryDoubleText(&v) != tinyxml2::XML_SUCCESS || !std::isfinite(v))
            Fail(&c, fmt::format("<{}>: expected a number", name));
        return v;
    }
    // Only the elements this reader knows may appear.
    void Expect(const XMLElement& e, const std::set<std::string>& known) const {
        for (const XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement())
            if (!known.count(c->Name()))
                Fail(c, fmt::format("<{}> in <{}>: unknown element", c->Name(), e.Name()));
    }
    // A point on the floor: SteerSuite's x and z.
    Eigen::Vector2d Floor(const XMLElement& v) const {
        return o_.scale * Eigen::Vector2d(Number(v, "x"), -Number(v, "z"));
    }
    bool IsRandom(const XMLElement& e) const {
        const XMLElement* r = e.FirstChildElement("random");
        return r && std::string(r->GetText() ? r->GetText() : "") == "true";
    }
    struct Bounds {
        Eigen::Vector2d lo, hi;
        double bottom = 0, top = 0;
    };
    Bounds BoundsOf(const XMLElement& e) const {
        Expect(e, {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"});
        const double s = o_.scale;
        Bounds b{{s * Number(e, "xmin"), -s * Number(e, "zmax")},
                 {s * Number(e, "xmax"), -s * Number(e, "zmin")},
                 s * Number(e, "ymin"),
                 s * Number(e, "ymax")};
        if (!(b.lo.array() < b.hi.array()).all()) Fail(&e, "every min must be below its max");
        return b;
    }

    void Read(const XMLElement& root, SceneSpec& s) {
        if (std::string(root.Name()) != "SteerBenchTestCase")
            Fail(&root, fmt::format("<{}>: expected <SteerBenchTestCase>", root.Name()));
        Expect(root, {"header", "suggestedCameraView", "obstacle", "agent", "agentRegion"});
        if (const XMLElement* h = root.FirstChildElement("header")) Header(*h, s);
        for (const XMLElement* e = root.FirstChildElement("obstacle"); e;
             e = e->NextSiblingElement("obstacle"))
            Obstacle(*e, s);
        for (const XMLElement* e = root.FirstChildElement(); e; e = e->NextSiblingElement()) {
            const std::string name = e->Name();
            if (name == "agent") Agent(*e, s);
            if (name == "agentRegion") Region(*e, s);
        }
        if (s.agents.empty()) Fail(&root, "the test case has no agent");
    }

  private:
    void Header(const XMLElement& h, SceneSpec& s) {
        Expect(h, {"version", "name", "worldBounds"});
        if (const XMLElement* n = h.FirstChildElement("name"); n && n->GetText())
            s.name = n->GetText();
        if (const XMLElement* w = h.FirstChildElement("worldBounds")) world_ = BoundsOf(*w);
    }

    void Obstacle(const XMLElement& e, SceneSpec& s) const {
        const Bounds b = BoundsOf(e);
        const Eigen::Vector2d c = 0.5 * (b.lo + b.hi), size = b.hi - b.lo;
        if (b.top <= b.bottom) Fail(&e, "the obstacle needs ymax above ymin");
        s.obstacles.push_back(
            {{c.x(), c.y(), 0.5 * (b.bottom + b.top)}, {size.x(), size.y(), b.top - b.bottom}, 0});
    }

    // The first static target of a goal sequence, and its desired speed.
    std::pair<Eigen::Vector2d, double> Goal(const XMLElement& e) {
        const XMLElement& seq = Child(e, "goalSequence");
        const XMLElement& seek = Child(seq, "seekStaticTarget");
        const XMLElement& at = Child(seek, "targetLocation");
        const double speed =
            seek.FirstChildElement("desiredSpeed") ? Number(seek, "desiredSpeed") : 0;
        if (IsRandom(at)) {
            if (!world_) Fail(&at, "a random target needs the header's <worldBounds>");
            return {Uniform(*world_), speed};
        }
        return {Floor(at), speed};
    }

    Eigen::Vector2d Uniform(const Bounds& b) {
        return {rng_.Uniform(b.lo.x(), b.hi.x()), rng_.Uniform(b.lo.y(), b.hi.y())};
    }

    void Add(SceneSpec& s, std::string name, const Eigen::Vector2d& p,
             std::optional<double> heading, const std::pair<Eigen::Vector2d, double>& goal) const {
        const Eigen::Vector2d d = goal.first - p;
        const double towards = std::atan2(d.y(), d.x()) * kDegreesPerRadian;
        s.agents.push_back({std::move(name),
                            {p.x(), p.y(), heading.value_or(towards)},
                            {goal.first.x(), goal.first.y(), towards},
                            goal.second > 0 ? std::clamp(goal.second, 0.3, 3.0) : 0.0});
    }

    std::optional<double> Heading(const XMLElement& init) const {
        const XMLElement* d = init.FirstChildElement("direction");
        if (!d || IsRandom(*d)) return std::nullopt;
        const Eigen::Vector2d v = Floor(*d);
        if (v.norm() < 1e-9) return std::nullopt;
        return std::atan2(v.y(), v.x()) * kDegreesPerRadian;
    }

    void Agent(const XMLElement& e, SceneSpec& s) {
        Expect(e, {"name", "initialConditions", "goalSequence"});
        const XMLElement& init = Child(e, "initialConditions");
        const XMLElement* n = e.FirstChildElement("name");
        std::string name =
            n && n->GetText() ? n->GetText() : fmt::format("agent{}", s.agents.size());
        Add(s, std::move(name), Floor(Child(init, "position")), Heading(init), Goal(e));
    }

    void Region(const XMLElement& e, SceneSpec& s) {
        Expect(e, {"numAgents", "regionBounds", "initialConditions", "goalSequence"});
        const XMLElement& count_at = Child(e, "numAgents");
        int count = 0;
        if (count_at.QueryIntText(&count) != tinyxml2::XML_SUCCESS || count < 1 || count > 1000)
            Fail(&count_at, "<numAgents>: expected 1 to 1000");
        const Bounds b = BoundsOf(Child(e, "regionBounds"));
        const XMLElement& init = Child(e, "initialConditions");
        for (int k = 0; k < count; ++k) {
            const Eigen::Vector2d p = Place(e, b, s);
            Add(s, fmt::format("r{}a{}", regions_, k), p, Heading(init), Goal(e));
        }
        ++regions_;
    }

    // A point of the region at least the region spacing from every agent placed so far.
    Eigen::Vector2d Place(const XMLElement& e, const Bounds& b, const SceneSpec& s) {
        for (int tries = 0; tries < 20000; ++tries) {
            const Eigen::Vector2d p = Uniform(b);
            if (std::all_of(s.agents.begin(), s.agents.end(), [&](const AgentSpec& a) {
                    return (p - a.start.head<2>()).norm() >= o_.region_spacing_m;
                }))
                return p;
        }
        Fail(&e, fmt::format("the region has no room for its agents {:g} m apart",
                             o_.region_spacing_m));
    }

    std::string file_;
    const SteerBenchImport& o_;
    core::RngStream rng_;
    std::optional<Bounds> world_;
    int regions_ = 0;
};

// The floor: the world's bounds where given, cut to 3 m around what the scene holds.
void SizeFloor(SceneSpec& s) {
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e30), hi = -lo;
    for (const AgentSpec& a : s.agents) {
        lo = lo.cwiseMin(a.start.head<2>()).cwiseMin(a.goal.head<2>());
        hi = hi.cwiseMax(a.start.head<2>()).cwiseMax(a.goal.head<2>());
    }
    for (const BoxSpec& b : s.obstacles) {
        lo = lo.cwiseMin(b.center.head<2>() - 0.5 * b.size.head<2>());
        hi = hi.cwiseMax(b.center.head<2>() + 0.5 * b.size.head<2>());
    }
    s.floor_min = lo.array() - 3.0;
    s.floor_max = hi.array() + 3.0;
    const double area = (s.floor_max - s.floor_min).prod();
    // The paper's 250 milestones cover 60 m^2; as dense, up to 3000.
    s.milestones = static_cast<int>(std::clamp(area * 250 / 60, 250.0, 3000.0));
}

}  // namespace

SceneSpec ImportSteerBench(const std::filesystem::path& xml, const SteerBenchImport& options) {
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(xml.string().c_str()) != tinyxml2::XML_SUCCESS)
        throw core::InputError({xml.string(), doc.ErrorLineNum()},
                               fmt::format("not a readable XML file: {}", doc.ErrorStr()));
    SceneSpec s;
    s.name = xml.stem().string();
    CaseReader reader(xml, options);
    reader.Read(*doc.RootElement(), s);
    SizeFloor(s);
    s.start = s.agents.front().start;
    s.goal = s.agents.front().goal;
    s.arrivals_leave = true;
    s.seed = options.seed;
    s.description = fmt::format("SteerBench test case {} ({} agents, {} obstacles), imported",
                                s.name, s.agents.size(), s.obstacles.size());
    return s;
}

}  // namespace mocapnav::scenegen
