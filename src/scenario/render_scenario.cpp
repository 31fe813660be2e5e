#include "scenario/render_scenario.h"

#include <charconv>
#include <map>
#include <mutex>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/checked_number.h"
#include "core/error.h"
#include "core/json_number.h"
#include "mocap/body_parts.h"
#include "mocap/bvh.h"
#include "mocap/forward_kinematics.h"
#include "render/mannequin.h"
#include "report/vtk_export.h"
#include "scenario/character_model.h"

namespace mocapnav::scenario {
namespace {

namespace fs = std::filesystem;
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

nlohmann::json ReadJson(const fs::path& path) {
    try {
        return nlohmann::json::parse(core::ReadFile(path));
    } catch (const nlohmann::json::exception& e) {
        throw core::InputError({path.string()}, fmt::format("not valid JSON: {}", e.what()));
    }
}

// Labels per index from segments' [first, last] ranges under `key`.
std::vector<std::string> LabelsFrom(const nlohmann::json& segments, const char* key, size_t n,
                                    const core::SourceLocation& where) {
    std::vector<std::string> labels(n, "walk");
    for (const auto& s : segments) {
        const auto index = [&](int i) {
            return core::JsonInteger<int>(s.at(key).at(i), {}, where,
                                          fmt::format("a segment's {}", key));
        };
        const int first = index(0), last = index(1);
        for (int i = std::max(0, first); i <= last && i < static_cast<int>(n); ++i)
            labels[static_cast<size_t>(i)] = s.at("label").get<std::string>();
    }
    return labels;
}

std::vector<planner::PathSample> ReadPathCsv(const fs::path& path) {
    std::istringstream in(core::ReadFile(path));
    std::string line;
    std::vector<planner::PathSample> out;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        if (number == 1 || line.empty()) continue;  // header
        std::vector<std::string> cells;
        std::stringstream row(line);
        for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
        if (cells.size() != 10) {
            throw core::InputError({path.string(), number},
                                   fmt::format("expected 10 columns, found {}", cells.size()));
        }
        double v[9];
        for (int k = 0; k < 9; ++k) {
            const std::string& c = cells[static_cast<size_t>(k)];
            const auto [end, ec] = std::from_chars(c.data(), c.data() + c.size(), v[k]);
            if (ec != std::errc() || end != c.data() + c.size()) {
                throw core::InputError({path.string(), number, k + 1},
                                       fmt::format("'{}' is not a number", c));
            }
        }
        planner::PathSample s;
        s.t_s = v[0];
        s.position = {v[1], v[2]};
        s.heading_rad = v[3] * kDegToRad;
        for (int k = 0; k < planner::kNumBoxes; ++k) s.heights[static_cast<size_t>(k)] = v[4 + k];
        out.push_back(s);
    }
    return out;
}

}  // namespace

std::shared_ptr<const render::EmbreeDevice> SharedDevice(render::EmbreeIsa isa) {
    static std::mutex mutex;
    static std::map<render::EmbreeIsa, std::shared_ptr<const render::EmbreeDevice>> devices;
    const std::lock_guard<std::mutex> lock(mutex);
    auto& device = devices[isa];
    if (!device) device = std::make_shared<render::EmbreeDevice>(isa);
    return device;
}

namespace {

render::Rgb BoxColor(int box) {
    static const render::Rgb kColors[planner::kNumBoxes] = {{0.9f, 0.6f, 0.1f},
                                                            {0.2f, 0.7f, 0.3f},
                                                            {0.2f, 0.4f, 0.9f},
                                                            {0.7f, 0.2f, 0.8f},
                                                            {0.9f, 0.9f, 0.2f}};
    return kColors[box];
}

// A contact sheet for every change of behaviour label: transitions/NN_from-to.png.
void RenderTransitions(render::RenderWorld& world, const render::CharacterMotion& motion,
                       const render::SequenceSettings& s, const std::vector<std::string>& labels,
                       const std::filesystem::path& dir, render::SequenceReport& report) {
    int k = 0;
    for (size_t f = 1; f < labels.size(); ++f) {
        if (labels[f] == labels[f - 1]) continue;
        const std::filesystem::path name =
            std::filesystem::path("transitions") /
            fmt::format("{:02d}_{}-{}.png", ++k, labels[f - 1], labels[f]);
        std::filesystem::create_directories(dir / "transitions");
        render::RenderContactSheet(world, motion, s, static_cast<int>(f), dir / name);
        report.contact_sheets.push_back(name);
    }
}

}  // namespace

namespace {

// The five boxes' extents as plan.json records them, when it does.
std::optional<std::array<planner::BoxParams, planner::kNumBoxes>> ReadBoxes(const fs::path& plan) {
    if (!fs::exists(plan)) return std::nullopt;
    const nlohmann::json pj = ReadJson(plan);
    if (!pj.contains("boxes") || pj["boxes"].size() != planner::kNumBoxes) return std::nullopt;
    std::array<planner::BoxParams, planner::kNumBoxes> boxes;
    for (int k = 0; k < planner::kNumBoxes; ++k) {
        const auto& b = pj["boxes"][static_cast<size_t>(k)];
        boxes[static_cast<size_t>(k)].below_m = b.at("below_m").get<double>();
        boxes[static_cast<size_t>(k)].above_m = b.at("above_m").get<double>();
        boxes[static_cast<size_t>(k)].half_depth_m = b.at("half_depth_m").get<double>();
        boxes[static_cast<size_t>(k)].half_width_m = b.at("half_width_m").get<double>();
    }
    return boxes;
}

// The roadmap's edges as floor polylines.
std::vector<render::FloorPolyline> ReadRoadmapLines(const fs::path& vtp) {
    std::vector<render::FloorPolyline> out;
    const report::PolyData map = report::ReadVtp(vtp);
    for (const auto& line : map.lines) {
        render::FloorPolyline l;
        for (int i : line) l.push_back(map.points[static_cast<size_t>(i)].head<2>().cast<float>());
        out.push_back(std::move(l));
    }
    return out;
}

}  // namespace

RenderInputs LoadRenderInputs(const fs::path& motion_bvh, double unit_to_m) {
    RenderInputs in;
    const fs::path dir = motion_bvh.parent_path();
    nlohmann::json motion_json;
    const fs::path mj = dir / "motion.json";
    if (fs::exists(mj)) {
        motion_json = ReadJson(mj);
        if (unit_to_m <= 0 && motion_json.contains("bvh_unit_to_m"))
            unit_to_m = motion_json["bvh_unit_to_m"].get<double>();
    }
    if (unit_to_m <= 0) {
        throw core::InputError({motion_bvh.string()},
                               fmt::format("the length unit of this BVH file is unknown: {} is "
                                           "missing or has no bvh_unit_to_m; give --unit-to-m",
                                           mj.string()));
    }
    in.motion = mocap::ClipFromDocument(mocap::ReadBvhFile(motion_bvh), motion_bvh.stem().string(),
                                        unit_to_m);
    if (motion_json.is_object() && motion_json.value("bvh_up_axis", "y") == "z")
        in.motion.up_axis = 2;
    try {
        if (motion_json.contains("segments")) {
            in.frame_labels =
                LabelsFrom(motion_json["segments"], "frames",
                           static_cast<size_t>(in.motion.num_frames()), {mj.string()});
        }
        if (fs::exists(dir / "path.csv")) {
            in.path = ReadPathCsv(dir / "path.csv");
            if (motion_json.contains("segments"))
                in.path_labels = LabelsFrom(motion_json["segments"], "path_frames", in.path.size(),
                                            {mj.string()});
        }
        in.boxes = ReadBoxes(dir / "plan.json");
    } catch (const nlohmann::json::exception& e) {
        throw core::InputError({dir.string()},
                               fmt::format("motion.json or plan.json lacks a field: {}", e.what()));
    }
    if (fs::exists(dir / "roadmap.vtp")) in.roadmap = ReadRoadmapLines(dir / "roadmap.vtp");
    return in;
}

void ParseFrameRange(const std::string& text, int& first, int& last) {
    const size_t colon = text.find(':');
    if (colon == std::string::npos) {
        throw core::InputError(
            fmt::format("--frames {}: expected A:B (either may be empty)", text));
    }
    auto number = [&](const std::string& s, int fallback) {
        if (s.empty()) return fallback;
        return core::ParseInteger<int>(s, {0}, {"--frames " + text}, "a frame number");
    };
    first = number(text.substr(0, colon), 0);
    last = number(text.substr(colon + 1), -1);
    if (last >= 0 && last < first)
        throw core::InputError(
            fmt::format("--frames {}: the last frame comes before the first", text));
}

std::array<int, 2> ParseImageSize(const std::string& text) {
    const size_t x = text.find('x');
    if (x == std::string::npos)
        throw core::InputError(fmt::format("--size {}: expected WxH, {} to {} pixels a side", text,
                                           scene::kMinImageSide, scene::kMaxImageSide));
    const core::IntRange<int> side{scene::kMinImageSide, scene::kMaxImageSide};
    const core::SourceLocation where{"--size " + text};
    return {core::ParseInteger<int>(text.substr(0, x), side, where, "width"),
            core::ParseInteger<int>(text.substr(x + 1), side, where, "height")};
}

namespace {

// The camera, the image size, samples, seed, render mode and sun: options over the scene's.
void ReadImageOptions(const scene::Scene& scene, const RenderOptions& o,
                      render::SequenceSettings& s) {
    const std::string camera = o.camera.value_or(scene.render.camera.value_or("side"));
    if (!render::ParseCameraKind(camera, s.camera)) {
        const std::string where = o.camera ? "--camera" : scene.file.string() + ": render.camera";
        throw core::InputError(
            fmt::format("{} {}: expected side, follow, top, three-quarter or demo", where, camera));
    }
    const std::array<int, 2> size =
        o.size.value_or(scene.render.size.value_or(std::array<int, 2>{1280, 720}));
    s.image.width = size[0];
    s.image.height = size[1];
    s.image.spp = o.spp.value_or(scene.render.spp.value_or(4));
    if (!scene::ValidSamplesPerPixel(s.image.spp))
        throw core::InputError(
            fmt::format("spp {}: expected 1 to {}", s.image.spp, scene::kMaxSamplesPerPixel));
    s.image.seed = o.seed.value_or(scene.seed);
    if (!render::ParseRenderMode(o.render_mode, s.image.mode))
        throw core::InputError(
            fmt::format("--render-mode {}: expected cached or full", o.render_mode));
    if (o.sun_angle_deg < 0 || o.sun_angle_deg > 20)
        throw core::InputError(fmt::format("sun angle {} deg: expected 0 to 20", o.sun_angle_deg));
    s.image.lighting.sun_angle_deg = static_cast<float>(o.sun_angle_deg);
    s.image.denoise = o.denoise;
}

// --cutaway, when given.
std::optional<render::CutawayMode> CutawayOf(const RenderOptions& o) {
    if (o.cutaway.empty()) return std::nullopt;
    render::CutawayMode mode;
    if (!render::ParseCutawayMode(o.cutaway.c_str(), mode))
        throw core::InputError(fmt::format("--cutaway {}: expected auto, on or off", o.cutaway));
    return mode;
}

// Whether to write variance images: not with denoising, and only from 2 samples a pixel.
bool Variance(const RenderOptions& o, int spp) {
    if (o.variance && o.denoise)
        throw core::InputError(
            "variance images and denoising: a denoised pixel's error is not "
            "its samples' spread; choose one");
    if (o.variance && spp < 2)
        throw core::InputError(
            fmt::format("variance images need 2 or more samples a pixel (spp is {})", spp));
    return o.variance;
}

// The frames, what is written of them and how they are annotated.
void ReadOutputOptions(const scene::Scene& scene, const RenderOptions& o,
                       render::SequenceSettings& s) {
    s.first = o.first;
    s.last = o.last;
    if (o.frame_step < 1 || o.frame_step > 100000)
        throw core::InputError(fmt::format("frame step {}: expected 1 or more", o.frame_step));
    s.step = o.frame_step;
    s.variance = Variance(o, s.image.spp);
    s.annotations = render::ParseAnnotations(o.overlays, scene.name, "overlays");
    if (s.annotations.name || s.annotations.label) render::CaptionFont();  // fails before rendering
    s.write_frames = o.frames;
    s.video = o.video;
    s.strobe = o.strobe;
    if (o.format != "png" && o.format != "exr")
        throw core::InputError(fmt::format("--format {}: expected png or exr", o.format));
    s.frame_format = o.format;
    if (o.color != "behaviour" && o.color != "side")
        throw core::InputError(fmt::format("--color {}: expected behaviour or side", o.color));
    s.color_by_behaviour = o.color == "behaviour";
    s.cutaway = CutawayOf(o);
    if (s.video && (s.image.width % 2 || s.image.height % 2)) {
        throw core::InputError(
            fmt::format("size {}x{}: a video needs even width and height (yuv420p)", s.image.width,
                        s.image.height));
    }
}

// The path sample nearest the root in every frame, searched forward from the last.
std::vector<int> NearestPathSamples(const std::vector<planner::PathSample>& path,
                                    const mocap::JointPositions& joints) {
    std::vector<int> nearest;
    int k = 0;
    for (int f = 0; f < joints.num_frames(); ++f) {
        const Eigen::Vector2d root = joints.At(f, 0).head<2>();
        auto dist = [&](int i) { return (path[static_cast<size_t>(i)].position - root).norm(); };
        const int window = std::min(static_cast<int>(path.size()) - 1, k + 30);
        int best = k;
        for (int i = k; i <= window; ++i) best = dist(i) < dist(best) ? i : best;
        nearest.push_back(k = best);
    }
    return nearest;
}

// The five boxes of the reduced model at path sample `p`, as wire boxes.
void AppendBoxes(const planner::PathSample& p,
                 const std::array<planner::BoxParams, planner::kNumBoxes>& boxes,
                 render::DynamicShapes& out) {
    for (int b = 0; b < planner::kNumBoxes; ++b) {
        const planner::BoxParams& bp = boxes[static_cast<size_t>(b)];
        const double h = p.heights[static_cast<size_t>(b)];
        const double lo = h - bp.below_m, hi = h + bp.above_m;
        render::AppendWireBox(
            Eigen::Vector3f(static_cast<float>(p.position.x()), static_cast<float>(p.position.y()),
                            static_cast<float>(0.5 * (lo + hi))),
            Eigen::Vector3f(static_cast<float>(2 * bp.half_depth_m),
                            static_cast<float>(2 * bp.half_width_m), static_cast<float>(hi - lo)),
            static_cast<float>(p.heading_rad), 0.008f, BoxColor(b), out);
    }
}

// The top of the motion (the highest joint of any frame), metres.
float MotionTop(const mocap::JointPositions& joints) {
    float top = 0;
    for (int f = 0; f < joints.num_frames(); ++f) {
        for (int j = 0; j < joints.num_joints(); ++j)
            top = std::max(top, static_cast<float>(joints.Height(f, j)));
    }
    return top;
}

// What the camera frames: the path, the obstacles and the motion's top; the travel's direction.
void FrameScene(const scene::Scene& scene, const render::PathOverlay* path,
                const mocap::JointPositions& joints, render::Framing& f) {
    f.bounds = render::FramingBounds(scene, path, MotionTop(joints) + 0.15f);
    for (const scene::Obstacle& ob : scene.obstacles)
        f.obstacles.emplace_back(ob.mesh.Min().cast<float>(), ob.mesh.Max().cast<float>());
    f.travel = Eigen::Vector2f(static_cast<float>(scene.goal.x - scene.start.x),
                               static_cast<float>(scene.goal.y - scene.start.y));
}

BodyKind BodyOf(const RenderOptions& o) {
    BodyKind body = BodyKind::kSkinned;
    if (!ParseBodyKind(o.body, body))
        throw core::InputError(fmt::format("--body {}: expected skinned or capsules", o.body));
    return body;
}

}  // namespace

render::SequenceSettings SequenceSettingsFor(const scene::Scene& scene, const RenderOptions& o) {
    render::SequenceSettings s;
    ReadImageOptions(scene, o, s);
    ReadOutputOptions(scene, o, s);
    return s;
}

render::SequenceReport RenderScenario(const scene::Scene& scene, const RenderInputs& in,
                                      const RenderOptions& o, const fs::path& dir,
                                      const render::ProgressFn& progress) {
    render::SequenceSettings s = SequenceSettingsFor(scene, o);
    if (in.motion.num_frames() == 0) throw core::InputError("the motion has no frames");
    s.video_settings.fps = in.motion.fps() / s.step;

    const mocap::BodyPartMap parts = mocap::MapBodyParts(*in.motion.skeleton, in.motion.name);
    const mocap::JointPositions joints = mocap::ComputeJointPositions(in.motion);
    const CharacterModel character(in.motion, parts, joints, BodyOf(o));

    render::PathOverlay overlay;
    for (const auto& p : in.path) overlay.points.push_back(p.position.cast<float>());
    overlay.labels = in.path_labels;
    const render::EmbreeIsa isa = render::ResolveIsa(o.embree_isa);
    render::RenderWorld world(
        SharedDevice(isa),
        render::BuildStaticWorld(scene, &overlay, o.roadmap ? &in.roadmap : nullptr));
    FrameScene(scene, in.path.empty() ? nullptr : &overlay, joints, s.framing);

    render::CharacterMotion motion;
    motion.pose = character.PoseFn();
    motion.joints = &joints;
    motion.fps = in.motion.fps();
    motion.frame_labels = in.frame_labels;
    std::vector<int> nearest;
    if (o.boxes && in.boxes && !in.path.empty()) {
        nearest = NearestPathSamples(in.path, joints);
        motion.overlays = [&](int frame, render::DynamicShapes& out) {
            AppendBoxes(in.path[static_cast<size_t>(nearest[static_cast<size_t>(frame)])],
                        *in.boxes, out);
        };
    }
    render::SequenceReport report = render::RenderSequence(world, motion, s, dir, progress);
    report.body = character.Describe();
    report.embree_isa = render::IsaName(isa);
    if (o.contact_sheets) RenderTransitions(world, motion, s, in.frame_labels, dir, report);
    return report;
}

}  // namespace mocapnav::scenario
