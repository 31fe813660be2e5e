#pragma once
// One scenario's part of the report (internal to the report module): status, sequences,
// figures, videos, transition sheets, quality table and file links, with links relative to
// the page that shows it.

#include <filesystem>
#include <string>

#include "report/reproduction_report.h"

namespace mocapnav::report {

std::string ScenarioSection(const ScenarioRecord& s, const std::filesystem::path& page_dir);

}  // namespace mocapnav::report
