// The planner benchmark's files: OMPL logs, runs.csv, box plots and the report pages.

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/atomic_file.h"
#include "core/build_info.h"
#include "core/markup.h"
#include "planbench/planner_benchmark.h"
#include "report/figure.h"

namespace mocapnav::planbench {
namespace {

namespace fs = std::filesystem;

// The q-quantile (0..1) of `v`, linearly interpolated; NaN when empty.
double Quantile(std::vector<double> v, double q) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    const double pos = q * static_cast<double>(v.size() - 1);
    const size_t i = static_cast<size_t>(pos);
    const double f = pos - static_cast<double>(i);
    return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

struct PlannerSummary {
    std::string planner;
    int runs = 0, solved = 0, matching = 0;
    std::vector<double> time_s, length_m, clearance_m;
    std::string sequence;  // the one found most often
    int sequence_count = 0;
};

std::vector<PlannerSummary> Summarise(const SceneBenchmark& b, const BenchOptions& o) {
    std::vector<PlannerSummary> out;
    for (planner::PlannerKind kind : o.planners) {
        PlannerSummary s;
        s.planner = std::string(planner::PlannerKindName(kind));
        std::map<std::string, int> sequences;
        for (const PlannerRun& r : b.runs) {
            if (r.planner != s.planner) continue;
            ++s.runs;
            s.time_s.push_back(r.time_s);
            if (!r.solved) continue;
            ++s.solved;
            s.matching += r.matches_expected ? 1 : 0;
            s.length_m.push_back(r.length_m);
            s.clearance_m.push_back(r.clearance_m);
            ++sequences[fmt::format("{}", fmt::join(r.labels, "-"))];
        }
        for (const auto& [seq, n] : sequences)
            if (n > s.sequence_count) std::tie(s.sequence, s.sequence_count) = std::tie(seq, n);
        out.push_back(std::move(s));
    }
    return out;
}

std::string RunsCsv(const std::vector<SceneBenchmark>& scenes) {
    std::string csv =
        "scene,planner,seed,solved,status,time_s,learning_s,query_s,simplification_s,"
        "raw_length_m,length_m,clearance_m,labels,matches_expected,chainmail_repairs,"
        "collision_checks,graph_states,graph_motions\n";
    for (const auto& b : scenes)
        for (const PlannerRun& r : b.runs)
            csv += fmt::format(
                "{},{},{},{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.4f},{:.4f},{:.4f},{},{},"
                "{},{},{},{}\n",
                b.scene, r.planner, r.seed, r.solved ? 1 : 0, r.status, r.time_s, r.learning_s,
                r.query_s, r.simplification_s, r.raw_length_m, r.length_m, r.clearance_m,
                fmt::join(r.labels, "-"), r.matches_expected ? 1 : 0, r.chainmail_repairs,
                r.collision_checks, r.graph_states, r.graph_motions);
    return csv;
}

// Box plots of one measure per planner (x = the planner's index), or success bars.
void DrawScene(const SceneBenchmark& b, const std::vector<PlannerSummary>& sums,
               const fs::path& dir) {
    std::string xtics = "set xtics (";
    for (size_t i = 0; i < sums.size(); ++i)
        xtics += fmt::format("{}\"{}\" {}", i ? ", " : "", sums[i].planner, i + 1);
    xtics += ") rotate by -20";
    const std::vector<std::string> common = {xtics,
                                             "set style boxplot outliers pointtype 7",
                                             "set style data boxplot",
                                             "set boxwidth 0.5",
                                             "set style fill solid 0.35 border -1",
                                             fmt::format("set xrange [0.4:{}]", sums.size() + 0.6)};
    auto box_panel = [&](const char* title, const char* ylabel, bool log_y,
                         std::vector<double> PlannerSummary::*field) {
        report::Panel p;
        p.title = fmt::format("{}: {} ({} runs a planner)", b.scene, title, sums.front().runs);
        p.ylabel = ylabel;
        p.legend = false;
        p.extra = common;
        if (log_y) p.extra.push_back("set logscale y");
        for (size_t i = 0; i < sums.size(); ++i) {
            if ((sums[i].*field).empty()) continue;  // gnuplot has no box for no values
            report::Series s;
            s.style = "boxplot";
            static const char* kColors[] = {"#e45756", "#4c78a8", "#54a24b", "#f58518",
                                            "#b279a2", "#72b7b2", "#9d755d"};
            s.color = kColors[i % std::size(kColors)];
            for (double v : sums[i].*field) {
                s.x.push_back(static_cast<double>(i + 1));
                s.y.push_back(v);
            }
            p.series.push_back(std::move(s));
        }
        report::Figure f;
        f.width_px = 720;
        f.height_px = 440;
        f.panels.push_back(std::move(p));
        return f;
    };
    for (const auto& [what, ylabel, log_y, field, file] :
         {std::tuple{"planning time", "seconds (log)", true, &PlannerSummary::time_s, "time"},
          std::tuple{"path length of solved runs", "metres", false, &PlannerSummary::length_m,
                     "length"}}) {
        const fs::path png = dir / fmt::format("fig_{}_{}.png", b.scene, file);
        report::Figure f = box_panel(what, ylabel, log_y, field);
        if (f.panels.front().series.empty()) {
            fs::remove(png);  // nothing solved: no stale figure either
            continue;
        }
        report::RenderFigure(f, png);
    }
    report::Panel p;
    p.title = fmt::format("{}: success rate", b.scene);
    p.ylabel = "% of runs";
    p.yrange = std::pair{0.0, 105.0};
    p.extra = {xtics, "set boxwidth 0.3", "set style fill solid 0.6 border -1",
               fmt::format("set xrange [0.4:{}]", sums.size() + 0.6)};
    // Solved, and solved with the scene's expected behaviour sequence, side by side.
    report::Series solved, matching;
    solved.style = matching.style = "boxes";
    solved.title = "solved";
    solved.color = "#4c78a8";
    matching.title = "expected behaviours";
    matching.color = "#54a24b";
    for (size_t i = 0; i < sums.size(); ++i) {
        const double n = std::max(1, sums[i].runs);
        solved.x.push_back(static_cast<double>(i + 1) - 0.15);
        solved.y.push_back(100.0 * sums[i].solved / n);
        matching.x.push_back(static_cast<double>(i + 1) + 0.15);
        matching.y.push_back(100.0 * sums[i].matching / n);
    }
    p.series.push_back(solved);
    p.series.push_back(matching);
    report::Figure f;
    f.width_px = 720;
    f.height_px = 440;
    f.panels.push_back(std::move(p));
    report::RenderFigure(f, dir / fmt::format("fig_{}_success.png", b.scene));
}

std::string Cell(double v, const char* fmt_spec) {
    return std::isnan(v) ? std::string("&ndash;") : fmt::format(fmt::runtime(fmt_spec), v);
}

}  // namespace

void WriteBenchmark(const std::vector<SceneBenchmark>& scenes, const BenchOptions& o,
                    const std::string& data, const fs::path& dir) {
    fs::create_directories(dir);
    std::string html = fmt::format(
        "<!DOCTYPE html>\n<html lang=en><head><meta charset=utf-8><title>mocapnav: planner "
        "benchmark</title><style>body{{font-family:system-ui,sans-serif;max-width:1200px;margin:"
        "2em auto;padding:0 1em}}table{{border-collapse:collapse}}td,th{{border:1px solid "
        "#ccc;padding:.3em .6em}}td.n{{text-align:right}}img{{width:32%}}.muted{{color:#666}}"
        "</style></head><body>\n<h1>Planner benchmark</h1>\n<p>{} runs a planner and scene, "
        "seeds {}..{}, one thread; OMPL's planners over all 8 DOF stopped at their first "
        "solution or {} s. Time is learning plus query (a first path); length is the final "
        "path's (the PRMs' smoothed, OMPL's as found); clearance is how far every box could "
        "grow and stay clear. Data: {}.</p>\n",
        o.runs, o.first_seed, o.first_seed + static_cast<unsigned>(o.runs) - 1, o.max_time_s,
        core::EscapeMarkup(data));
    std::string md = fmt::format("# Planner benchmark\n\n{} runs a planner and scene. Data: {}.\n",
                                 o.runs, data);
    for (const auto& b : scenes) {
        core::WriteFileAtomic(dir / (b.scene + ".log"), OmplLog(b, o, core::CpuModel()));
        const auto sums = Summarise(b, o);
        DrawScene(b, sums, dir);
        html += fmt::format(
            "<h2>{0}</h2>\n<p class=muted>expected: {1}; OMPL log <a href=\"{0}.log\">{0}.log</a>"
            "</p>\n<table><tr><th>planner</th><th>solved</th><th>time median</th><th>time "
            "quartiles</th><th>length median</th><th>length quartiles</th><th>clearance "
            "median</th><th>sequence found most</th><th>as expected</th></tr>\n",
            core::EscapeMarkup(b.scene),
            b.expected.empty() ? "nothing" : fmt::format("{}", fmt::join(b.expected, "-")));
        md += fmt::format(
            "\n## {}\n\n| planner | solved | time median (s) | time q1-q3 (s) | length median (m) "
            "| clearance median (m) | sequence found most | as expected |\n"
            "|---|---|---|---|---|---|---|---|\n",
            b.scene);
        for (const auto& s : sums) {
            const double tq1 = Quantile(s.time_s, 0.25), tq3 = Quantile(s.time_s, 0.75);
            html += fmt::format(
                "<tr><td>{}</td><td class=n>{}/{}</td><td class=n>{}</td><td class=n>{}&ndash;{}"
                "</td><td class=n>{}</td><td class=n>{}&ndash;{}</td><td class=n>{}</td><td>{}"
                "</td><td class=n>{}/{}</td></tr>\n",
                s.planner, s.solved, s.runs, Cell(Quantile(s.time_s, 0.5), "{:.4f} s"),
                Cell(tq1, "{:.4f}"), Cell(tq3, "{:.4f}"),
                Cell(Quantile(s.length_m, 0.5), "{:.2f} m"),
                Cell(Quantile(s.length_m, 0.25), "{:.2f}"),
                Cell(Quantile(s.length_m, 0.75), "{:.2f}"),
                Cell(Quantile(s.clearance_m, 0.5), "{:.3f} m"), core::EscapeMarkup(s.sequence),
                s.matching, s.runs);
            const auto md_cell = [](double v, const char* spec) {
                return std::isnan(v) ? std::string("-") : fmt::format(fmt::runtime(spec), v);
            };
            md += fmt::format("| {} | {}/{} | {:.4f} | {:.4f}-{:.4f} | {} | {} | {} | {}/{} |\n",
                              s.planner, s.solved, s.runs, Quantile(s.time_s, 0.5), tq1, tq3,
                              md_cell(Quantile(s.length_m, 0.5), "{:.2f}"),
                              md_cell(Quantile(s.clearance_m, 0.5), "{:.3f}"),
                              s.sequence.empty() ? "-" : s.sequence, s.matching, s.runs);
        }
        html += "</table>\n<p>";
        for (const char* fig : {"time", "length", "success"}) {
            const std::string png = fmt::format("fig_{}_{}.png", b.scene, fig);
            if (fs::exists(dir / png)) html += fmt::format("<img alt=\"{}\" src=\"{}\">", fig, png);
        }
        html += "</p>\n";
    }
    html += "<p class=muted>Every run: <a href=\"runs.csv\">runs.csv</a>.</p></body></html>\n";
    core::WriteFileAtomic(dir / "runs.csv", RunsCsv(scenes));
    core::WriteFileAtomic(dir / "index.html", html);
    core::WriteFileAtomic(dir / "report.md", md);
}

}  // namespace mocapnav::planbench
