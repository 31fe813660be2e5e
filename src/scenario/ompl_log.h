#pragma once
// The planning part of a scenario's metrics in OMPL's benchmark log format (as
// ompl::tools::Benchmark::saveResultsToStream writes it in OMPL 1.5), so
// ompl_benchmark_statistics.py and Planner Arena read mocapnav's runs beside OMPL's own.

#include <string>

#include <nlohmann/json.hpp>

namespace mocapnav::scenario {

// One experiment (the scenario), one planner, one run.
std::string OmplBenchmarkLog(const nlohmann::json& metrics);

}  // namespace mocapnav::scenario
