#include "scenegen/scene_families.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/rng.h"

namespace mocapnav::scenegen {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Floor clearance the flood fill keeps around the body: the box model's half width at the
// shoulders (0.24 m at 1.57 m) and then some, as the boxes are longer than wide.
constexpr double kBodyRadiusM = 0.30;
constexpr double kCellM = 0.05;

std::array<Eigen::Vector2d, 4> Corners(const BoxSpec& b) {
    const double c = std::cos(b.yaw_deg * kPi / 180), s = std::sin(b.yaw_deg * kPi / 180);
    std::array<Eigen::Vector2d, 4> out;
    int k = 0;
    for (double u : {-0.5, 0.5}) {
        for (double v : {-0.5, 0.5}) {
            const double x = u * b.size.x(), y = v * b.size.y();
            out[static_cast<size_t>(k++)] =
                b.center.head<2>() + Eigen::Vector2d(c * x - s * y, s * x + c * y);
        }
    }
    return out;
}

// Distance from a floor point to a box's footprint (0 inside).
double FootprintDistance(const BoxSpec& b, const Eigen::Vector2d& p) {
    const double c = std::cos(b.yaw_deg * kPi / 180), s = std::sin(b.yaw_deg * kPi / 180);
    const Eigen::Vector2d d = p - b.center.head<2>();
    const Eigen::Vector2d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
    const Eigen::Vector2d q = local.cwiseAbs() - 0.5 * b.size.head<2>();
    return q.cwiseMax(0.0).norm();
}

double Bottom(const BoxSpec& b) { return b.center.z() - 0.5 * b.size.z(); }
double Top(const BoxSpec& b) { return b.center.z() + 0.5 * b.size.z(); }

struct Limits {
    double jump_top, bend_top, crawl_top, stature;
};
Limits LimitsOf(const planner::BoxModelParams& box) {
    return {box.Bottom(planner::kFeet, box.boxes[planner::kFeet].highest_m),
            box.Top(planner::kHead, box.boxes[planner::kHead].bend_lowest_m),
            box.Top(planner::kHead, box.boxes[planner::kHead].crawl_m), box.stature_m};
}
// How deep (along the way) an obstacle may be and still be jumped: the jump clips fly about
// 1.1 m, from take-off to landing, with the feet well before and after the obstacle.
constexpr double kJumpDepthM = 0.6;

// Passed under (its underside above the crawl posture's head top) or jumped (no higher than
// the feet box rises, and shallow); otherwise in the way.
bool Impassable(const BoxSpec& b, const Limits& l) {
    if (Bottom(b) >= l.crawl_top) return false;
    return !(Top(b) <= l.jump_top && b.size.x() <= kJumpDepthM);
}

bool GoalReachable(const SceneSpec& s, const Limits& l) {
    const int nx = static_cast<int>(std::ceil((s.floor_max.x() - s.floor_min.x()) / kCellM));
    const int ny = static_cast<int>(std::ceil((s.floor_max.y() - s.floor_min.y()) / kCellM));
    auto centre = [&](int i, int j) {
        return Eigen::Vector2d(s.floor_min.x() + (i + 0.5) * kCellM,
                               s.floor_min.y() + (j + 0.5) * kCellM);
    };
    auto free = [&](int i, int j) {
        const Eigen::Vector2d p = centre(i, j);
        if ((p - s.floor_min).minCoeff() < kBodyRadiusM ||
            (s.floor_max - p).minCoeff() < kBodyRadiusM)
            return false;
        for (const BoxSpec& b : s.obstacles)
            if (Impassable(b, l) && FootprintDistance(b, p) < kBodyRadiusM) return false;
        return true;
    };
    auto cell = [&](const Eigen::Vector3d& p) {
        return std::pair<int, int>{
            std::clamp(static_cast<int>((p.x() - s.floor_min.x()) / kCellM), 0, nx - 1),
            std::clamp(static_cast<int>((p.y() - s.floor_min.y()) / kCellM), 0, ny - 1)};
    };
    const auto [si, sj] = cell(s.start);
    const auto [gi, gj] = cell(s.goal);
    std::vector<char> seen(static_cast<size_t>(nx * ny), 0);
    std::deque<std::pair<int, int>> queue = {{si, sj}};
    seen[static_cast<size_t>(sj * nx + si)] = 1;
    while (!queue.empty()) {
        const auto [i, j] = queue.front();
        queue.pop_front();
        if (i == gi && j == gj) return true;
        for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
            const int a = i + di, b = j + dj;
            if (a < 0 || b < 0 || a >= nx || b >= ny || seen[static_cast<size_t>(b * nx + a)])
                continue;
            seen[static_cast<size_t>(b * nx + a)] = 1;
            if (free(a, b)) queue.push_back({a, b});
        }
    }
    return false;
}

}  // namespace

const std::vector<std::string>& FamilyNames() {
    static const std::vector<std::string> kNames = {"walls", "beams",   "slabs",  "mazes",
                                                    "mixed", "spacing", "refused"};
    return kNames;
}

void DeriveExpectation(const planner::BoxModelParams& box, SceneSpec& s) {
    const Limits l = LimitsOf(box);
    s.expected_behaviours.clear();
    s.expected_status.reset();
    for (const BoxSpec& b : s.obstacles) {
        if (FootprintDistance(b, s.start.head<2>()) <= 0 && Impassable(b, l)) {
            s.expected_status = core::ScenarioStatus::kStartBlocked;
            return;
        }
    }
    if (!GoalReachable(s, l)) {
        s.expected_status = core::ScenarioStatus::kNoConnection;
        return;
    }
    // Obstacles that cut the floor across: their footprint covers the floor's whole width
    // (its extent in y; the families run from -x to +x). Met in order along the way.
    const Eigen::Vector2d d = (s.goal - s.start).head<2>().normalized();
    std::vector<std::pair<double, std::string>> events;
    for (const BoxSpec& b : s.obstacles) {
        double lo = 1e300, hi = -1e300;
        for (const Eigen::Vector2d& c : Corners(b)) {
            lo = std::min(lo, c.y());
            hi = std::max(hi, c.y());
        }
        if (lo > s.floor_min.y() || hi < s.floor_max.y()) continue;  // walked around
        std::string event;
        if (Bottom(b) < l.crawl_top) {
            event = "jump";  // passable (the flood fill said so), so low and shallow
        } else if (Bottom(b) >= l.stature + 0.02) {
            continue;  // passed under upright
        } else {
            event = Bottom(b) >= l.bend_top ? "bend" : "crawl";
        }
        events.push_back({(b.center.head<2>() - s.start.head<2>()).dot(d), event});
    }
    std::sort(events.begin(), events.end());
    s.expected_behaviours = {"walk"};
    for (const auto& [at, e] : events) {
        s.expected_behaviours.push_back(e);
        s.expected_behaviours.push_back("walk");
    }
}

namespace {

// An obstacle across the floor at x, `yaw_deg` off square, its underside at `bottom`.
BoxSpec Across(const SceneSpec& s, double x, double depth, double bottom, double height,
               double yaw_deg) {
    const double width = (s.floor_max.y() - s.floor_min.y()) / std::cos(yaw_deg * kPi / 180) + 1.0;
    return {{x, 0.5 * (s.floor_min.y() + s.floor_max.y()), bottom + 0.5 * height},
            {depth, width, height},
            yaw_deg};
}

// Each draw a statement of its own: the order of a call's arguments is unspecified (GCC
// evaluates the last first, clang the first), and a scene family must not depend on the
// compiler. Last argument first keeps the families GCC has always generated.
BoxSpec Wall(const SceneSpec& s, double x, core::RngStream& r) {
    const double yaw = r.Uniform(-20, 20), height = r.Uniform(0.12, 0.30),
                 depth = r.Uniform(0.1, 0.25);
    return Across(s, x, depth, 0, height, yaw);
}
BoxSpec Beam(const SceneSpec& s, double x, core::RngStream& r) {
    const double yaw = r.Uniform(-20, 20), bottom = r.Uniform(1.0, 1.3),
                 depth = r.Uniform(0.2, 0.4);
    return Across(s, x, depth, bottom, 0.3, yaw);
}
BoxSpec Slab(const SceneSpec& s, double x, double max_depth, core::RngStream& r) {
    const double yaw = r.Uniform(-10, 10), bottom = r.Uniform(0.6, 0.78),
                 depth = r.Uniform(0.8, max_depth);
    return Across(s, x, depth, bottom, 0.12, yaw);
}

// The room `half_length` either side of x = 0: its floor, start and goal 0.8 m inside its
// ends, both facing from start to goal.
void SizeRoom(SceneSpec& s, double half_length) {
    s.floor_min = {-half_length, -3};
    s.floor_max = {half_length, 3};
    s.start.x() = -half_length + 0.8;
    s.goal.x() = half_length - 0.8;
    s.start.z() = std::atan2(s.goal.y() - s.start.y(), s.goal.x() - s.start.x()) * 180 / kPi;
    s.goal.z() = s.start.z();
}

SceneSpec Base(const std::string& family, int i, std::uint64_t seed, core::RngStream& r,
               double half_length) {
    SceneSpec s;
    s.name = fmt::format("{}-{:04d}", family, i);
    s.start.y() = r.Uniform(-1, 1);
    s.goal.y() = r.Uniform(-1, 1);
    SizeRoom(s, half_length);
    s.seed = core::DeriveSeed(seed, s.name) % 1000000;
    return s;
}

// A low table: a thin top whose underside leaves room to crawl, not to bend.
BoxSpec Table(const SceneSpec& s, double x, core::RngStream& r) {
    const double yaw = r.Uniform(-10, 10), bottom = r.Uniform(0.6, 0.72),
                 depth = r.Uniform(0.8, 1.2);
    return Across(s, x, depth, bottom, 0.05, yaw);
}

// Where along the room `next` (across it, at an angle) stands for `gap` of floor between
// it and `before` where they come closest: their faces are not parallel, and along any line
// across the floor the way between them is at least `gap`.
double NextAt(const SceneSpec& s, const BoxSpec& before, const BoxSpec& next, double gap) {
    auto face = [](const BoxSpec& b, double y, double side) {  // its face's x at y
        const double t = b.yaw_deg * kPi / 180;
        return b.center.x() - (y - b.center.y()) * std::tan(t) +
               side * 0.5 * b.size.x() / std::cos(t);
    };
    double at = -std::numeric_limits<double>::infinity();
    for (const double y : {s.floor_min.y(), s.floor_max.y()})  // the gap is linear in y
        at = std::max(at, face(before, y, 1) + gap - (face(next, y, -1) - next.center.x()));
    return at;
}

// 2 to 4 events (walls, beams, slabs, tables) with 1.5 to 5 m of floor between neighbours
// (at the least, face to face along the room, wherever across it): close enough that the
// transitions of neighbours meet.
SceneSpec Spacing(int i, std::uint64_t seed, core::RngStream& r) {
    const int count = 2 + static_cast<int>(r.Below(3));
    std::vector<double> gap = {0.0};
    for (int k = 1; k < count; ++k) gap.push_back(r.Uniform(1.5, 5.0));
    SceneSpec s = Base("spacing", i, seed, r, 9);  // resized below, once the boxes are placed
    std::vector<BoxSpec> boxes;
    double x = 0;
    for (int k = 0; k < count; ++k) {
        const auto kind = r.Below(4);
        BoxSpec b = kind == 0   ? Wall(s, 0, r)
                    : kind == 1 ? Beam(s, 0, r)
                    : kind == 2 ? Slab(s, 0, 1.2, r)
                                : Table(s, 0, r);
        if (k > 0) x = NextAt(s, boxes.back(), b, gap[static_cast<size_t>(k)]);
        b.center.x() = x;
        boxes.push_back(b);
    }
    const double middle = 0.5 * x;
    for (BoxSpec& b : boxes) b.center.x() -= middle;
    SizeRoom(s, middle + 4.5);
    s.obstacles = std::move(boxes);
    s.description = fmt::format(
        "generated spacing: {} obstacles across the room, 1.5-5 m of floor between them", count);
    return s;
}

// `n` points in three columns 1.5 m apart from x0 on and rows 1.5 m apart centred on y = 0,
// each moved up to 0.05 m: room for a footprint beside the crowd planner's spacing.
std::vector<Eigen::Vector2d> Columns(int n, double x0, core::RngStream& r) {
    std::vector<Eigen::Vector2d> out;
    const int rows = (n + 2) / 3;
    for (int k = 0; k < n; ++k) {
        const double y = 1.5 * (k / 3 - 0.5 * (rows - 1));
        out.push_back({x0 + 1.5 * (k % 3) + r.Uniform(-0.05, 0.05), y + r.Uniform(-0.05, 0.05)});
    }
    return out;
}

// A 30 x 30 m floor with tall pillars in its middle; the characters come in four groups, each
// from three columns along one side to three columns short of the opposite side, crossing
// the others in the middle. A group's goals lie 1.4 m short of the opposite group's starts
// and 1 m clear of the goals of the groups across it; its inner column walks to its far one.
// The characters leave at their goals.
SceneSpec Crowd(int i, std::uint64_t seed, int characters, core::RngStream& r) {
    SceneSpec s;
    s.name = fmt::format("crowd-{:04d}", i);
    s.seed = core::DeriveSeed(seed, s.name) % 1000000;
    constexpr double kHalf = 15;
    s.floor_min = {-kHalf, -kHalf};
    s.floor_max = {kHalf, kHalf};
    const int pillars = 8 + static_cast<int>(r.Below(5));
    for (int k = 0; k < pillars; ++k)
        s.obstacles.push_back({{r.Uniform(-4.5, 4.5), r.Uniform(-4.5, 4.5), 1.0},
                               {r.Uniform(0.6, 1.6), r.Uniform(0.6, 1.6), 2.0},
                               r.Uniform(0, 90)});
    for (int side = 0; side < 4; ++side) {
        const int n = characters / 4 + (side < characters % 4 ? 1 : 0);
        // Side 0 is the -x band, going to +x; the others turn it by 90 degrees each.
        const std::vector<Eigen::Vector2d> from = Columns(n, -kHalf + 0.6, r);
        const std::vector<Eigen::Vector2d> to = Columns(n, 7.0, r);
        const double turn = side * kPi / 2, c = std::cos(turn), sn = std::sin(turn);
        const auto rot = [&](const Eigen::Vector2d& p) {
            return Eigen::Vector2d(c * p.x() - sn * p.y(), sn * p.x() + c * p.y());
        };
        for (int k = 0; k < n; ++k) {
            const Eigen::Vector2d a = rot(from[static_cast<size_t>(k)]),
                                  b = rot(to[static_cast<size_t>(k)]);
            const double heading = std::atan2(b.y() - a.y(), b.x() - a.x()) * 180 / kPi;
            s.agents.push_back({fmt::format("c{:03d}", static_cast<int>(s.agents.size())),
                                {a.x(), a.y(), heading},
                                {b.x(), b.y(), heading}});
        }
    }
    s.start = s.agents.front().start;
    s.goal = s.agents.front().goal;
    s.description = fmt::format("generated crowd: {} characters crossing among {} pillars",
                                characters, pillars);
    s.milestones = 2000;      // the paper's 250 on 60 m^2 is sparse on 900
    s.arrivals_leave = true;  // as SteerSuite's agents do: the floor is a crossing, not a room
    return s;
}

SceneSpec Make(const std::string& family, int i, std::uint64_t seed, core::RngStream& r,
               const Limits& limits) {
    if (family == "walls" || family == "beams" || family == "slabs") {
        SceneSpec s = Base(family, i, seed, r, 5);
        const double x = r.Uniform(-1.0, 1.0);
        s.obstacles.push_back(family == "walls"   ? Wall(s, x, r)
                              : family == "beams" ? Beam(s, x, r)
                                                  : Slab(s, x, 1.8, r));
        s.description = fmt::format("generated {}: one obstacle across the room", family);
        return s;
    }
    if (family == "mixed") {
        SceneSpec s = Base(family, i, seed, r, 9);
        std::vector<int> kinds = {0, 1, 2};
        for (size_t k = kinds.size(); k > 1; --k)
            std::swap(kinds[k - 1], kinds[static_cast<size_t>(r.Below(k))]);
        const int count = 2 + static_cast<int>(r.Below(2));
        for (int k = 0; k < count; ++k) {
            // Far enough apart that no two events share a segment (a crawl takes 5 m).
            const double x = (count == 2 ? -2.5 + 5.0 * k : -5.0 + 5.0 * k) + r.Uniform(-0.4, 0.4);
            const int kind = kinds[static_cast<size_t>(k)];
            s.obstacles.push_back(kind == 0   ? Wall(s, x, r)
                                  : kind == 1 ? Beam(s, x, r)
                                              : Slab(s, x, 1.2, r));
        }
        s.description = fmt::format("generated mixed room: {} obstacles across it", count);
        return s;
    }
    if (family == "spacing") return Spacing(i, seed, r);
    if (family == "mazes") {
        for (int attempt = 0; attempt < 1000;
             ++attempt) {  // until the floor connects start and goal
            SceneSpec s = Base(family, i, seed, r, 5);
            const int boxes = 4 + static_cast<int>(r.Below(6));
            for (int k = 0; k < boxes; ++k) {
                s.obstacles.push_back({{r.Uniform(-2.8, 2.8), r.Uniform(-2.6, 2.6), 1.0},
                                       {r.Uniform(0.4, 1.2), r.Uniform(0.4, 1.2), 2.0},
                                       r.Uniform(0, 90)});
            }
            s.description = fmt::format("generated maze: {} tall boxes to walk around", boxes);
            const bool clear =
                std::all_of(s.obstacles.begin(), s.obstacles.end(), [&](const BoxSpec& b) {
                    return FootprintDistance(b, s.start.head<2>()) > 2 * kBodyRadiusM &&
                           FootprintDistance(b, s.goal.head<2>()) > 2 * kBodyRadiusM;
                });
            if (clear && GoalReachable(s, limits)) return s;
        }
        throw core::InputError(fmt::format("{}: no connected maze in 1000 draws", family));
    }
    if (family == "refused") {
        SceneSpec s = Base(family, i, seed, r, 5);
        if (i % 2 == 0) {
            s.obstacles.push_back(
                {{s.start.x(), s.start.y(), 1.0}, {1.0, 1.0, 2.0}, r.Uniform(0, 90)});
            s.description = "generated refusal: the start is inside a tall box";
        } else {
            const double g = r.Uniform(0.8, 1.2);  // half side of the walled-in square
            const Eigen::Vector2d c = s.goal.head<2>();
            for (int k = 0; k < 4; ++k) {
                const bool along_x = k < 2;
                const double off = (k % 2 == 0 ? -g : g);
                s.obstacles.push_back(
                    {{c.x() + (along_x ? 0 : off), c.y() + (along_x ? off : 0), 1.0},
                     {along_x ? 2 * g + 0.2 : 0.2, along_x ? 0.2 : 2 * g + 0.2, 2.0},
                     0});
            }
            s.description = "generated refusal: the goal is walled in";
        }
        return s;
    }
    throw core::InputError(
        fmt::format("--family {}: expected one of {}", family, fmt::join(FamilyNames(), ", ")));
}

}  // namespace

namespace {

void CheckCounts(int count, int characters) {
    if (count < 1 || count > 100000)
        throw core::InputError(fmt::format("--count {}: expected 1 to 100000", count));
    if (characters < 1 || characters > 1000)
        throw core::InputError(fmt::format("--characters {}: expected 1 to 1000", characters));
}

SceneSpec Expected(SceneSpec s, const planner::BoxModelParams& box) {
    DeriveExpectation(box, s);
    return s;
}

}  // namespace

std::vector<SceneSpec> GenerateFamily(const std::string& family, int count, std::uint64_t seed,
                                      const planner::BoxModelParams& box, int characters) {
    CheckCounts(count, characters);
    std::vector<SceneSpec> out;
    core::RngStream rng(seed, "scenes-" + family);
    for (int i = 0; i < count; ++i)  // a crowd's behaviours, per character, are the run's to tell
        out.push_back(family == "crowd" ? Crowd(i, seed, characters, rng)
                                        : Expected(Make(family, i, seed, rng, LimitsOf(box)), box));
    return out;
}

namespace {

std::string PoseYaml(const Eigen::Vector3d& p) {
    return fmt::format("{{x: {:.3f}, y: {:.3f}, heading_deg: {:.2f}}}", p.x(), p.y(), p.z());
}

std::string EndsYaml(const SceneSpec& s) {
    if (s.agents.empty())
        return fmt::format("start: {}\ngoal:  {}\n", PoseYaml(s.start), PoseYaml(s.goal));
    std::string y = "characters:\n";
    for (const AgentSpec& a : s.agents)
        y += fmt::format("  - {{name: {}, start: {}, goal: {}{}}}\n", a.name, PoseYaml(a.start),
                         PoseYaml(a.goal),
                         a.speed_mps > 0 ? fmt::format(", speed_mps: {:.2f}", a.speed_mps) : "");
    return y + (s.arrivals_leave ? "arrivals: leave\n" : "");
}

}  // namespace

std::string ToYaml(const SceneSpec& s) {
    std::string y = fmt::format(
        "# Generated by mocapnav scenes generate; the expectation is derived from the geometry.\n"
        "name: {}\ndescription: \"{}\"\nfloor: {{min: [{:.3f}, {:.3f}], max: [{:.3f}, {:.3f}]}}\n"
        "{}obstacles:{}\n",
        s.name, s.description, s.floor_min.x(), s.floor_min.y(), s.floor_max.x(), s.floor_max.y(),
        EndsYaml(s), s.obstacles.empty() ? " []" : "");
    for (const BoxSpec& b : s.obstacles) {
        y += fmt::format(
            "  - box: {{center: [{:.3f}, {:.3f}, {:.3f}], size: [{:.3f}, {:.3f}, {:.3f}], "
            "yaw_deg: {:.2f}}}\n",
            b.center.x(), b.center.y(), b.center.z(), b.size.x(), b.size.y(), b.size.z(),
            b.yaw_deg);
    }
    y += fmt::format("seed: {}\n", s.seed);
    if (s.milestones > 0) y += fmt::format("planner: {{milestones: {}}}\n", s.milestones);
    if (s.expected_status)
        y +=
            fmt::format("expected: {{status: {}}}\n", core::ScenarioStatusName(*s.expected_status));
    else if (!s.expected_behaviours.empty())
        y +=
            fmt::format("expected: {{behaviours: [{}]}}\n", fmt::join(s.expected_behaviours, ", "));
    return y;
}

void WriteFamily(const std::vector<SceneSpec>& scenes, const std::string& family,
                 const std::filesystem::path& dir) {
    std::filesystem::create_directories(dir);
    std::string batch = fmt::format(
        "# {} generated {} scenes: mocapnav batch batch.yaml -o OUT --no-render\n"
        "name: {}\ndescription: \"generated family {} ({} scenes)\"\nscenarios:\n",
        scenes.size(), family, family, family, scenes.size());
    for (const SceneSpec& s : scenes) {
        core::WriteFileAtomic(dir / (s.name + ".yaml"), ToYaml(s));
        batch += fmt::format("  - scene: {}.yaml\n", s.name);
    }
    core::WriteFileAtomic(dir / "batch.yaml", batch);
}

}  // namespace mocapnav::scenegen
