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
// The families' summaries, counted one scenario at a time (the report holds no scenario's
// metrics longer than it takes to count them).
class FamilyTally {
  public:
    void Add(const nlohmann::json& metrics);
    std::vector<FamilySummary> Summaries() const;
    size_t scenarios() const { return scenarios_; }

  private:
    std::map<std::string, FamilySummary> by_family_;
    std::map<std::string, std::vector<double>> walls_;
    size_t scenarios_ = 0;
};

// The family table (sortable) and the list of scenarios that do not match, each linking to
// `href(record)`; HTML and Markdown.
std::string FamilyTableHtml(const std::vector<FamilySummary>& families);
std::string FamilyTableMd(const std::vector<FamilySummary>& families);

}  // namespace mocapnav::report
