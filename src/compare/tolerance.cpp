#include "compare/tolerance.h"

#include <fmt/format.h>

#include "core/strict_yaml.h"

namespace mocapnav::compare {
namespace {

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
    v.ExpectKeys({"pixel_threshold", "fail_fraction", "psnr_db", "ssim", "perceptual_fraction",
                  "path_m", "joint_mm", "quality_relative", "stage_slowdown", "timing_floor_s",
                  "masks"});
    v.Read("pixel_threshold", t.pixel_threshold);
    if (t.pixel_threshold < 0 || t.pixel_threshold > 1)
        v["pixel_threshold"].Fail("expected 0 to 1 (of full scale)");
    ReadLevel(v, "fail_fraction", t.fail_fraction);
    ReadLevel(v, "psnr_db", t.psnr_db);
    ReadLevel(v, "ssim", t.ssim);
    ReadLevel(v, "perceptual_fraction", t.perceptual_fraction);
    ReadLevel(v, "path_m", t.path_m);
    ReadLevel(v, "joint_mm", t.joint_mm);
    ReadLevel(v, "quality_relative", t.quality_relative);
    ReadLevel(v, "stage_slowdown", t.stage_slowdown);
    v.Read("timing_floor_s", t.timing_floor_s);
    if (const auto masks = v.Find("masks")) {
        t.masks.clear();
        for (const core::YamlValue& m : masks->Items()) {
            const std::vector<double> r = m.AsDoubles(4);
            if (r[2] <= 0 || r[3] <= 0) m.Fail("expected [x, y, width, height] with a size");
            t.masks.push_back({static_cast<int>(r[0]), static_cast<int>(r[1]),
                               static_cast<int>(r[2]), static_cast<int>(r[3])});
        }
    }
}

}  // namespace

const char* Level::Judge(double value) const {
    const bool fails = higher_is_better ? value < fail : value > fail;
    const bool warns = higher_is_better ? value < warn : value > warn;
    return fails ? "fail" : warns ? "warn" : "pass";
}

const Tolerances& ToleranceFile::For(const std::string& scenario) const {
    const auto it = scenarios.find(scenario);
    return it == scenarios.end() ? defaults : it->second;
}

ToleranceFile LoadTolerances(const std::filesystem::path& path) {
    ToleranceFile f;
    f.file = path;
    const core::YamlValue root = core::YamlValue::LoadFile(path);
    root.ExpectKeys({"defaults", "scenarios"});
    if (const auto d = root.Find("defaults")) ReadTolerances(*d, f.defaults);
    if (const auto s = root.Find("scenarios")) {
        for (const std::string& name : s->Keys()) {
            Tolerances t = f.defaults;
            ReadTolerances((*s)[name], t);
            f.scenarios[name] = t;
        }
    }
    return f;
}

}  // namespace mocapnav::compare
