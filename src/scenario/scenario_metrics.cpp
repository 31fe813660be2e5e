#include "scenario/scenario_metrics.h"

#include <ctime>

#include <fmt/format.h>

#include "core/build_info.h"
#include "motiondb/behaviour.h"
#include "motiondb/motion_example.h"

namespace mocapnav::scenario {
namespace {

nlohmann::json Stages(const core::StageTimes& t) {
    nlohmann::json j = nlohmann::json::object();
    for (int s = 0; s < core::kStageCount; ++s) {
        const auto stage = static_cast<core::Stage>(s);
        j[std::string(core::StageName(stage))] = t.Seconds(stage);
    }
    return j;
}

std::string NowUtc() {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buffer[32];
    std::strftime(buffer, sizeof(buffer), "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buffer;
}

nlohmann::json Common(const ScenarioContext& c) {
    return {{"format", kMetricsFormat},
            {"name", c.name},
            {"batch", c.batch},
            {"batch_index", c.index},
            {"scene_file", c.scene_file},
            {"seed", c.seed},
            {"repro", c.repro},
            {"inputs_fingerprint", c.fingerprint},
            {"data", c.data},
            {"wall_s", c.wall_s},
            {"shared_build_s", c.shared_build ? Stages(*c.shared_build) : nlohmann::json::object()},
            {"machine", MachineJson(c.jobs)},
            {"finished_utc", NowUtc()}};
}

bool Lowering(const std::string& l) { return motiondb::IsLowering(motiondb::BehaviourOf(l)); }

// Whether actual[a...] is what expected[e...] asks, with the freedoms BehavioursMatch allows.
bool MatchFrom(const std::vector<std::string>& actual, size_t a,
               const std::vector<std::string>& expected, size_t e) {
    if (e == expected.size()) return a == actual.size();
    if (a < actual.size() && actual[a] == expected[e] && MatchFrom(actual, a + 1, expected, e + 1))
        return true;
    if (e > 0 && e + 1 < expected.size() && motiondb::IsGait(expected[e]) &&
        MatchFrom(actual, a, expected, e + 1))
        return true;
    // Lowerings in a row, one crawl (or one bend, when none of them is a crawl) under all.
    if (a >= actual.size() || !Lowering(expected[e])) return false;
    bool crawl = motiondb::BehaviourOf(expected[e]) == motiondb::Behaviour::kCrawl;
    for (size_t j = e + 2;
         j < expected.size() && motiondb::IsGait(expected[j - 1]) && Lowering(expected[j]);
         j += 2) {
        crawl = crawl || motiondb::BehaviourOf(expected[j]) == motiondb::Behaviour::kCrawl;
        if (actual[a] == (crawl ? "crawl" : "bend") && MatchFrom(actual, a + 1, expected, j + 1))
            return true;
    }
    return false;
}

}  // namespace

bool BehavioursMatch(const std::vector<std::string>& actual,
                     const std::vector<std::string>& expected) {
    return !expected.empty() && MatchFrom(actual, 0, expected, 0);
}

nlohmann::json MachineJson(int jobs) {
    return {{"cpu", core::CpuModel()},
            {"hardware_threads", core::HardwareThreads()},
            {"build_type", core::BuildType()},
            {"git_revision", core::kGitRevision},
            {"jobs", jobs}};
}

namespace {

// How the plan went: the planner, its status and times, and the roadmap's counts.
void AddPlanning(const ScenarioResult& r, nlohmann::json& j) {
    const planner::PlanResult& p = r.plan;
    j["planning"] = {{"planner", std::string(planner::PlannerKindName(p.kind))},
                     {"status", std::string(planner::PlanStatusName(p.status))},
                     {"solved", p.solved()},
                     {"roadmap_loaded", p.roadmap_loaded},
                     {"plain_sight", p.plain_sight},
                     {"grown_from_milestones", p.grown_from_milestones},
                     {"learning_s", p.learning.seconds},
                     {"query_s", p.query.seconds},
                     {"smoothing_s", p.smoothing.seconds},
                     {"path_length_m", p.smoothed_length_m},
                     {"raw_length_m", p.raw_length_m}};
    j["counts"] = {{"milestones", p.learning.milestones},
                   {"edges", p.learning.edges},
                   {"components", p.learning.components},
                   {"chainmail_repairs", p.learning.repaired_samples},
                   {"local_path_checks", p.learning.curve_checks},
                   {"collision_checks", p.learning.collision_tests},
                   {"path_samples", p.samples.size()},
                   {"segments", r.segments.size()},
                   {"frames", r.motion.frames.size()}};
}

nlohmann::json SegmentsJson(const std::vector<segment::ClassifiedSegment>& segments) {
    nlohmann::json segs = nlohmann::json::array();
    for (const auto& s : segments) {
        segs.push_back({{"label", s.label},
                        {"path_frames", {s.range.first, s.range.last}},
                        {"event", s.range.event},
                        {"distance", s.classification.distance},
                        {"confidence", s.classification.confidence},
                        {"beyond_reject_distance", s.beyond_reject}});
    }
    return segs;
}

// What the report shows of synthesis.json: quality, comparisons, the targets (the report reads
// them here) and how the crawl rests on the floor.
void AddSynthesis(const nlohmann::json& synthesis, nlohmann::json& j) {
    if (synthesis.is_null()) return;
    j["quality"] = synthesis.value("quality", nlohmann::json::object());
    j["comparisons"] = synthesis.value("comparisons", nlohmann::json::object());
    j["targets"] = synthesis.value("targets", nlohmann::json::object());
    const auto& b = synthesis.value("behaviours", nlohmann::json::object());
    if (b.contains("crawl") && b["crawl"].contains("support"))
        j["crawl_support"] = b["crawl"]["support"];
}

// The scenario's output files by kind, and the render's record.
void AddOutputs(const ScenarioResult& r, nlohmann::json& j) {
    nlohmann::json outputs = {{"plan", "plan.json"},
                              {"path", "path.csv"},
                              {"roadmap", "roadmap.vtp"},
                              {"path_vtp", "path.vtp"},
                              {"top_view", "fig_top_view.png"},
                              {"box_heights", "fig_box_heights.png"},
                              {"ompl_log", "ompl_benchmark.log"}};
    if (!r.synthesis_metrics.is_null()) {  // synthesized, whatever its status
        outputs["motion"] = "motion.bvh";
        outputs["motion_json"] = "motion.json";
        outputs["synthesis"] = "synthesis.json";
        outputs["segments_pca"] = "fig_segments_pca.png";
        outputs["contacts"] = "fig_contacts.png";
    }
    if (r.render) {
        j["render"] = r.render->ToJson();
        if (!r.render->video.empty()) outputs["video"] = r.render->video.filename().string();
        if (!r.render->strobe.empty()) outputs["strobe"] = r.render->strobe.filename().string();
        if (!r.render->contact_sheets.empty()) {
            nlohmann::json sheets = nlohmann::json::array();
            for (const auto& sheet : r.render->contact_sheets)
                sheets.push_back(sheet.generic_string());
            outputs["transitions"] = sheets;
        }
        if (r.render->frames > 0) outputs["frames"] = "frames";
    }
    j["outputs"] = outputs;
}

}  // namespace

nlohmann::json ScenarioMetrics(const ScenarioResult& r, const scene::Scene& scene,
                               const ScenarioContext& c) {
    nlohmann::json j = Common(c);
    j["status"] = core::ScenarioStatusName(r.status);
    j["error"] = r.error;
    j["scene"] = scene.name;
    j["description"] = scene.description;
    j["labels"] = r.labels();
    j["expected_labels"] = scene.expected_behaviours;
    j["expected_status"] =
        scene.expected_status ? core::ScenarioStatusName(*scene.expected_status) : "";
    // A scene expecting a refusal matches when the planner refuses it that way.
    j["matches_paper"] = scene.expected_status
                             ? r.status == *scene.expected_status
                             : r.status == core::ScenarioStatus::kOk &&
                                   BehavioursMatch(r.labels(), scene.expected_behaviours);
    j["stages_s"] = Stages(r.times);
    AddPlanning(r, j);
    j["segments"] = SegmentsJson(r.segments);
    AddSynthesis(r.synthesis_metrics, j);
    AddOutputs(r, j);
    return j;
}

nlohmann::json FailedScenarioMetrics(const std::string& error, const ScenarioContext& c) {
    nlohmann::json j = Common(c);
    j["status"] = "failed";
    j["error"] = error;
    j["outputs"] = nlohmann::json::object();
    return j;
}

}  // namespace mocapnav::scenario
