// When a scenario is up to date: a fingerprint of everything it was made from.

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "batch/batch_runner.h"
#include "core/atomic_file.h"
#include "core/build_info.h"
#include "core/error.h"
#include "core/rng.h"
#include "core/scenario_status.h"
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

// Hashes strings and files into one fingerprint.
class Fingerprint {
  public:
    explicit Fingerprint(std::string_view start) : h_(core::HashString(start)) {}
    void Add(std::string_view s) { h_ = core::HashCombine(h_, core::HashString(s)); }
    void AddFile(const fs::path& p) {
        Add(p.filename().string());
        Add(fs::exists(p) ? core::ReadFile(p) : std::string("<missing>"));
    }
    std::string Hex() const { return fmt::format("{:016x}", h_); }

  private:
    std::uint64_t h_;
};

}  // namespace

bool UpToDate(const fs::path& dir, const std::string& fingerprint) {
    const fs::path metrics = dir / "metrics.json";
    if (!fs::exists(metrics)) return false;
    try {
        const auto j = nlohmann::json::parse(core::ReadFile(metrics));
        if (core::ReadScenarioStatus(j.value("status", "")) != core::ScenarioStatus::kOk ||
            j.value("inputs_fingerprint", "") != fingerprint)
            return false;
        for (const auto& [key, file] : j.at("outputs").items()) {
            if (!fs::exists(dir / file.get<std::string>())) return false;
        }
        return true;
    } catch (const std::exception&) {
        return false;  // unreadable: redo it
    }
}

std::string BatchInputsFingerprint(const BatchOptions& o) {
    Fingerprint f(scenario::kMetricsFormat);
    f.Add(o.config.empty() ? std::string("<paper database>") : core::ReadFile(o.config));
    try {
        for (const auto& [name, dir] : o.data.Folders()) f.AddFile(dir / "MANIFEST.tsv");
    } catch (const core::InputError&) {
        f.Add("<no data>");
    }
    f.Add(core::ExecutableFingerprint());
    return f.Hex();
}

std::string ScenarioFingerprint(const ScenarioSpec& spec, const BatchOptions& o,
                                const std::string& batch_inputs) {
    Fingerprint f(batch_inputs);
    f.AddFile(spec.scene_file);
    try {
        for (const auto& obstacle : scene::LoadScene(spec.scene_file).obstacles) {
            if (!obstacle.file.empty()) f.AddFile(obstacle.file);
        }
    } catch (const core::InputError&) {
        f.Add("<unreadable scene>");  // the run will fail and say why
    }
    // The Embree ISA changes the pixels within noise only, so it is not an input: a batch
    // rerun under another ISA reuses the frames (the record keeps the ISA that made them).
    // The renderer is: --render-mode overrides the file's as the worker applies it.
    scenario::RenderOptions render = spec.render;
    if (!o.render_mode.empty()) render.render_mode = o.render_mode;
    f.Add(fmt::format("name={} seed={} render={} {}", spec.name, spec.seed.value_or(-1), o.render,
                      RenderKey(render)));
    const fs::path skeleton = o.skeleton.empty() ? spec.skeleton : o.skeleton;
    if (!skeleton.empty()) f.AddFile(skeleton);
    return f.Hex();
}

}  // namespace mocapnav::batch
