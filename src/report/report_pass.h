#pragma once
// The report's one pass over a batch's scenarios (internal to the report module): each
// scenario, with all its metrics, adds its rows to every table of index.html, report.md and
// metrics.csv (and writes its own page when the report is paged), and is then dropped. So the
// report holds its own text and a few numbers a scenario, not every scenario's parsed
// metrics.json: its memory grows with its output, not with the metrics.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "report/batch_summary.h"
#include "report/reproduction_report.h"

namespace mocapnav::report {

struct Page {
    std::filesystem::path dir;  // where index.html goes
    bool paged = false;         // each scenario on a page of its own (beyond kInlineSections)
};

// metrics.csv's header line.
extern const char* const kMetricsCsvHeader;
// One scenario's row of metrics.csv.
std::string MetricsCsvRow(const nlohmann::json& m);

class ReportPass {
  public:
    explicit ReportPass(const Page& page);
    // One scenario, with all its metrics (not a brief record), in the report's order.
    void Add(const ScenarioRecord& s);
    std::string IndexHtml(const std::string& regression_html) const;
    std::string ReportMd(const std::string& regression_md) const;
    std::string Csv() const { return kMetricsCsvHeader + csv_; }

  private:
    std::string MachineLine() const;

    Page page_;
    int ok_ = 0, refused_ = 0, matching_ = 0, mismatches_ = 0;
    FamilyTally families_;
    nlohmann::json machine_;  // the first scenario's that has one
    std::string data_;        // the last scenario's that names it
    std::string mismatch_items_, summary_rows_, timing_rows_html_, sections_;  // index.html
    std::string table_md_, timing_rows_md_, quality_md_, failures_md_;         // report.md
    std::string csv_;
};

}  // namespace mocapnav::report
