#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/strict_yaml.h"
#include "scene/mesh_loader.h"
#include "scene/scene.h"

namespace mocapnav::scene {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

// A number in [lo, hi]. The bounds keep what is computed from it (steps along a path, frames
// of a motion, cells of a grid) inside the integers that count it.
double Within(const core::YamlValue& v, double lo, double hi) {
    const double x = v.AsDouble();
    if (x < lo || x > hi) v.Fail(fmt::format("{:g} is outside {:g} to {:g}", x, lo, hi));
    return x;
}

// A position on the floor or in space, in metres.
double Coordinate(const core::YamlValue& v) { return Within(v, -kMaxCoordinateM, kMaxCoordinateM); }

FloorPose ReadPose(const core::YamlValue& v) {
    v.ExpectKeys({"x", "y", "heading_deg"});
    FloorPose p;
    p.x = Coordinate(v["x"]);
    p.y = Coordinate(v["y"]);
    if (v.Has("heading_deg")) p.heading_rad = v["heading_deg"].AsDouble() * kDegToRad;
    return p;
}

Eigen::Vector3d Vec3(const core::YamlValue& v) {
    const auto items = v.Items();
    if (items.size() != 3) v.Fail(fmt::format("expected 3 numbers, found {}", items.size()));
    return {Coordinate(items[0]), Coordinate(items[1]), Coordinate(items[2])};
}

Obstacle ReadBox(const core::YamlValue& v) {
    v.ExpectKeys({"center", "size", "yaw_deg"});
    Obstacle o;
    o.kind = Obstacle::Kind::kBox;
    o.center = Vec3(v["center"]);
    o.size = Vec3(v["size"]);
    if (o.size.minCoeff() <= 0) v["size"].Fail("every size must be positive");
    if (v.Has("yaw_deg")) o.yaw_rad = v["yaw_deg"].AsDouble() * kDegToRad;
    o.mesh = BoxMesh(o.center, o.size, o.yaw_rad);
    return o;
}

Obstacle ReadMesh(const core::YamlValue& v, const std::filesystem::path& scene_dir) {
    v.ExpectKeys({"file", "position", "yaw_deg", "scale"});
    Obstacle o;
    o.kind = Obstacle::Kind::kMesh;
    o.file = scene_dir / v["file"].AsString();
    const Eigen::Vector3d position =
        v.Has("position") ? Vec3(v["position"]) : Eigen::Vector3d::Zero();
    if (v.Has("yaw_deg")) o.yaw_rad = v["yaw_deg"].AsDouble() * kDegToRad;
    double scale = 1.0;
    if (v.Has("scale")) scale = v["scale"].AsDouble();
    if (scale <= 0 || scale > kMaxCoordinateM)
        v["scale"].Fail(fmt::format("must be positive (at most {:g})", kMaxCoordinateM));
    if (!core::IsFile(o.file))
        v["file"].Fail(fmt::format("mesh file not found: {}", o.file.string()));
    o.mesh = LoadMeshFile(o.file);
    const double c = std::cos(o.yaw_rad), s = std::sin(o.yaw_rad);
    for (Eigen::Vector3d& p : o.mesh.vertices) {
        const Eigen::Vector3d q = scale * p;
        p = Eigen::Vector3d(c * q.x() - s * q.y(), s * q.x() + c * q.y(), q.z()) + position;
    }
    if (o.mesh.Min().minCoeff() < -kMaxCoordinateM || o.mesh.Max().maxCoeff() > kMaxCoordinateM)
        v["file"].Fail(
            fmt::format("the mesh reaches beyond {:g} m of the origin", kMaxCoordinateM));
    o.center = 0.5 * (o.mesh.Min() + o.mesh.Max());
    o.size = o.mesh.Max() - o.mesh.Min();
    return o;
}

void ReadPlanner(const core::YamlValue& v, PlannerSection& p) {
    v.ExpectKeys({"milestones", "neighbours", "walk_speed_mps", "resolution_m", "plain_sight"});
    if (v.Has("milestones")) p.milestones = v["milestones"].AsInt({2, kMaxMilestones});
    if (v.Has("neighbours")) p.neighbours = v["neighbours"].AsInt({1, kMaxNeighbours});
    if (v.Has("walk_speed_mps")) p.walk_speed_mps = Within(v["walk_speed_mps"], 0.05, 10);
    if (v.Has("resolution_m")) p.resolution_m = Within(v["resolution_m"], 0.01, 1);
    if (v.Has("plain_sight")) p.plain_sight = v["plain_sight"].AsBool();
}

void ReadRender(const core::YamlValue& v, RenderSection& r) {
    v.ExpectKeys({"camera", "size", "spp", "fps"});
    if (v.Has("camera")) r.camera = v["camera"].AsString();
    if (v.Has("size")) {
        const auto s = v["size"].AsInts(2, {kMinImageSide, kMaxImageSide});
        r.size = std::array<int, 2>{s[0], s[1]};
    }
    if (v.Has("spp")) r.spp = v["spp"].AsInt({1, kMaxSamplesPerPixel});
    if (v.Has("fps")) r.fps = Within(v["fps"], 1, 1000);
}

void ReadFloor(const core::YamlValue& floor, Scene& s) {
    floor.ExpectKeys({"min", "max"});
    const auto corner = [&](const char* key) {
        const auto items = floor[key].Items();
        if (items.size() != 2)
            floor[key].Fail(fmt::format("expected 2 numbers, found {}", items.size()));
        return std::array<double, 2>{Coordinate(items[0]), Coordinate(items[1])};
    };
    const auto lo = corner("min"), hi = corner("max");
    s.floor_min = {lo[0], lo[1]};
    s.floor_max = {hi[0], hi[1]};
    if (hi[0] <= lo[0] || hi[1] <= lo[1]) floor.Fail("max must exceed min on both axes");
    const double side = std::max(hi[0] - lo[0], hi[1] - lo[1]);
    if (side > kMaxFloorSideM)
        floor.Fail(fmt::format("the floor is {:g} m a side; at most {:g} m (10 km)", side,
                               kMaxFloorSideM));
}

Eigen::Vector3d ReadColor(const core::YamlValue& c) {
    const std::vector<double> rgb = c.AsDoubles(3);
    for (double v : rgb)
        if (v < 0 || v > 1) c.Fail("expected [r, g, b], each 0 to 1 (linear albedo)");
    return Eigen::Vector3d(rgb[0], rgb[1], rgb[2]);
}

void ReadObstacles(const core::YamlValue& obstacles, const std::filesystem::path& dir, Scene& s) {
    for (const core::YamlValue& item : obstacles.Items()) {
        item.ExpectKeys({"box", "mesh", "color"});
        if (item.Has("box") == item.Has("mesh")) item.Fail("an obstacle is either 'box' or 'mesh'");
        Obstacle o = item.Has("box") ? ReadBox(item["box"]) : ReadMesh(item["mesh"], dir);
        if (const auto c = item.Find("color")) o.color = ReadColor(*c);
        o.where = item.where();
        s.obstacles.push_back(std::move(o));
    }
}

void ReadExpected(const core::YamlValue& e, Scene& s) {
    e.ExpectKeys({"behaviours", "status"});
    if (e.Has("behaviours")) s.expected_behaviours = e["behaviours"].AsStrings();
    if (!e.Has("status")) return;
    s.expected_status = core::ParseScenarioStatus(e["status"].AsString());
    if (!s.expected_status || !core::IsExpectableRefusal(*s.expected_status))
        e["status"].Fail("expected start_blocked, goal_blocked or no_connection");
    if (e.Has("behaviours")) e.Fail("expects either behaviours or a status, not both");
}

CharacterSpec ReadCharacter(const core::YamlValue& v, const std::filesystem::path& dir) {
    v.ExpectKeys({"name", "start", "goal", "start_time_s", "speed_mps", "skeleton", "color"});
    CharacterSpec c;
    c.name = v["name"].AsString();
    if (c.name.empty()) v["name"].Fail("a character needs a name");
    c.start = ReadPose(v["start"]);
    c.goal = ReadPose(v["goal"]);
    if (v.Has("start_time_s")) c.start_time_s = Within(v["start_time_s"], 0, 3600);
    if (v.Has("speed_mps")) c.speed_mps = Within(v["speed_mps"], 0.3, 3);
    if (v.Has("skeleton")) {
        c.skeleton = dir / v["skeleton"].AsString();
        if (!core::IsFile(c.skeleton))
            v["skeleton"].Fail(fmt::format("skeleton file not found: {}", c.skeleton.string()));
    }
    if (const auto col = v.Find("color")) c.color = ReadColor(*col);
    c.where = v.where();
    return c;
}

// Whether a point on the floor lies in a box standing on it (its bottom below the knees), or
// within a footprint's half width of one.
bool StandsInBox(const Obstacle& o, const Eigen::Vector2d& p) {
    if (o.kind != Obstacle::Kind::kBox || o.center.z() - 0.5 * o.size.z() > 0.5) return false;
    const double c = std::cos(o.yaw_rad), s = std::sin(o.yaw_rad);
    const Eigen::Vector2d d = p - o.center.head<2>();
    const double along = c * d.x() + s * d.y(), across = -s * d.x() + c * d.y();
    return std::abs(along) < 0.5 * o.size.x() + kCharacterFootprintM &&
           std::abs(across) < 0.5 * o.size.y() + kCharacterFootprintM;
}

// Every character stands clear of the boxes and of the others, at its start and its goal.
void CheckCharacters(const core::YamlValue& list, const Scene& s) {
    const auto items = list.Items();
    for (size_t i = 0; i < s.characters.size(); ++i) {
        const CharacterSpec& c = s.characters[i];
        const auto fail = [&](const std::string& why) {
            items[i].Fail(fmt::format("character '{}' {}", c.name, why));
        };
        const std::pair<const char*, const FloorPose*> ends[] = {{"starts", &c.start},
                                                                 {"ends", &c.goal}};
        for (const auto& [verb, pose] : ends) {
            const Eigen::Vector2d p(pose->x, pose->y);
            for (const Obstacle& o : s.obstacles)
                if (StandsInBox(o, p))
                    fail(fmt::format("{} inside the obstacle at {}", verb, o.where.ToString()));
            // Characters that leave at their goals may share one.
            for (size_t j = 0; j < i && (pose == &c.start || !s.arrivals_leave); ++j) {
                const CharacterSpec& other = s.characters[j];
                const FloorPose& q = pose == &c.start ? other.start : other.goal;
                const double d = (p - Eigen::Vector2d(q.x, q.y)).norm();
                if (d < kCharacterSpacingM)
                    fail(fmt::format("{} inside character '{}' ({:.2f} m apart; at least {:g})",
                                     verb, other.name, d, kCharacterSpacingM));
            }
        }
        for (size_t j = 0; j < i; ++j)
            if (s.characters[j].name == c.name)
                items[i]["name"].Fail("a second character '" + c.name + "'");
    }
}

void ReadCharacters(const core::YamlValue& root, const std::filesystem::path& dir, Scene& s) {
    const std::optional<core::YamlValue> list = root.Find("characters");
    if (!list) {
        if (root.Has("arrivals")) root["arrivals"].Fail("'arrivals' needs 'characters'");
        s.start = ReadPose(root["start"]);
        s.goal = ReadPose(root["goal"]);
        return;
    }
    if (root.Has("start") || root.Has("goal"))
        list->Fail("a scene has either 'characters' or one 'start' and 'goal', not both");
    for (const core::YamlValue& item : list->Items())
        s.characters.push_back(ReadCharacter(item, dir));
    if (s.characters.empty()) list->Fail("expected at least one character");
    if (const auto arrivals = root.Find("arrivals")) {
        const std::string a = arrivals->AsString();
        if (a != "stay" && a != "leave") arrivals->Fail("expected stay or leave");
        s.arrivals_leave = a == "leave";
    }
    CheckCharacters(*list, s);
    s.start = s.characters.front().start;
    s.goal = s.characters.front().goal;
}

}  // namespace

Scene LoadScene(const std::filesystem::path& path) {
    const core::YamlValue root = core::YamlValue::LoadFile(path);
    root.ExpectKeys({"name", "description", "floor", "start", "goal", "characters", "arrivals",
                     "obstacles", "seed", "planner", "render", "expected"});
    Scene s;
    s.file = path;
    s.name = root.Has("name") ? root["name"].AsString() : path.stem().string();
    root.Read("description", s.description);
    if (auto floor = root.Find("floor")) ReadFloor(*floor, s);
    if (auto obstacles = root.Find("obstacles")) ReadObstacles(*obstacles, path.parent_path(), s);
    ReadCharacters(root, path.parent_path(), s);
    if (auto seed = root.Find("seed")) s.seed = static_cast<std::uint64_t>(seed->AsInt64({0}));
    if (auto p = root.Find("planner")) ReadPlanner(*p, s.planner);
    if (auto r = root.Find("render")) ReadRender(*r, s.render);
    if (auto e = root.Find("expected")) ReadExpected(*e, s);
    return s;
}

}  // namespace mocapnav::scene
