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
#include "report/scenario_section.h"

namespace mocapnav::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

double PlanningS(const json& m) {
    return Num(m, "stages_s", "roadmap") + Num(m, "stages_s", "query") +
           Num(m, "stages_s", "smoothing");
}

struct TimingRow {
    std::string name, stage;
    double ours = 0, paper = 0;
};

std::vector<TimingRow> Timings(const std::vector<ScenarioRecord>& scenarios) {
    std::vector<TimingRow> rows;
    for (const auto& s : scenarios) {
        const json& m = s.metrics;
        if (m.value("status", "") != "ok") continue;
        PaperTimes p;
        const bool has = PaperTimesFor(m.value("scene", ""), p);
        const std::string name = m.value("name", "");
        rows.push_back({name, "planning (PRM + Chainmail, query, smoothing)", PlanningS(m),
                        has ? p.planning_s : 0});
        rows.push_back(
            {name, "segmentation", Num(m, "stages_s", "segmentation"), has ? p.segmentation_s : 0});
        rows.push_back({name, "classification (all segments)", Num(m, "stages_s", "classification"),
                        has ? p.classification_s : 0});
    }
    return rows;
}

std::string Speedup(const TimingRow& r) {
    if (r.paper <= 0 || r.ours <= 0) return "";
    return fmt::format("{:.0f}x", r.paper / r.ours);
}

const json& Machine(const std::vector<ScenarioRecord>& s) {
    static const json empty = json::object();
    for (const auto& r : s)
        if (r.metrics.contains("machine")) return r.metrics["machine"];
    return empty;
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
        const fs::path file = dir / "metrics.json";
        ScenarioRecord r;
        r.dir = fs::absolute(dir).lexically_normal();
        try {
            r.metrics = json::parse(core::ReadFile(file));
        } catch (const json::exception& e) {
            throw core::InputError({file.string()}, fmt::format("not valid JSON: {}", e.what()));
        }
        if (r.metrics.value("format", "") != "mocapnav-scenario-metrics/1")
            throw core::InputError({file.string()},
                                   "not a mocapnav scenario metrics file (format)");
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

std::string MetricsCsv(const std::vector<ScenarioRecord>& scenarios) {
    std::string csv =
        "name,scene,status,labels,paper_labels,matches_paper,seed,planning_s,learning_s,query_s,"
        "smoothing_s,"
        "segmentation_s,classification_s,synthesis_s,render_s,encode_s,wall_s,milestones,edges,"
        "collision_checks,"
        "chainmail_repairs,path_length_m,frames,root_deviation_max_m,penetrating_frames,foot_"
        "skating_mps,"
        "foot_skating_reduction,transition_speed_jump_rad_per_s,mrays_per_s,git_revision,data\n";
    auto quote = [](const std::string& s) {
        std::string q = "\"";
        for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
        return q + "\"";
    };
    for (const auto& s : scenarios) {
        const json& m = s.metrics;
        csv += fmt::format(
            "{},{},{},{},{},{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:"
            ".3f},{},{},{},{},{:.4f},{},"
            "{:.4f},{},{:.5f},{:.4f},{:.4f},{:.2f},{},{}\n",
            m.value("name", ""), m.value("scene", ""), m.value("status", ""), Labels(m, "labels"),
            Labels(m, "expected_labels"), m.value("matches_paper", false) ? 1 : 0,
            m.contains("seed") ? m["seed"].dump() : "?", PlanningS(m),
            Num(m, "planning", "learning_s"), Num(m, "stages_s", "query"),
            Num(m, "stages_s", "smoothing"), Num(m, "stages_s", "segmentation"),
            Num(m, "stages_s", "classification"), Num(m, "stages_s", "synthesis"),
            Num(m, "stages_s", "render"), Num(m, "stages_s", "encode"), m.value("wall_s", 0.0),
            static_cast<long>(Num(m, "counts", "milestones")),
            static_cast<long>(Num(m, "counts", "edges")),
            static_cast<long>(Num(m, "counts", "collision_checks")),
            static_cast<long>(Num(m, "counts", "chainmail_repairs")),
            Num(m, "planning", "path_length_m"), static_cast<long>(Num(m, "counts", "frames")),
            Num(m, "quality", "root_deviation_max_m"),
            static_cast<long>(Num(m, "quality", "penetrating_frames")),
            Num(m, "quality", "foot_skating_mps"), Num(m, "comparisons", "foot_skating_reduction"),
            Num(m, "quality", "transition_speed_jump_rad_per_s"), Num(m, "render", "mrays_per_s"),
            m.contains("machine") ? m["machine"].value("git_revision", "") : "",
            quote(m.value("data", "")));
    }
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

namespace {

struct Page {
    fs::path dir;
    bool paged = false;
    std::string machine_line, data;
};

std::string ScenarioHref(const ScenarioRecord& s, const Page& p) {
    const std::string name = s.metrics.value("name", "");
    if (p.paged) return Link(p.dir / "scenarios" / (name + ".html"), p.dir);
    return fmt::format("#{}", Html(name));
}

std::string SummaryTableHtml(const std::vector<ScenarioRecord>& scenarios, const Page& p) {
    std::string h =
        "<table class=sortable><tr><th>scenario</th><th>status</th><th>sequence "
        "found</th><th>expected</th><th>wall time</th><th>preview</th></tr>\n";
    for (const auto& s : scenarios) {
        const json& m = s.metrics;
        const fs::path preview = s.dir / "preview.webp";  // the looping preview of the video
        h += fmt::format(
            "<tr><td><a href=\"{0}\">{1}</a></td><td class=\"{2}\">{3}</td><td>{4}</td><td>{5}</td>"
            "<td class=n>{6}</td><td>{7}</td></tr>\n",
            ScenarioHref(s, p), Html(m.value("name", "")),
            m.value("status", "") == "ok" ? "ok" : "bad", Html(m.value("status", "")),
            Chips(m, "labels"), Chips(m, "expected_labels"), Seconds(m.value("wall_s", 0.0)),
            fs::exists(preview) ? fmt::format("<img class=preview alt=\"preview\" loading=lazy "
                                              "src=\"{}\">",
                                              Link(preview, p.dir))
                                : "");
    }
    return h + "</table>\n";
}

// The scenarios that did not find what their scenes expect, linked.
std::string MismatchesHtml(const std::vector<ScenarioRecord>& scenarios, const Page& p) {
    std::string items;
    int n = 0;
    for (const auto& s : scenarios) {
        if (MatchesExpectation(s.metrics)) continue;
        ++n;
        items += fmt::format(
            "<li><a href=\"{}\">{}</a> ({}): found {}, expected {}</li>\n", ScenarioHref(s, p),
            Html(s.metrics.value("name", "")), Html(s.metrics.value("status", "")),
            Labels(s.metrics, "labels").empty() ? "nothing" : Labels(s.metrics, "labels"),
            Labels(s.metrics, "expected_labels").empty()
                ? Html(s.metrics.value("expected_status", "a refusal"))
                : Labels(s.metrics, "expected_labels"));
    }
    if (n == 0) return "";
    return fmt::format("<h2 id=\"mismatches\">{} scenarios not as expected</h2>\n<ul>\n{}</ul>\n",
                       n, items);
}

std::string TimingsHtml(const std::vector<TimingRow>& timings, const Page& p) {
    std::string h = "<h2>Timings beside the paper's</h2>\n";
    h += "<table><tr><th>scenario</th><th>stage</th><th>ours</th><th>paper (standard PC, "
         "2012)</th><th>speed-up</th></tr>\n";
    for (const auto& r : timings) {
        if (p.paged && r.paper <= 0) continue;  // a thousand rows of nothing to compare
        h += fmt::format(
            "<tr><td>{}</td><td>{}</td><td class=n>{}</td><td class=n>{}</td><td "
            "class=n>{}</td></tr>\n",
            Html(r.name), Html(r.stage), Seconds(r.ours),
            r.paper > 0 ? Seconds(r.paper) : "&ndash;", Speedup(r));
    }
    return h +
           "</table>\n<p class=muted>Planning is the roadmap's learning plus the query plus "
           "shortcutting and smoothing, one scenario per thread. The paper gives timings for the "
           "walk-around and composite scenes only.</p>\n";
}

std::string IndexHtml(const std::vector<ScenarioRecord>& scenarios, const Page& p,
                      const std::string& regression_html) {
    int ok = 0, refused = 0, matching = 0;
    for (const auto& s : scenarios) {
        const std::string status = s.metrics.value("status", "");
        ok += status == "ok" ? 1 : 0;
        refused += status != "ok" && status == s.metrics.value("expected_status", "") ? 1 : 0;
        matching += MatchesExpectation(s.metrics) ? 1 : 0;
    }
    std::string h = PageHead("mocapnav: reproduction report");
    h += "<h1>mocapnav reproduction report</h1>\n";
    h += "<p>Arenas-Mena, Hayet and Esteves: motion planning and synthesis for virtual characters "
         "from motion capture, reproduced. Behaviour sequences, timings and quality of every "
         "scenario.</p>\n";
    h += fmt::format("<p class=muted>Machine: {}<br>Data: {}</p>\n", Html(p.machine_line),
                     Html(p.data));
    h += fmt::format(
        "<p>{} of {} scenarios ran{}; {} found what their scenes expect (the paper's behaviour "
        "sequence, or a refusal).</p>\n",
        ok, scenarios.size(),
        refused > 0 ? fmt::format(" and {} were refused as their scenes expect", refused) : "",
        matching);
    const auto families = SummariseFamilies(scenarios);
    if (families.size() < scenarios.size())
        h += "<h2 id=\"families\">By family</h2>\n" + FamilyTableHtml(families);
    h += MismatchesHtml(scenarios, p);
    h += SummaryTableHtml(scenarios, p) + regression_html + TimingsHtml(Timings(scenarios), p);
    if (!p.paged)
        for (const auto& s : scenarios) h += ScenarioSection(s, p.dir);
    return h +
           "<p class=muted>Also: <a href=\"report.md\">report.md</a>, <a "
           "href=\"metrics.csv\">metrics.csv</a>.</p>\n</body></html>\n";
}

// scenarios/NAME.html: one scenario's section on a page of its own.
void WriteScenarioPages(const std::vector<ScenarioRecord>& scenarios, const Page& p) {
    const fs::path pages = p.dir / "scenarios";
    fs::create_directories(pages);
    for (const auto& s : scenarios) {
        const std::string name = s.metrics.value("name", "");
        core::WriteFileAtomic(pages / (name + ".html"),
                              PageHead("mocapnav: " + name) +
                                  "<p><a href=\"../index.html\">&larr; the report</a></p>\n" +
                                  ScenarioSection(s, pages) + "</body></html>\n");
    }
}

std::string ReportMd(const std::vector<ScenarioRecord>& scenarios, const Page& p,
                     const std::string& regression_md) {
    std::string md = "# mocapnav reproduction report\n\n";
    md += fmt::format("Machine: {}  \nData: {}\n\n", p.machine_line, p.data);
    const auto families = SummariseFamilies(scenarios);
    if (families.size() < scenarios.size())
        md += "## By family\n\n" + FamilyTableMd(families) + "\n";
    md += "| scenario | status | sequence found | expected | same |\n|---|---|---|---|---|\n";
    for (const auto& s : scenarios) {
        const json& m = s.metrics;
        md += fmt::format("| {} | {} | {} | {} | {} |\n", m.value("name", ""),
                          m.value("status", ""), Labels(m, "labels"), Labels(m, "expected_labels"),
                          MatchesExpectation(m) ? "yes" : "no");
    }
    md += regression_md;
    md +=
        "\n## Timings beside the paper's\n\n| scenario | stage | ours | paper | speed-up "
        "|\n|---|---|---|---|---|\n";
    for (const auto& r : Timings(scenarios)) {
        if (p.paged && r.paper <= 0) continue;
        md += fmt::format("| {} | {} | {} | {} | {} |\n", r.name, r.stage, Seconds(r.ours),
                          r.paper > 0 ? Seconds(r.paper) : "-", Speedup(r));
    }
    md +=
        "\n## Quality\n\n| scenario | root deviation max (m) | penetrating frames | foot skating "
        "(m/s) | skating reduction by IK |\n"
        "|---|---|---|---|---|\n";
    for (const auto& s : scenarios) {
        const json& m = s.metrics;
        if (!m.contains("quality")) continue;
        md += fmt::format("| {} | {:.3f} | {} | {:.4f} | {:.0f}% |\n", m.value("name", ""),
                          Num(m, "quality", "root_deviation_max_m"),
                          static_cast<long>(Num(m, "quality", "penetrating_frames")),
                          Num(m, "quality", "foot_skating_mps"),
                          100 * Num(m, "comparisons", "foot_skating_reduction"));
    }
    for (const auto& s : scenarios) {
        if (s.metrics.value("status", "") == "ok") continue;
        md += fmt::format("\n**{} {}**: {}  \nReproduce: `{}`\n", s.metrics.value("name", ""),
                          s.metrics.value("status", ""), s.metrics.value("error", ""),
                          s.metrics.value("repro", ""));
    }
    return md;
}

}  // namespace

void WriteReport(const std::vector<ScenarioRecord>& scenarios, const fs::path& out_dir) {
    fs::create_directories(out_dir);
    Page p;
    p.dir = fs::absolute(out_dir).lexically_normal();
    p.paged = scenarios.size() > kInlineSections;
    const json& machine = Machine(scenarios);
    p.machine_line =
        fmt::format("{} ({:g} hardware threads), {} build, mocapnav {}",
                    machine.value("cpu", "unknown CPU"), machine.value("hardware_threads", 0.0),
                    machine.value("build_type", "?"), machine.value("git_revision", "?"));
    for (const auto& s : scenarios) {
        if (!s.metrics.value("data", "").empty()) p.data = s.metrics.value("data", "");
    }
    const auto [regression_html, regression_md] = RegressionSection(p.dir);
    if (p.paged) WriteScenarioPages(scenarios, p);
    core::WriteFileAtomic(p.dir / "index.html", IndexHtml(scenarios, p, regression_html));
    core::WriteFileAtomic(p.dir / "report.md", ReportMd(scenarios, p, regression_md));
    core::WriteFileAtomic(p.dir / "metrics.csv", MetricsCsv(scenarios));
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
