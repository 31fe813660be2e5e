#include "report/reproduction_report.h"

#include <algorithm>
#include <map>
#include <set>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/markup.h"
#include "report/batch_summary.h"
#include "report/figure.h"
#include "report/report_markup.h"
#include "report/report_pass.h"

namespace mocapnav::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A scenario's metrics.json, checked to be one.
json ReadMetrics(const fs::path& dir) {
    const fs::path file = dir / "metrics.json";
    json m;
    try {
        m = json::parse(core::ReadFile(file));
    } catch (const json::exception& e) {
        throw core::InputError({file.string()}, fmt::format("not valid JSON: {}", e.what()));
    }
    if (m.value("format", "") != "mocapnav-scenario-metrics/1")
        throw core::InputError({file.string()}, "not a mocapnav scenario metrics file (format)");
    return m;
}

}  // namespace

bool PaperTimesFor(const std::string& scene, PaperTimes& out) {
    // Arenas-Mena, Hayet and Esteves, Sec. 7 ("on a standard PC").
    if (scene == "walk-around") {
        out = {7.02, 0.0026, 0.018};
        return true;
    }
    if (scene == "composite") {
        out = {3.56, 6.26, 0.018 * 7};
        return true;
    }
    return false;
}

std::vector<ScenarioRecord> FindScenarios(const std::vector<fs::path>& dirs) {
    std::vector<ScenarioRecord> out;
    auto add = [&](const fs::path& dir) {
        const json m = ReadMetrics(dir);
        ScenarioRecord r;
        r.dir = fs::absolute(dir).lexically_normal();
        r.brief = true;
        for (const char* key : {"format", "name", "batch_index", "status", "expected_status"})
            if (m.contains(key)) r.metrics[key] = m[key];
        out.push_back(std::move(r));
    };
    for (const fs::path& d : dirs) {
        if (!fs::is_directory(d)) throw core::InputError({d.string()}, "no such folder");
        if (fs::exists(d / "metrics.json")) {
            add(d);
            continue;
        }
        for (const auto& e : fs::directory_iterator(d)) {
            if (e.is_directory() && fs::exists(e.path() / "metrics.json")) add(e.path());
        }
    }
    const auto by_name = [](const auto& a, const auto& b) {
        return a.metrics.value("name", "") < b.metrics.value("name", "");
    };
    std::sort(out.begin(), out.end(), by_name);
    for (size_t i = 1; i < out.size(); ++i) {
        if (out[i].metrics.value("name", "") == out[i - 1].metrics.value("name", "")) {
            throw core::InputError(fmt::format("scenario {} appears twice: {} and {}",
                                               out[i].metrics.value("name", ""),
                                               out[i - 1].dir.string(), out[i].dir.string()));
        }
    }
    // The batch file's order (shards keep it), names breaking ties between batches.
    std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
        return a.metrics.value("batch_index", 0.0) < b.metrics.value("batch_index", 0.0);
    });
    return out;
}

ScenarioRecord WithAllMetrics(const ScenarioRecord& s) {
    if (!s.brief) return s;
    return {s.dir, ReadMetrics(s.dir), false};
}

std::string MetricsCsv(const std::vector<ScenarioRecord>& scenarios) {
    std::string csv = kMetricsCsvHeader;
    for (const auto& s : scenarios) csv += MetricsCsvRow(WithAllMetrics(s).metrics);
    return csv;
}

// The regression verdict of `mocapnav batch --baseline` (DIR/compare/compare.json, written
// before the report), as an HTML section and a Markdown one; empty without one.
std::pair<std::string, std::string> RegressionSection(const fs::path& dir) {
    const fs::path file = dir / "compare" / "compare.json";
    if (!core::IsFile(file)) return {};
    json c;
    try {
        c = json::parse(core::ReadFile(file));
    } catch (const std::exception& e) {
        throw core::InputError({file.string()}, fmt::format("not a compare.json: {}", e.what()));
    }
    const std::string status = c.value("status", "?");
    std::string h = fmt::format(
        "<h2 id=\"regression\">Regression against the baseline: <span class=\"{}\">{}</span></h2>\n"
        "<p>Baseline {}; triage page <a href=\"compare/index.html\">compare/index.html</a>, "
        "<a href=\"compare/junit.xml\">junit.xml</a>.</p>\n<table><tr><th>scenario</th>"
        "<th>status</th><th>not passing</th></tr>\n",
        status == "fail" ? "bad" : "ok", Html(status), Html(c.value("baseline", "?")));
    std::string md = fmt::format(
        "\n## Regression against the baseline: {}\n\n| scenario | status "
        "| not passing |\n|---|---|---|\n",
        status);
    for (const json& sc : c.value("scenarios", json::array())) {
        std::vector<std::string> bad;
        for (const json& ch : sc.value("checks", json::array()))
            if (ch.value("status", "pass") != "pass")
                bad.push_back(ch.value("name", "") + " " + ch.value("status", ""));
        const std::string list = fmt::format("{}", fmt::join(bad, ", "));
        h +=
            fmt::format("<tr><td>{}</td><td class=\"{}\">{}</td><td>{}</td></tr>\n",
                        Html(sc.value("name", "")), sc.value("status", "") == "fail" ? "bad" : "ok",
                        Html(sc.value("status", "")), Html(list));
        md += fmt::format("| {} | {} | {} |\n", sc.value("name", ""), sc.value("status", ""), list);
    }
    return {h + "</table>\n", md};
}
void WriteReport(const std::vector<ScenarioRecord>& scenarios, const fs::path& out_dir) {
    fs::create_directories(out_dir);
    const Page p{fs::absolute(out_dir).lexically_normal(), scenarios.size() > kInlineSections};
    const auto [regression_html, regression_md] = RegressionSection(p.dir);
    ReportPass pass(p);
    for (const auto& s : scenarios) {
        if (s.brief)
            pass.Add(WithAllMetrics(s));
        else
            pass.Add(s);
    }
    core::WriteFileAtomic(p.dir / "index.html", pass.IndexHtml(regression_html));
    core::WriteFileAtomic(p.dir / "report.md", pass.ReportMd(regression_md));
    core::WriteFileAtomic(p.dir / "metrics.csv", pass.Csv());
}

void AddMissingScenarios(std::vector<ScenarioRecord>& scenarios,
                         const std::vector<std::string>& expected, const fs::path& where) {
    std::set<std::string> found;
    for (const auto& s : scenarios) found.insert(s.metrics.value("name", ""));
    for (size_t i = 0; i < expected.size(); ++i) {
        if (found.count(expected[i])) continue;
        ScenarioRecord r;
        r.dir = fs::absolute(where).lexically_normal();
        r.metrics = {{"format", "mocapnav-scenario-metrics/1"},
                     {"name", expected[i]},
                     {"status", "missing"},
                     {"batch_index", static_cast<int>(i)},
                     {"error",
                      "no folder holds its metrics.json: its shard did not run, was cancelled or "
                      "was killed before the scenario finished"}};
        scenarios.push_back(std::move(r));
    }
    std::stable_sort(scenarios.begin(), scenarios.end(), [](const auto& a, const auto& b) {
        return a.metrics.value("batch_index", 0.0) < b.metrics.value("batch_index", 0.0);
    });
}

std::vector<std::string> ReferencedFiles(const std::string& html) {
    std::vector<std::string> out;
    for (const std::string key : {"src=\"", "href=\""}) {
        for (size_t at = html.find(key); at != std::string::npos; at = html.find(key, at + 1)) {
            // Only whole attribute names: "src=" not inside "data-src=".
            if (at > 0 &&
                (std::isalnum(static_cast<unsigned char>(html[at - 1])) || html[at - 1] == '-'))
                continue;
            const size_t begin = at + key.size(), end = html.find('"', begin);
            if (end == std::string::npos) break;
            const std::string link = html.substr(begin, end - begin);
            if (link.empty() || link[0] == '#') continue;  // anchors within the page
            std::string decoded;
            for (size_t i = 0; i < link.size(); ++i) {
                if (link[i] == '%' && i + 2 < link.size()) {
                    decoded += static_cast<char>(std::stoi(link.substr(i + 1, 2), nullptr, 16));
                    i += 2;
                } else {
                    decoded += link[i];
                }
            }
            out.push_back(decoded);
        }
    }
    return out;
}

size_t DrawMissingFigures(const std::vector<ScenarioRecord>& scenarios, int parallel) {
    std::vector<fs::path> pngs;
    for (const ScenarioRecord& s : scenarios) {
        const std::vector<fs::path> mine = UndrawnFigures(s.dir);
        pngs.insert(pngs.end(), mine.begin(), mine.end());
    }
    DrawFigures(pngs, parallel);
    return pngs.size();
}

}  // namespace mocapnav::report