#pragma once
// The mocapnav CLI: each file adds one group of subcommands.

#include <CLI/CLI.hpp>

#include "scenario/data_source.h"

namespace mocapnav::app {

// The pipeline pieces the commands compose live in scenario/.
using namespace mocapnav::scenario;  // NOLINT(google-build-using-namespace)

// --mocap, --with-extra and --extra, bound to `data`.
void AddDataOptions(CLI::App& cmd, DataOptions& data);
// --max-planning-s and --max-planning-mb, bound to `seconds` and `megabytes` (left < 0 when not
// given: the planner's defaults).
void AddPlanningBudgetOptions(CLI::App& cmd, double& seconds, double& megabytes);

void AddClipCommands(CLI::App& app);
// `clip info`, added by AddClipCommands to the `clip` command.
void AddClipInfoCommand(CLI::App& clip);
void AddClipRetargetCommand(CLI::App& clip);
void AddDbCommands(CLI::App& app);
void AddPlanCommand(CLI::App& app);
void AddRunCommand(CLI::App& app);
void AddRenderCommand(CLI::App& app);
void AddCompareCommand(CLI::App& app);
void AddBatchCommands(CLI::App& app);
void AddScenesCommands(CLI::App& app);
void AddBenchCommands(CLI::App& app);

// Compares a batch's output with a baseline (mocapnav batch --baseline): writes
// OUTPUT/compare/{compare.json,junit.xml,index.html}, prints the summary, and returns the
// verdict ("pass", "warn" or "fail").
std::string CompareWithBaseline(const std::string& baseline, const std::string& output,
                                const std::string& tolerance);

// The exit code a command sets without throwing (a batch with failed scenarios: 1).
int& ExitCode();

}  // namespace mocapnav::app
