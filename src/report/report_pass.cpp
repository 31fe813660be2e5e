#include "report/report_pass.h"

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/scenario_status.h"
#include "report/report_markup.h"
#include "report/scenario_section.h"

namespace mocapnav::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct TimingRow {
    std::string name, stage;
    double ours = 0, paper = 0;
};

// A scenario's timings beside the paper's (none unless it ran).
std::vector<TimingRow> Timings(const json& m) {
    if (core::ReadScenarioStatus(m.value("status", "")) != core::ScenarioStatus::kOk) return {};
    PaperTimes p;
    const bool has = PaperTimesFor(m.value("scene", ""), p);
    const std::string name = m.value("name", "");
    return {{name, "planning (PRM + Chainmail, query, smoothing)", PlanningS(m),
             has ? p.planning_s : 0},
            {name, "segmentation", Num(m, "stages_s", "segmentation"), has ? p.segmentation_s : 0},
            {name, "classification (all segments)", Num(m, "stages_s", "classification"),
             has ? p.classification_s : 0}};
}

std::string Speedup(const TimingRow& r) {
    if (r.paper <= 0 || r.ours <= 0) return "";
    return fmt::format("{:.0f}x", r.paper / r.ours);
}

std::string ScenarioHref(const json& m, const Page& p) {
    const std::string name = m.value("name", "");
    if (p.paged) return Link(p.dir / "scenarios" / (name + ".html"), p.dir);
    return fmt::format("#{}", Html(name));
}

std::string SummaryRowHtml(const ScenarioRecord& s, const Page& p) {
    const json& m = s.metrics;
    const fs::path preview = s.dir / "preview.webp";  // the looping preview of the video
    return fmt::format(
        "<tr><td><a href=\"{0}\">{1}</a></td><td class=\"{2}\">{3}</td><td>{4}</td><td>{5}</td>"
        "<td class=n>{6}</td><td>{7}</td></tr>\n",
        ScenarioHref(m, p), Html(m.value("name", "")),
        core::ReadScenarioStatus(m.value("status", "")) == core::ScenarioStatus::kOk ? "ok" : "bad",
        Html(m.value("status", "")), Chips(m, "labels"), Chips(m, "expected_labels"),
        Seconds(m.value("wall_s", 0.0)),
        fs::exists(preview)
            ? fmt::format("<img class=preview alt=\"preview\" loading=lazy src=\"{}\">",
                          Link(preview, p.dir))
            : "");
}

// An item of the list of scenarios that did not find what their scenes expect, linked.
std::string MismatchItemHtml(const json& m, const Page& p) {
    return fmt::format("<li><a href=\"{}\">{}</a> ({}): found {}, expected {}</li>\n",
                       ScenarioHref(m, p), Html(m.value("name", "")), Html(m.value("status", "")),
                       Labels(m, "labels").empty() ? "nothing" : Labels(m, "labels"),
                       Labels(m, "expected_labels").empty()
                           ? Html(m.value("expected_status", "a refusal"))
                           : Labels(m, "expected_labels"));
}

// scenarios/NAME.html: one scenario's section on a page of its own.
void WriteScenarioPage(const ScenarioRecord& s, const Page& p) {
    const fs::path pages = p.dir / "scenarios";
    const std::string name = s.metrics.value("name", "");
    core::WriteFileAtomic(pages / (name + ".html"),
                          PageHead("mocapnav: " + name) +
                              "<p><a href=\"../index.html\">&larr; the report</a></p>\n" +
                              ScenarioSection(s, pages) + "</body></html>\n");
}

std::string CsvQuote(const std::string& s) {
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

}  // namespace

const char* const kMetricsCsvHeader =
    "name,scene,status,labels,paper_labels,matches_paper,seed,planning_s,learning_s,query_s,"
    "smoothing_s,segmentation_s,classification_s,synthesis_s,render_s,encode_s,wall_s,"
    "milestones,edges,collision_checks,chainmail_repairs,path_length_m,frames,"
    "root_deviation_max_m,penetrating_frames,foot_skating_mps,foot_skating_reduction,"
    "transition_speed_jump_rad_per_s,mrays_per_s,git_revision,data\n";

std::string MetricsCsvRow(const json& m) {
    return fmt::format(
        "{},{},{},{},{},{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},"
        "{:.3f},{},{},{},{},{:.4f},{},{:.4f},{},{:.5f},{:.4f},{:.4f},{:.2f},{},{}\n",
        m.value("name", ""), m.value("scene", ""), m.value("status", ""), Labels(m, "labels"),
        Labels(m, "expected_labels"), m.value("matches_paper", false) ? 1 : 0,
        m.contains("seed") ? m["seed"].dump() : "?", PlanningS(m), Num(m, "planning", "learning_s"),
        Num(m, "stages_s", "query"), Num(m, "stages_s", "smoothing"),
        Num(m, "stages_s", "segmentation"), Num(m, "stages_s", "classification"),
        Num(m, "stages_s", "synthesis"), Num(m, "stages_s", "render"), Num(m, "stages_s", "encode"),
        m.value("wall_s", 0.0), static_cast<long>(Num(m, "counts", "milestones")),
        static_cast<long>(Num(m, "counts", "edges")),
        static_cast<long>(Num(m, "counts", "collision_checks")),
        static_cast<long>(Num(m, "counts", "chainmail_repairs")),
        Num(m, "planning", "path_length_m"), static_cast<long>(Num(m, "counts", "frames")),
        Num(m, "quality", "root_deviation_max_m"),
        static_cast<long>(Num(m, "quality", "penetrating_frames")),
        Num(m, "quality", "foot_skating_mps"), Num(m, "comparisons", "foot_skating_reduction"),
        Num(m, "quality", "transition_speed_jump_rad_per_s"), Num(m, "render", "mrays_per_s"),
        m.contains("machine") ? m["machine"].value("git_revision", "") : "",
        CsvQuote(m.value("data", "")));
}

ReportPass::ReportPass(const Page& page) : page_(page) {
    if (page_.paged) fs::create_directories(page_.dir / "scenarios");
}

void ReportPass::Add(const ScenarioRecord& s) {
    const json& m = s.metrics;
    const std::string status = m.value("status", ""), name = m.value("name", "");
    const core::ScenarioStatus read = core::ReadScenarioStatus(status);
    ok_ += read == core::ScenarioStatus::kOk ? 1 : 0;
    refused_ += read != core::ScenarioStatus::kOk &&
                        core::ParseScenarioStatus(m.value("expected_status", "")) == read
                    ? 1
                    : 0;
    families_.Add(m);
    if (machine_.is_null() && m.contains("machine")) machine_ = m["machine"];
    if (!m.value("data", "").empty()) data_ = m.value("data", "");
    if (MatchesExpectation(m)) {
        ++matching_;
    } else {
        ++mismatches_;
        mismatch_items_ += MismatchItemHtml(m, page_);
    }
    summary_rows_ += SummaryRowHtml(s, page_);
    for (const TimingRow& r : Timings(m)) {
        if (page_.paged && r.paper <= 0) continue;  // a thousand rows of nothing to compare
        timing_rows_html_ += fmt::format(
            "<tr><td>{}</td><td>{}</td><td class=n>{}</td><td class=n>{}</td><td "
            "class=n>{}</td></tr>\n",
            Html(r.name), Html(r.stage), Seconds(r.ours),
            r.paper > 0 ? Seconds(r.paper) : "&ndash;", Speedup(r));
        timing_rows_md_ +=
            fmt::format("| {} | {} | {} | {} | {} |\n", r.name, r.stage, Seconds(r.ours),
                        r.paper > 0 ? Seconds(r.paper) : "-", Speedup(r));
    }
    table_md_ += fmt::format("| {} | {} | {} | {} | {} |\n", name, status, Labels(m, "labels"),
                             Labels(m, "expected_labels"), MatchesExpectation(m) ? "yes" : "no");
    if (m.contains("quality")) {
        quality_md_ += fmt::format("| {} | {:.3f} | {} | {:.4f} | {:.0f}% |\n", name,
                                   Num(m, "quality", "root_deviation_max_m"),
                                   static_cast<long>(Num(m, "quality", "penetrating_frames")),
                                   Num(m, "quality", "foot_skating_mps"),
                                   100 * Num(m, "comparisons", "foot_skating_reduction"));
    }
    if (read != core::ScenarioStatus::kOk) {
        failures_md_ += fmt::format("\n**{} {}**: {}  \nReproduce: `{}`\n", name, status,
                                    m.value("error", ""), m.value("repro", ""));
    }
    csv_ += MetricsCsvRow(m);
    if (page_.paged)
        WriteScenarioPage(s, page_);
    else
        sections_ += ScenarioSection(s, page_.dir);
}

std::string ReportPass::MachineLine() const {
    const json& m = machine_.is_null() ? json::object() : machine_;
    return fmt::format("{} ({:g} hardware threads), {} build, mocapnav {}",
                       m.value("cpu", "unknown CPU"), m.value("hardware_threads", 0.0),
                       m.value("build_type", "?"), m.value("git_revision", "?"));
}

std::string ReportPass::IndexHtml(const std::string& regression_html) const {
    const size_t n = families_.scenarios();
    std::string h = PageHead("mocapnav: reproduction report");
    h += "<h1>mocapnav reproduction report</h1>\n";
    h += "<p>Arenas-Mena, Hayet and Esteves: motion planning and synthesis for virtual characters "
         "from motion capture, reproduced. Behaviour sequences, timings and quality of every "
         "scenario.</p>\n";
    h += fmt::format("<p class=muted>Machine: {}<br>Data: {}</p>\n", Html(MachineLine()),
                     Html(data_));
    h += fmt::format(
        "<p>{} of {} scenarios ran{}; {} found what their scenes expect (the paper's behaviour "
        "sequence, or a refusal).</p>\n",
        ok_, n,
        refused_ > 0 ? fmt::format(" and {} were refused as their scenes expect", refused_) : "",
        matching_);
    const auto families = families_.Summaries();
    if (families.size() < n)
        h += "<h2 id=\"families\">By family</h2>\n" + FamilyTableHtml(families);
    if (mismatches_ > 0)
        h += fmt::format("<h2 id=\"mismatches\">{} scenarios not as expected</h2>\n<ul>\n{}</ul>\n",
                         mismatches_, mismatch_items_);
    h += "<table class=sortable><tr><th>scenario</th><th>status</th><th>sequence "
         "found</th><th>expected</th><th>wall time</th><th>preview</th></tr>\n" +
         summary_rows_ + "</table>\n" + regression_html;
    h += "<h2>Timings beside the paper's</h2>\n<table><tr><th>scenario</th><th>stage</th>"
         "<th>ours</th><th>paper (standard PC, 2012)</th><th>speed-up</th></tr>\n" +
         timing_rows_html_ +
         "</table>\n<p class=muted>Planning is the roadmap's learning plus the query plus "
         "shortcutting and smoothing, one scenario per thread. The paper gives timings for the "
         "walk-around and composite scenes only.</p>\n";
    return h + sections_ +
           "<p class=muted>Also: <a href=\"report.md\">report.md</a>, <a "
           "href=\"metrics.csv\">metrics.csv</a>.</p>\n</body></html>\n";
}

std::string ReportPass::ReportMd(const std::string& regression_md) const {
    std::string md = "# mocapnav reproduction report\n\n";
    md += fmt::format("Machine: {}  \nData: {}\n\n", MachineLine(), data_);
    const auto families = families_.Summaries();
    if (families.size() < families_.scenarios())
        md += "## By family\n\n" + FamilyTableMd(families) + "\n";
    md += "| scenario | status | sequence found | expected | same |\n|---|---|---|---|---|\n" +
          table_md_ + regression_md;
    md +=
        "\n## Timings beside the paper's\n\n| scenario | stage | ours | paper | speed-up "
        "|\n|---|---|---|---|---|\n" +
        timing_rows_md_;
    md +=
        "\n## Quality\n\n| scenario | root deviation max (m) | penetrating frames | foot skating "
        "(m/s) | skating reduction by IK |\n"
        "|---|---|---|---|---|\n" +
        quality_md_;
    return md + failures_md_;
}

}  // namespace mocapnav::report
