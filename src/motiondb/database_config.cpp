#include "motiondb/database_config.h"

#include <algorithm>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/json_number.h"
#include "core/strict_yaml.h"

namespace mocapnav::motiondb {
namespace {

// Bounds that keep a hostile file from asking for gigabytes: 100000 frames a height vector
// is 200 times the paper's m = 500.
constexpr int kMaxM = 100000;
constexpr int kMaxComponents = 1000;

}  // namespace

std::vector<std::string> DatabaseConfig::PaperClips() {
    // 6 walks (slow to fast), 3 runs, 6 jumps (in place and forward), 1 bend: 16 clips as in
    // the paper's Sec. 7. 02_06 is the only bend in the CMU selection (see the data README).
    return {"02_01", "07_01", "07_04", "08_04", "12_01", "08_06", "02_03", "09_01",
            "09_11", "01_01", "02_04", "13_11", "13_13", "16_01", "16_02", "02_06"};
}

bool DatabaseConfig::Selects(const std::string& collection, const std::string& clip,
                             const std::string& label) const {
    if (std::find(labels.begin(), labels.end(), label) == labels.end()) return false;
    if (collection != "cmu" && all_extra_clips) return true;
    return clips.empty() || std::find(clips.begin(), clips.end(), clip) != clips.end();
}

DatabaseConfig DatabaseConfig::FromYaml(const std::filesystem::path& path) {
    DatabaseConfig c;
    const core::YamlValue root = core::YamlValue::LoadFile(path);
    root.ExpectKeys({"labels", "clips", "all_extra_clips", "m", "centre", "reference", "components",
                     "variance_share", "neighbours", "behaviour_components", "reject_factor",
                     "cutting"});
    root.Read("labels", c.labels);
    root.Read("clips", c.clips);
    root.Read("all_extra_clips", c.all_extra_clips);
    root.Read("m", c.vector.m);
    if (c.vector.m < 2 || c.vector.m > kMaxM) root["m"].Fail(fmt::format("must be 2 to {}", kMaxM));
    if (auto centre = root.Find("centre")) {
        if (!ParseCentreRule(centre->AsString(), c.vector.centre)) {
            centre->Fail("expected none, highest-peak or largest-excursion");
        }
    }
    if (auto reference = root.Find("reference")) {
        if (!ParseHeightReference(reference->AsString(), c.vector.reference)) {
            reference->Fail("expected floor or ends-baseline");
        }
    }
    root.Read("components", c.components);
    if (c.components < 1 || c.components > kMaxComponents)
        root["components"].Fail(fmt::format("must be 1 to {}", kMaxComponents));
    root.Read("variance_share", c.variance_share);
    if (c.variance_share < 0 || c.variance_share > 1)
        root["variance_share"].Fail("must be between 0 and 1");
    root.Read("neighbours", c.neighbours);
    if (c.neighbours < 1) root["neighbours"].Fail("must be at least 1");
    root.Read("behaviour_components", c.behaviour_components);
    if (c.behaviour_components < 0 || c.behaviour_components > kMaxComponents)
        root["behaviour_components"].Fail(fmt::format("must be 0 to {}", kMaxComponents));
    root.Read("reject_factor", c.reject_factor);
    if (!(c.reject_factor > 0)) root["reject_factor"].Fail("must be above 0");
    if (auto cut = root.Find("cutting")) {
        cut->ExpectKeys({"window_s", "locomotion_step_s", "max_locomotion_windows",
                         "jump_feet_rise_m", "bend_head_drop_m", "bend_feet_max_m",
                         "min_event_gap_s"});
        cut->Read("window_s", c.cutting.window_s);
        cut->Read("locomotion_step_s", c.cutting.locomotion_step_s);
        cut->Read("max_locomotion_windows", c.cutting.max_locomotion_windows);
        cut->Read("jump_feet_rise_m", c.cutting.jump_feet_rise_m);
        cut->Read("bend_head_drop_m", c.cutting.bend_head_drop_m);
        cut->Read("bend_feet_max_m", c.cutting.bend_feet_max_m);
        cut->Read("min_event_gap_s", c.cutting.min_event_gap_s);
    }
    return c;
}

nlohmann::json DatabaseConfig::ToJson() const {
    return {{"labels", labels},
            {"clips", clips},
            {"all_extra_clips", all_extra_clips},
            {"m", vector.m},
            {"centre", std::string(CentreRuleName(vector.centre))},
            {"reference", std::string(HeightReferenceName(vector.reference))},
            {"components", components},
            {"variance_share", variance_share},
            {"neighbours", neighbours},
            {"behaviour_components", behaviour_components},
            {"reject_factor", reject_factor},
            {"cutting",
             {{"window_s", cutting.window_s},
              {"locomotion_step_s", cutting.locomotion_step_s},
              {"max_locomotion_windows", cutting.max_locomotion_windows},
              {"jump_feet_rise_m", cutting.jump_feet_rise_m},
              {"bend_head_drop_m", cutting.bend_head_drop_m},
              {"bend_feet_max_m", cutting.bend_feet_max_m},
              {"min_event_gap_s", cutting.min_event_gap_s}}}};
}

std::string DatabaseConfig::Problem() const {
    if (vector.m < 2 || vector.m > kMaxM)
        return fmt::format("m {}: expected 2 to {}", vector.m, kMaxM);
    if (components < 1 || components > kMaxComponents)
        return fmt::format("components {}: expected 1 to {}", components, kMaxComponents);
    if (!(variance_share >= 0 && variance_share <= 1))
        return fmt::format("variance_share {}: expected 0 to 1", variance_share);
    if (neighbours < 1) return fmt::format("neighbours {}: expected at least 1", neighbours);
    if (behaviour_components < 0 || behaviour_components > kMaxComponents)
        return fmt::format("behaviour_components {}: expected 0 to {}", behaviour_components,
                           kMaxComponents);
    if (!(reject_factor > 0))
        return fmt::format("reject_factor {}: expected above 0", reject_factor);
    if (labels.empty()) return "labels: expected at least one";
    return "";
}

DatabaseConfig DatabaseConfig::FromJson(const nlohmann::json& j, const std::string& file) {
    DatabaseConfig c;
    c.labels = j.at("labels").get<std::vector<std::string>>();
    c.clips = j.at("clips").get<std::vector<std::string>>();
    c.all_extra_clips = j.at("all_extra_clips").get<bool>();
    const auto whole = [&](const nlohmann::json& v, const char* key) {
        return core::JsonInteger<int>(v, {}, {file}, fmt::format("config {}", key));
    };
    c.vector.m = whole(j.at("m"), "m");
    const std::string centre = j.at("centre").get<std::string>();
    const std::string reference = j.at("reference").get<std::string>();
    if (!ParseCentreRule(centre, c.vector.centre))
        throw core::InputError({file}, fmt::format("config centre {}: unknown rule", centre));
    if (!ParseHeightReference(reference, c.vector.reference))
        throw core::InputError({file}, fmt::format("config reference {}: unknown", reference));
    c.components = whole(j.at("components"), "components");
    c.variance_share = j.at("variance_share").get<double>();
    c.neighbours = whole(j.at("neighbours"), "neighbours");
    // Databases written before the two-stage vote voted once: they keep doing so.
    c.behaviour_components = j.contains("behaviour_components")
                                 ? whole(j.at("behaviour_components"), "behaviour_components")
                                 : 0;
    c.reject_factor = j.at("reject_factor").get<double>();
    const auto& cut = j.at("cutting");
    c.cutting.window_s = cut.at("window_s").get<double>();
    c.cutting.locomotion_step_s = cut.at("locomotion_step_s").get<double>();
    c.cutting.max_locomotion_windows =
        whole(cut.at("max_locomotion_windows"), "cutting.max_locomotion_windows");
    c.cutting.jump_feet_rise_m = cut.at("jump_feet_rise_m").get<double>();
    c.cutting.bend_head_drop_m = cut.at("bend_head_drop_m").get<double>();
    c.cutting.bend_feet_max_m = cut.at("bend_feet_max_m").get<double>();
    c.cutting.min_event_gap_s = cut.at("min_event_gap_s").get<double>();
    if (const std::string problem = c.Problem(); !problem.empty())
        throw core::InputError({file}, "config " + problem);
    return c;
}

}  // namespace mocapnav::motiondb
