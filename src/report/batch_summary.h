#pragma once
// The summary of a batch too large to show scenario by scenario (internal to the report
// module): for each family of scenes, how many ran, how many found their expected behaviours
// and how many ended in each status; and the scenarios that did not match.

#include <map>
#include <string>
#include <vector>

#include "report/reproduction_report.h"

namespace mocapnav::report {

// A scenario's family: its name without a trailing "-NNNN" (as `scenes generate` names
// them), else the whole name.
std::string FamilyOf(const std::string& name);

// Whether a scenario found what its scene expects (a sequence, or a refusal).
bool MatchesExpectation(const nlohmann::json& metrics);

struct FamilySummary {
    std::string family;
    int scenarios = 0, matching = 0;
    std::map<std::string, int> statuses;
    double median_wall_s = 0;
};
std::vector<FamilySummary> SummariseFamilies(const std::vector<ScenarioRecord>& scenarios);

// The family table (sortable) and the list of scenarios that do not match, each linking to
// `href(record)`; HTML and Markdown.
std::string FamilyTableHtml(const std::vector<FamilySummary>& families);
std::string FamilyTableMd(const std::vector<FamilySummary>& families);

}  // namespace mocapnav::report
