#include "batch/batch_file.h"

#include <charconv>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/strict_yaml.h"
#include "render/frame_annotations.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace mocapnav::batch {
namespace {

// Poses on a strobe image: more would draw one over another.
constexpr int kMaxStrobePoses = 1000;

// Reads a 'render' map into `o` (only the keys present change it).
void ReadRender(const core::YamlValue& v, scenario::RenderOptions& o) {
    v.ExpectKeys({"camera",     "size",         "spp",           "video",  "strobe",
                  "frames",     "frame_step",   "variance",      "format", "color",
                  "show_boxes", "show_roadmap", "sun_angle_deg", "seed",   "contact_sheets",
                  "overlays",   "render_mode",  "denoise",       "body",   "cutaway"});
    if (v.Has("camera")) o.camera = v["camera"].AsString();
    if (v.Has("size")) {
        const auto s = v["size"].AsInts(2, {scene::kMinImageSide, scene::kMaxImageSide});
        o.size = std::array<int, 2>{s[0], s[1]};
    }
    if (v.Has("spp")) o.spp = v["spp"].AsInt({1, scene::kMaxSamplesPerPixel});
    v.Read("video", o.video);
    v.Read("strobe", o.strobe, {0, kMaxStrobePoses});
    v.Read("frames", o.frames);
    v.Read("contact_sheets", o.contact_sheets);
    if (v.Has("overlays")) {
        o.overlays = v["overlays"].AsStrings();
        try {
            render::ParseAnnotations(o.overlays, "", "overlays");
        } catch (const core::InputError& e) {
            v["overlays"].Fail(e.what());
        }
    }
    v.Read("frame_step", o.frame_step, {1});
    v.Read("variance", o.variance);
    v.Read("denoise", o.denoise);
    if (o.variance && o.denoise) v["denoise"].Fail("not with variance: choose one");
    if (v.Has("seed")) o.seed = static_cast<std::uint64_t>(v["seed"].AsInt64({0}));
    v.Read("format", o.format);
    if (o.format != "png" && o.format != "exr") v["format"].Fail("expected png or exr");
    v.Read("color", o.color);
    if (o.color != "behaviour" && o.color != "side") v["color"].Fail("expected behaviour or side");
    v.Read("body", o.body);
    if (o.body != "skinned" && o.body != "capsules") v["body"].Fail("expected skinned or capsules");
    v.Read("cutaway", o.cutaway);
    if (render::CutawayMode mode;
        !o.cutaway.empty() && !render::ParseCutawayMode(o.cutaway.c_str(), mode))
        v["cutaway"].Fail("expected auto, on or off");
    v.Read("show_boxes", o.boxes);
    v.Read("show_roadmap", o.roadmap);
    v.Read("render_mode", o.render_mode);
    if (render::RenderMode mode; !render::ParseRenderMode(o.render_mode, mode))
        v["render_mode"].Fail("expected cached or full");
    v.Read("sun_angle_deg", o.sun_angle_deg);
    if (o.sun_angle_deg < 0 || o.sun_angle_deg > 20)
        v["sun_angle_deg"].Fail("expected 0 to 20 degrees");
}

}  // namespace

BatchSpec LoadBatch(const std::filesystem::path& path) {
    const core::YamlValue root = core::YamlValue::LoadFile(path);
    root.ExpectKeys({"name", "description", "render", "skeleton", "scenarios"});
    BatchSpec b;
    b.file = path;
    b.name = root.Has("name") ? root["name"].AsString() : path.stem().string();
    root.Read("description", b.description);
    scenario::RenderOptions defaults;
    if (root.Has("render")) ReadRender(root["render"], defaults);
    // A skeleton file, relative to the batch file like the scenes.
    auto skeleton_of = [&](const core::YamlValue& v) {
        const std::filesystem::path f = path.parent_path() / v.AsString();
        if (!core::IsFile(f)) v.Fail(fmt::format("skeleton file not found: {}", f.string()));
        return f;
    };
    const std::filesystem::path skeleton =
        root.Has("skeleton") ? skeleton_of(root["skeleton"]) : std::filesystem::path();
    const auto items = root["scenarios"].Items();
    if (items.empty()) root["scenarios"].Fail("lists no scenario");
    std::set<std::string> names;
    b.scenarios.reserve(items.size());
    for (const core::YamlValue& item : items) {
        item.ExpectKeys({"scene", "name", "seed", "render", "skeleton"});
        ScenarioSpec s;
        s.scene_file = path.parent_path() / item["scene"].AsString();
        if (!core::IsFile(s.scene_file))
            item["scene"].Fail(fmt::format("scene file not found: {}", s.scene_file.string()));
        // The name is the scene file's stem unless given: cheap, and needs no parsing here,
        // so one broken scene file fails its scenario, not the whole batch.
        s.name = item.Has("name") ? item["name"].AsString() : s.scene_file.stem().string();
        if (s.name.empty() || s.name.find_first_of("/\\ ") != std::string::npos)
            item.Fail(fmt::format("scenario name '{}' must be a plain folder name", s.name));
        if (!names.insert(s.name).second)
            item.Fail(fmt::format("two scenarios are named '{}'; give one a 'name'", s.name));
        if (item.Has("seed")) s.seed = item["seed"].AsInt64({0});
        s.render = defaults;
        if (item.Has("render")) ReadRender(item["render"], s.render);
        s.skeleton = item.Has("skeleton") ? skeleton_of(item["skeleton"]) : skeleton;
        b.scenarios.push_back(std::move(s));
    }
    return b;
}

std::vector<const ScenarioSpec*> Shard(const std::vector<ScenarioSpec>& all, int index, int count) {
    std::vector<const ScenarioSpec*> out;
    for (size_t i = 0; i < all.size(); ++i) {
        if (static_cast<int>(i % static_cast<size_t>(count)) == index - 1) out.push_back(&all[i]);
    }
    return out;
}

void ParseShard(const std::string& text, int& index, int& count) {
    const size_t slash = text.find('/');
    bool ok = slash != std::string::npos;
    if (ok) {
        ok = std::from_chars(text.data(), text.data() + slash, index).ptr == text.data() + slash &&
             std::from_chars(text.data() + slash + 1, text.data() + text.size(), count).ptr ==
                 text.data() + text.size();
    }
    if (!ok || count < 1 || index < 1 || index > count)
        throw core::InputError(fmt::format("--shard {}: expected I/N with 1 <= I <= N", text));
}

}  // namespace mocapnav::batch
