// When a scenario is up to date: a fingerprint of everything it was made from.

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "batch/batch_runner.h"
#include "core/atomic_file.h"
#include "core/build_info.h"
#include "core/error.h"
#include "core/rng.h"
#include "scenario/scenario_metrics.h"

namespace mocapnav::batch {
namespace {

namespace fs = std::filesystem;

std::string RenderKey(const scenario::RenderOptions& r) {
    return fmt::format(
        "camera={} size={}x{} spp={} frames={}:{} write={} video={} format={} "
        "strobe={} roadmap={} boxes={} color={} seed={} sun={} step={} variance={} sheets={} "
        "overlays={} mode={} denoise={}",
        r.camera.value_or("-"), r.size ? (*r.size)[0] : 0, r.size ? (*r.size)[1] : 0,
        r.spp.value_or(0), r.first, r.last, r.frames, r.video, r.format, r.strobe, r.roadmap,
        r.boxes, r.color, r.seed ? static_cast<long>(*r.seed) : -1L, r.sun_angle_deg, r.frame_step,
        r.variance, r.contact_sheets, fmt::join(r.overlays, "+"), r.render_mode, r.denoise);
}

}  // namespace

bool UpToDate(const fs::path& dir, const std::string& fingerprint) {
    const fs::path metrics = dir / "metrics.json";
    if (!fs::exists(metrics)) return false;
    try {
        const auto j = nlohmann::json::parse(core::ReadFile(metrics));
        if (j.value("status", "") != "ok" || j.value("inputs_fingerprint", "") != fingerprint)
            return false;
        for (const auto& [key, file] : j.at("outputs").items()) {
            if (!fs::exists(dir / file.get<std::string>())) return false;
        }
        return true;
    } catch (const std::exception&) {
        return false;  // unreadable: redo it
    }
}

std::string ScenarioFingerprint(const ScenarioSpec& spec, const BatchOptions& o) {
    std::uint64_t h = core::HashString(scenario::kMetricsFormat);
    auto add = [&](std::string_view s) { h = core::HashCombine(h, core::HashString(s)); };
    auto add_file = [&](const fs::path& p) {
        add(p.filename().string());
        add(fs::exists(p) ? core::ReadFile(p) : std::string("<missing>"));
    };
    add_file(spec.scene_file);
    try {
        for (const auto& obstacle : scene::LoadScene(spec.scene_file).obstacles) {
            if (!obstacle.file.empty()) add_file(obstacle.file);
        }
    } catch (const core::InputError&) {
        add("<unreadable scene>");  // the run will fail and say why
    }
    // The Embree ISA changes the pixels within noise only, so it is not an input: a batch
    // rerun under another ISA reuses the frames (the record keeps the ISA that made them).
    // The renderer is: --render-mode overrides the file's as the worker applies it.
    scenario::RenderOptions render = spec.render;
    if (!o.render_mode.empty()) render.render_mode = o.render_mode;
    add(fmt::format("name={} seed={} render={} {}", spec.name, spec.seed.value_or(-1), o.render,
                    RenderKey(render)));
    const fs::path skeleton = o.skeleton.empty() ? spec.skeleton : o.skeleton;
    if (!skeleton.empty()) add_file(skeleton);
    add(o.config.empty() ? std::string("<paper database>") : core::ReadFile(o.config));
    try {
        for (const auto& [name, dir] : o.data.Folders()) add_file(dir / "MANIFEST.tsv");
    } catch (const core::InputError&) {
        add("<no data>");
    }
    add(core::ExecutableFingerprint());
    return fmt::format("{:016x}", h);
}

}  // namespace mocapnav::batch
