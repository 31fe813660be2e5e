#pragma once
// The mocapnav CLI: each file adds one group of subcommands.

#include <CLI/CLI.hpp>

namespace mocapnav::app {

void AddClipCommands(CLI::App& app);
void AddDbCommands(CLI::App& app);
void AddPlanCommand(CLI::App& app);
void AddRunCommand(CLI::App& app);

}  // namespace mocapnav::app
