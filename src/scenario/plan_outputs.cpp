#include "scenario/plan_outputs.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "report/figure.h"
#include "report/vtk_export.h"

namespace mocapnav::scenario {
namespace {
using planner::kNumBoxes;
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

report::Series CurveSeries(const std::vector<planner::Waypoint>& path,
                           const planner::LocalPathLimits& limits, const std::string& title,
                           const std::string& color, double width, const std::string& style) {
    report::Series s;
    s.title = title;
    s.color = color;
    s.line_width = width;
    s.style = style;
    for (size_t i = 0; i + 1 < path.size(); ++i) {
        const planner::BezierCurve c =
            planner::DirectedCurve(path[i].position, path[i].direction, path[i + 1].position,
                                   path[i + 1].direction, limits);
        for (int k = 0; k <= 20; ++k) {
            if (k == 0 && i > 0) continue;
            const Eigen::Vector2d p = c.Point(k / 20.0);
            s.x.push_back(p.x());
            s.y.push_back(p.y());
        }
    }
    return s;
}

}  // namespace

std::string PathCsv(const planner::PlanResult& r) {
    std::string csv = "t_s,x,y,heading_deg,h1,h2,h3,h4,h5,hint\n";
    for (const planner::PathSample& s : r.samples) {
        csv += fmt::format("{:.4f},{:.4f},{:.4f},{:.3f}", s.t_s, s.position.x(), s.position.y(),
                           s.heading_rad * kRadToDeg);
        for (double h : s.heights) csv += fmt::format(",{:.4f}", h);
        csv += fmt::format(",{}\n", planner::HeightHintName(s.hint));
    }
    return csv;
}

namespace {

// The box model's boxes, lowest first.
nlohmann::json BoxesJson(const planner::BoxModelParams& box_model) {
    nlohmann::json boxes = nlohmann::json::array();
    for (const planner::BoxParams& b : box_model.boxes) {
        boxes.push_back({{"neutral_m", b.neutral_m},
                         {"below_m", b.below_m},
                         {"above_m", b.above_m},
                         {"half_depth_m", b.half_depth_m},
                         {"half_width_m", b.half_width_m}});
    }
    return boxes;
}

// What learning, the query and smoothing counted.
void AddPlanningCounts(const planner::PlanResult& r, nlohmann::json& j) {
    j["nodes"] = r.learning.milestones;
    j["edges"] = r.learning.edges;
    j["components"] = r.learning.components;
    j["sampler_attempts"] = r.learning.sampler_attempts;
    j["chainmail_repairs"] = r.learning.repaired_samples;
    j["rejected_samples"] = r.learning.rejected_samples;
    j["local_path_checks"] = r.learning.curve_checks;
    j["local_path_samples"] = r.learning.curve_samples;
    j["collision_checks"] = r.learning.collision_tests;
    j["query_connection_checks"] = r.query.connection_checks;
    j["start_connections"] = r.query.start_connections;
    j["goal_connections"] = r.query.goal_connections;
    j["shortcut_checks"] = r.smoothing.shortcut_checks;
    j["smoothing_checks"] = r.smoothing.smoothing_checks;
}

}  // namespace

nlohmann::json PlanJson(const planner::PlanResult& r, const scene::Scene& scene,
                        const planner::PlannerSettings& settings, const Character& character) {
    long jump = 0, bend = 0;
    for (const auto& s : r.samples) {
        jump += s.hint == planner::HeightHint::kJump ? 1 : 0;
        bend +=
            (s.hint == planner::HeightHint::kBend || s.hint == planner::HeightHint::kCrawl) ? 1 : 0;
    }
    nlohmann::json j = {
        {"scene", scene.name},
        {"scene_file", scene.file.string()},
        {"planner", std::string(planner::PlannerKindName(r.kind))},
        {"status", std::string(planner::PlanStatusName(r.status))},
        {"reason", r.reason},
        {"seed", settings.seed},
        {"learning_s", r.learning.seconds},
        {"query_s", r.query.seconds},
        {"smoothing_s", r.smoothing.seconds},
        {"roadmap_loaded", r.roadmap_loaded},
        {"plain_sight", r.plain_sight},
        {"grown_from_milestones", r.grown_from_milestones},
        {"path_length_m",
         {{"raw", r.raw_length_m},
          {"shortcut", r.shortcut_length_m},
          {"smoothed", r.smoothed_length_m}}},
        {"waypoints",
         {{"raw", r.raw.size()}, {"shortcut", r.shortcut.size()}, {"smoothed", r.smoothed.size()}}},
        {"frames", r.samples.size()},
        {"fps", settings.fps},
        {"walk_speed_mps", settings.walk_speed_mps},
        {"frames_raised", jump},
        {"frames_lowered", bend},
        {"milestones_setting", settings.milestones},
        {"neighbours_setting", settings.neighbours},
        {"character", character.source},
        {"box_model", character.box_model.ToString()},
        {"boxes", BoxesJson(character.box_model)},
        {"stature_m", character.stature_m}};
    AddPlanningCounts(r, j);
    return j;
}

void DrawTopView(const planner::PlanResult& r, const scene::Scene& scene,
                 const planner::Roadmap* roadmap, const planner::LocalPathLimits& limits,
                 const std::filesystem::path& png, report::FigureMode figures) {
    report::Figure fig;
    const Eigen::Vector2d size = scene.floor_max - scene.floor_min;
    fig.width_px = 1200;
    fig.height_px = static_cast<int>(std::clamp(1200 * size.y() / size.x(), 400.0, 1100.0)) + 80;
    report::Panel p;
    p.title =
        fmt::format("{}: {} ({}), path {:.2f} m searched, {:.2f} shortcut, {:.2f} smoothed",
                    scene.name, planner::PlanStatusName(r.status), planner::PlannerKindName(r.kind),
                    r.raw_length_m, r.shortcut_length_m, r.smoothed_length_m);
    p.xlabel = "x (m)";
    p.ylabel = "y (m)";
    p.equal_axes = true;
    p.xrange = std::make_pair(scene.floor_min.x() - 0.2, scene.floor_max.x() + 0.2);
    p.yrange = std::make_pair(scene.floor_min.y() - 0.2, scene.floor_max.y() + 0.2);
    int id = 1;
    p.extra.push_back(fmt::format(
        "set object {} rect from {},{} to {},{} fs empty border rgb '#444444' lw 2", id++,
        scene.floor_min.x(), scene.floor_min.y(), scene.floor_max.x(), scene.floor_max.y()));
    for (const scene::Obstacle& o : scene.obstacles) {
        // The footprint as a polygon, shaded by height (darker = taller).
        const double c = std::cos(o.yaw_rad), s = std::sin(o.yaw_rad);
        std::string poly = fmt::format("set object {} polygon from", id++);
        const double hx = 0.5 * o.size.x(), hy = 0.5 * o.size.y();
        const double corners[5][2] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}, {-hx, -hy}};
        for (int k = 0; k < 5; ++k) {
            const double x = o.center.x() + c * corners[k][0] - s * corners[k][1];
            const double y = o.center.y() + s * corners[k][0] + c * corners[k][1];
            poly += fmt::format("{} {},{}", k ? " to" : "", x, y);
        }
        const double top = o.center.z() + 0.5 * o.size.z();
        const int grey = static_cast<int>(std::clamp(220 - 60 * top, 60.0, 220.0));
        p.extra.push_back(poly + fmt::format(" fs solid 0.7 fc rgb '#{:02x}{:02x}{:02x}' lw 0",
                                             grey, grey, grey));
    }
    if (roadmap) {
        report::Series edges;
        edges.title = fmt::format("roadmap ({} milestones, {} edges)", roadmap->milestones.size(),
                                  roadmap->edges.size());
        edges.color = "#c8c8c8";
        edges.line_width = 0.6;
        for (const planner::RoadmapEdge& e : roadmap->edges) {
            const auto& a = roadmap->milestones[static_cast<size_t>(e.a)];
            const auto& b = roadmap->milestones[static_cast<size_t>(e.b)];
            const planner::BezierCurve curve =
                planner::LocalPath(a.position, a.heading_rad, b.position, b.heading_rad, limits);
            for (int k = 0; k <= 8; ++k) {
                const Eigen::Vector2d q = curve.Point(k / 8.0);
                edges.x.push_back(q.x());
                edges.y.push_back(q.y());
            }
            edges.x.push_back(std::numeric_limits<double>::quiet_NaN());
            edges.y.push_back(std::numeric_limits<double>::quiet_NaN());
        }
        p.series.push_back(std::move(edges));
    }
    if (!r.raw.empty())
        p.series.push_back(CurveSeries(r.raw, limits, "searched path", "#e377c2", 1.5, "lines"));
    if (!r.shortcut.empty())
        p.series.push_back(
            CurveSeries(r.shortcut, limits, "detours removed", "#1f3fbf", 2.5, "lines"));
    if (!r.smoothed.empty())
        p.series.push_back(
            CurveSeries(r.smoothed, limits, "smoothed (Bezier)", "#2ca02c", 2.5, "lines dt 2"));
    report::Series ends;
    ends.title = "start / goal";
    ends.style = "points pt 7 ps 2";
    ends.color = "#000000";
    ends.x = {scene.start.x, scene.goal.x};
    ends.y = {scene.start.y, scene.goal.y};
    p.series.push_back(std::move(ends));
    fig.panels.push_back(std::move(p));
    report::RenderFigure(fig, png, figures);
}

void DrawHeights(const planner::PlanResult& r, const scene::Scene& scene,
                 const std::filesystem::path& png, report::FigureMode figures) {
    static const char* kColors[kNumBoxes] = {"#8c564b", "#ff7f0e", "#2ca02c", "#1f77b4", "#d62728"};
    static const char* kNames[kNumBoxes] = {"h1 feet", "h2 knees", "h3 pelvis", "h4 spine",
                                            "h5 head"};
    report::Figure fig;
    fig.width_px = 1100;
    fig.height_px = 480;
    report::Panel p;
    p.title = fmt::format("{}: heights of the five boxes along the path", scene.name);
    p.xlabel = "distance along the path (m)";
    p.ylabel = "height (m)";
    p.yrange = std::make_pair(0.0, 2.0);
    for (int b = 0; b < kNumBoxes; ++b) {
        report::Series s;
        s.title = kNames[b];
        s.color = kColors[b];
        s.line_width = 2;
        for (const auto& sample : r.samples) {
            s.x.push_back(sample.s_m);
            s.y.push_back(sample.heights[static_cast<size_t>(b)]);
        }
        p.series.push_back(std::move(s));
    }
    fig.panels.push_back(std::move(p));
    report::RenderFigure(fig, png, figures);
}

void WritePlanOutputs(const std::filesystem::path& dir, const planner::PlanResult& r,
                      const scene::Scene& scene, const planner::PlannerSettings& settings,
                      const Character& character, const planner::Roadmap* roadmap,
                      report::FigureMode figures) {
    std::filesystem::create_directories(dir);
    core::WriteFileAtomic(dir / "path.csv", PathCsv(r));
    core::WriteFileAtomic(dir / "plan.json",
                          PlanJson(r, scene, settings, character).dump(2) + "\n");
    report::PolyData path;
    std::vector<int> line;
    std::vector<double> hint, head, feet;
    for (const auto& s : r.samples) {
        line.push_back(static_cast<int>(path.points.size()));
        path.points.emplace_back(s.position.x(), s.position.y(), 0.0);
        hint.push_back(static_cast<double>(s.hint));
        feet.push_back(s.heights[planner::kFeet]);
        head.push_back(s.heights[kNumBoxes - 1]);
    }
    path.lines.push_back(line);
    path.point_scalars = {{"hint", hint}, {"h1_feet", feet}, {"h5_head", head}};
    report::WriteVtp(path, dir / "path.vtp");
    report::PolyData map;
    if (roadmap) {
        for (const auto& m : roadmap->milestones)
            map.points.emplace_back(m.position.x(), m.position.y(), 0.0);
        std::vector<double> length;
        for (const auto& e : roadmap->edges) {
            map.lines.push_back({e.a, e.b});
            length.push_back(e.length_m);
        }
        map.vertices = true;
        map.line_scalars = {{"length_m", length}};
    }
    report::WriteVtp(map, dir / "roadmap.vtp");
    DrawTopView(r, scene, roadmap, settings.limits, dir / "fig_top_view.png", figures);
    if (!r.samples.empty()) DrawHeights(r, scene, dir / "fig_box_heights.png", figures);
}

}  // namespace mocapnav::scenario
