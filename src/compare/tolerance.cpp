#include "compare/tolerance.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/strict_yaml.h"

namespace mocapnav::compare {
namespace {

// A mask's corner and sides, in pixels: larger than any image mocapnav renders.
constexpr int kMaxMaskPixels = 1 << 16;

void ReadLevel(const core::YamlValue& parent, const char* key, Level& level) {
    const auto v = parent.Find(key);
    if (!v) return;
    v->ExpectKeys({"warn", "fail"});
    v->Read("warn", level.warn);
    v->Read("fail", level.fail);
    const bool ordered =
        level.higher_is_better ? level.warn >= level.fail : level.warn <= level.fail;
    if (!ordered)
        v->Fail(level.higher_is_better ? "warn must not be below fail (higher is better)"
                                       : "warn must not be above fail");
}

void ReadTolerances(const core::YamlValue& v, Tolerances& t) {
    v.ExpectKeys({"pixel_threshold", "fail_fraction", "psnr_db", "ssim", "flip", "path_m",
                  "joint_mm", "quality_relative", "stage_slowdown", "timing_floor_s", "noise",
                  "masks"});
    v.Read("pixel_threshold", t.pixel_threshold);
    if (t.pixel_threshold < 0 || t.pixel_threshold > 1)
        v["pixel_threshold"].Fail("expected 0 to 1 (of full scale)");
    ReadLevel(v, "fail_fraction", t.fail_fraction);
    ReadLevel(v, "psnr_db", t.psnr_db);
    ReadLevel(v, "ssim", t.ssim);
    ReadLevel(v, "flip", t.flip);
    ReadLevel(v, "path_m", t.path_m);
    ReadLevel(v, "joint_mm", t.joint_mm);
    ReadLevel(v, "quality_relative", t.quality_relative);
    ReadLevel(v, "stage_slowdown", t.stage_slowdown);
    v.Read("timing_floor_s", t.timing_floor_s);
    if (const auto n = v.Find("noise")) {
        n->ExpectKeys({"mode", "alpha", "pool_radius", "significant_fraction"});
        n->Read("mode", t.noise.mode);
        if (t.noise.mode != "auto" && t.noise.mode != "on" && t.noise.mode != "off")
            (*n)["mode"].Fail("expected auto, on or off");
        n->Read("alpha", t.noise.test.alpha);
        if (!(t.noise.test.alpha > 0 && t.noise.test.alpha < 1))
            (*n)["alpha"].Fail("expected a probability between 0 and 1");
        n->Read("pool_radius", t.noise.test.pool_radius, {0, 8});
        ReadLevel(*n, "significant_fraction", t.noise.significant_fraction);
    }
    if (const auto masks = v.Find("masks")) {
        t.masks.clear();
        for (const core::YamlValue& m : masks->Items()) {
            const std::vector<int> r = m.AsInts(4, {0, kMaxMaskPixels});
            if (r[2] <= 0 || r[3] <= 0) m.Fail("expected [x, y, width, height] with a size");
            t.masks.push_back({r[0], r[1], r[2], r[3]});
        }
    }
}

}  // namespace

const char* Level::Judge(double value) const {
    const bool fails = higher_is_better ? value < fail : value > fail;
    const bool warns = higher_is_better ? value < warn : value > warn;
    return fails ? "fail" : warns ? "warn" : "pass";
}

bool PlatformOverride::Matches(const std::string& scenario, const Platform& p) const {
    if (!isa.empty() && isa != p.isa) return false;
    if (!machine.empty() && machine != p.machine) return false;
    return scenarios.empty() ||
           std::find(scenarios.begin(), scenarios.end(), scenario) != scenarios.end();
}

Tolerances ToleranceFile::For(const std::string& scenario, const Platform& platform) const {
    const auto it = scenarios.find(scenario);
    Tolerances t = it == scenarios.end() ? defaults : it->second;
    for (const PlatformOverride& o : overrides)
        if (o.Matches(scenario, platform)) o.apply(t);
    return t;
}

ToleranceFile LoadTolerances(const std::filesystem::path& path) {
    ToleranceFile f;
    f.file = path;
    const core::YamlValue root = core::YamlValue::LoadFile(path);
    root.ExpectKeys({"defaults", "scenarios", "overrides"});
    if (const auto d = root.Find("defaults")) ReadTolerances(*d, f.defaults);
    if (const auto s = root.Find("scenarios")) {
        for (const std::string& name : s->Keys()) {
            Tolerances t = f.defaults;
            ReadTolerances((*s)[name], t);
            f.scenarios[name] = t;
        }
    }
    if (const auto list = root.Find("overrides")) {
        for (const core::YamlValue& item : list->Items()) {
            item.ExpectKeys({"isa", "machine", "scenarios", "set"});
            PlatformOverride o;
            item.Read("isa", o.isa);
            item.Read("machine", o.machine);
            item.Read("scenarios", o.scenarios);
            if (o.isa.empty() && o.machine.empty())
                item.Fail("an override needs an isa or a machine to apply on");
            const core::YamlValue set = item["set"];
            Tolerances check = f.defaults;
            ReadTolerances(set, check);  // errors now, not when a platform first matches
            o.apply = [set](Tolerances& t) { ReadTolerances(set, t); };
            f.overrides.push_back(std::move(o));
        }
    }
    return f;
}

}  // namespace mocapnav::compare
