#pragma once
// metrics.json of one scenario: status, per-stage timings under the shared stage names,
// counts, quality metrics, behaviour sequence beside the paper's, and provenance (seed, data,
// git revision, CPU, build type). The report reads only these files.

#include <string>

#include <nlohmann/json.hpp>

#include "scenario/scenario.h"

namespace mocapnav::scenario {

inline constexpr const char* kMetricsFormat = "mocapnav-scenario-metrics/1";

struct ScenarioContext {
    std::string name, batch, scene_file, repro, fingerprint, data;
    long seed = 0;
    int index = 0;  // position in the batch file, for the report's order
    int jobs = 1;
    double wall_s = 0;
    const core::StageTimes* shared_build = nullptr;  // database etc., built once per batch
};

// Whether a motion's behaviours are the ones a scene expects: the same, except that a walk
// expected between two events may be missing where none fits, and lowerings (bend, crawl) in a
// row may be one (a crawl when any of them is). Every rise, and the walks at both ends, stay.
bool BehavioursMatch(const std::vector<std::string>& actual,
                     const std::vector<std::string>& expected);

// The metrics of a scenario that ran (solved or not).
nlohmann::json ScenarioMetrics(const ScenarioResult& result, const scene::Scene& scene,
                               const ScenarioContext& context);
// The metrics of a scenario that failed before or while running.
nlohmann::json FailedScenarioMetrics(const std::string& error, const ScenarioContext& context);

// The machine and build, as recorded in every metrics file.
nlohmann::json MachineJson(int jobs);

}  // namespace mocapnav::scenario
