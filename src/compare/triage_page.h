#pragma once
// index.html of a comparison: a triage page for the engineer whose CI went red. Failures
// first; for the frames that fail or warn (and each scenario's worst), baseline, candidate
// and difference side by side and a slider that swaps one for the other; a chart of every
// frame's measures against their levels; a filter by name and status; and the exact
// command that accepts the candidate as the new baseline. Self-contained: the pictures it
// shows are copied beside it, so the output folder can be published as a CI artifact.

#include <filesystem>
#include <string>

#include "compare/comparison.h"

namespace mocapnav::compare {

// Writes DIR/index.html and DIR/images/ (atomically, file by file). `accept_command` is
// shown verbatim.
void WriteTriagePage(const Comparison& comparison, const std::string& accept_command,
                     const std::filesystem::path& dir);

}  // namespace mocapnav::compare
