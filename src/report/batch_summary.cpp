#include "report/batch_summary.h"

#include <algorithm>
#include <cctype>
#include <set>

#include <fmt/format.h>

#include "core/scenario_status.h"
#include "report/report_markup.h"

namespace mocapnav::report {

using nlohmann::json;

std::string FamilyOf(const std::string& name) {
    const size_t dash = name.rfind('-');
    if (dash == std::string::npos || dash == 0 || dash + 1 == name.size()) return name;
    for (size_t i = dash + 1; i < name.size(); ++i)
        if (!std::isdigit(static_cast<unsigned char>(name[i]))) return name;
    return name.substr(0, dash);
}

bool MatchesExpectation(const json& metrics) { return metrics.value("matches_paper", false); }

void FamilyTally::Add(const json& metrics) {
    const std::string family = FamilyOf(metrics.value("name", ""));
    FamilySummary& f = by_family_[family];
    f.family = family;
    ++f.scenarios;
    f.matching += MatchesExpectation(metrics) ? 1 : 0;
    ++f.statuses[metrics.value("status", "unknown")];
    walls_[family].push_back(metrics.value("wall_s", 0.0));
    ++scenarios_;
}

std::vector<FamilySummary> FamilyTally::Summaries() const {
    std::vector<FamilySummary> out;
    for (const auto& [name, f] : by_family_) {
        std::vector<double> w = walls_.at(name);
        std::nth_element(w.begin(), w.begin() + static_cast<long>(w.size() / 2), w.end());
        out.push_back(f);
        out.back().median_wall_s = w[w.size() / 2];
    }
    return out;
}

namespace {

std::vector<std::string> StatusColumns(const std::vector<FamilySummary>& families) {
    std::set<std::string> all;
    for (const auto& f : families)
        for (const auto& [status, n] : f.statuses) all.insert(status);
    std::vector<std::string> cols(all.begin(), all.end());
    // "ok" first, the refusals and failures after it.
    std::stable_partition(cols.begin(), cols.end(), [](const auto& c) {
        return core::ReadScenarioStatus(c) == core::ScenarioStatus::kOk;
    });
    return cols;
}

int Count(const FamilySummary& f, const std::string& status) {
    const auto it = f.statuses.find(status);
    return it == f.statuses.end() ? 0 : it->second;
}

}  // namespace

std::string FamilyTableHtml(const std::vector<FamilySummary>& families) {
    const auto cols = StatusColumns(families);
    std::string h =
        "<table class=sortable><tr><th>family</th><th>scenarios</th><th>matching "
        "expectation</th><th>share</th>";
    for (const auto& c : cols) h += fmt::format("<th>{}</th>", Html(c));
    h += "<th>median wall time</th></tr>\n";
    FamilySummary total;
    total.family = "all";
    for (const auto& f : families) {
        total.scenarios += f.scenarios;
        total.matching += f.matching;
        for (const auto& [status, n] : f.statuses) total.statuses[status] += n;
    }
    auto row = [&](const FamilySummary& f, const char* cls) {
        std::string r = fmt::format(
            "<tr{}><td>{}</td><td class=n>{}</td><td class=n>{}</td><td class=\"n "
            "{}\">{:.1f}%</td>",
            cls, Html(f.family), f.scenarios, f.matching, f.matching == f.scenarios ? "ok" : "bad",
            100.0 * f.matching / f.scenarios);
        for (const auto& c : cols) r += fmt::format("<td class=n>{}</td>", Count(f, c));
        return r + fmt::format("<td class=n>{}</td></tr>\n",
                               f.median_wall_s > 0 ? Seconds(f.median_wall_s) : "&ndash;");
    };
    for (const auto& f : families) h += row(f, "");
    if (total.scenarios > 0) h += row(total, " class=total");
    return h + "</table>\n";
}

std::string FamilyTableMd(const std::vector<FamilySummary>& families) {
    const auto cols = StatusColumns(families);
    std::string md = "| family | scenarios | matching expectation | share |";
    for (const auto& c : cols) md += fmt::format(" {} |", c);
    md += "\n|---|---|---|---|";
    for (size_t i = 0; i < cols.size(); ++i) md += "---|";
    md += "\n";
    for (const auto& f : families) {
        md += fmt::format("| {} | {} | {} | {:.1f}% |", f.family, f.scenarios, f.matching,
                          100.0 * f.matching / f.scenarios);
        for (const auto& c : cols) md += fmt::format(" {} |", Count(f, c));
        md += "\n";
    }
    return md;
}

}  // namespace mocapnav::report
