#pragma once
// Logging to standard error through spdlog: one logger, one format, level set by the CLI.

#include <spdlog/spdlog.h>

namespace mocapnav::core {

// The project logger ("mocapnav"), created on first use, writing to stderr.
spdlog::logger& Log();
// Sets the level: "trace", "debug", "info", "warn", "error" or "off".
void SetLogLevel(const std::string& level);

}  // namespace mocapnav::core
