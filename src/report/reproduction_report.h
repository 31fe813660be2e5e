#pragma once
// The reproduction report of a batch (paper Sec. 7): index.html (self-contained: inline style,
// no network, relative links to the scenario folders), report.md with the same tables, and
// metrics.csv with one row per scenario. Built only from the scenarios' metrics.json files,
// so shards run on different machines merge into one report.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace mocapnav::report {

struct ScenarioRecord {
    std::filesystem::path dir;  // the scenario's folder
    // Its metrics.json, or (brief) its format, name, batch index, status and expected status.
    nlohmann::json metrics;
    // A brief record's other metrics are read again from dir when the report comes to it,
    // so a large batch's report never holds every parsed metrics file at once.
    bool brief = false;
};

// The record with all its metrics: itself, or its metrics.json read again when brief.
ScenarioRecord WithAllMetrics(const ScenarioRecord& s);

// Every scenario under the given folders, as brief records: a folder with metrics.json is one
// scenario, any other folder is searched one level down. Sorted by name; a name found twice is an
// InputError naming both folders. Throws InputError when a metrics file cannot be read.
std::vector<ScenarioRecord> FindScenarios(const std::vector<std::filesystem::path>& dirs);

// Adds a record with status "missing" for every name in `expected` (a batch's scenarios, in
// its order) that no record has, as when a shard never ran or was killed; `where` is the
// folder its links resolve against. Keeps the batch's order.
void AddMissingScenarios(std::vector<ScenarioRecord>& scenarios,
                         const std::vector<std::string>& expected,
                         const std::filesystem::path& where);

// The paper's timings (Sec. 7) for a scene name, when it gives them.
struct PaperTimes {
    double planning_s = 0, segmentation_s = 0, classification_s = 0;
};
bool PaperTimesFor(const std::string& scene, PaperTimes& out);

// Writes index.html, report.md and metrics.csv into `out_dir` (each atomically). Beyond
// kInlineSections scenarios, index.html summarises them by family (name less its "-NNNN")
// with the ones not as expected linked, and each scenario's section goes to
// out_dir/scenarios/NAME.html: one page of 1,000 sections is unusable.
inline constexpr size_t kInlineSections = 24;
void WriteReport(const std::vector<ScenarioRecord>& scenarios,
                 const std::filesystem::path& out_dir);

// Draws every figure of the scenarios that has a script but no PNG as new (a batch that ran
// with figures as scripts), `parallel` gnuplot processes at once. Returns how many.
size_t DrawMissingFigures(const std::vector<ScenarioRecord>& scenarios, int parallel);

// metrics.csv's text (also used by tests to compare reports).
std::string MetricsCsv(const std::vector<ScenarioRecord>& scenarios);

// Every relative file a report's index.html refers to (src= and href=), for checks.
std::vector<std::string> ReferencedFiles(const std::string& html);

}  // namespace mocapnav::report
