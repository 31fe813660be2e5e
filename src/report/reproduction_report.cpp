#include "report/reproduction_report.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/markup.h"
#include "core/palette.h"

namespace mocapnav::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string Html(const std::string& s) { return core::EscapeMarkup(s); }

// A path relative to the report, with URL-unsafe characters escaped.
std::string Link(const fs::path& file, const fs::path& out_dir) {
    const std::string rel = fs::relative(file, out_dir).generic_string();
    std::string out;
    for (unsigned char c : rel) {
        if (std::isalnum(c) ||
            std::string_view("-_./~").find(static_cast<char>(c)) != std::string_view::npos)
            out += static_cast<char>(c);
        else
            out += fmt::format("%{:02X}", c);
    }
    return out;
}

double Num(const json& j, const char* a, const char* b) {
    if (!j.contains(a) || !j[a].is_object() || !j[a].contains(b) || !j[a][b].is_number()) return 0;
    return j[a][b].get<double>();
}

std::string Labels(const json& j, const char* key) {
    std::vector<std::string> v;
    if (j.contains(key) && j[key].is_array())
        for (const auto& l : j[key]) v.push_back(l.get<std::string>());
    return fmt::format("{}", fmt::join(v, "-"));
}

std::string Chips(const json& j, const char* key) {
    std::string out;
    if (!j.contains(key) || !j[key].is_array()) return "";
    for (const auto& l : j[key]) {
        const std::string label = l.get<std::string>();
        out += fmt::format("<span class=chip style=\"background:{}\">{}</span>",
                           core::LabelColorHex(label), Html(label));
    }
    return out;
}

double PlanningS(const json& m) {
    return Num(m, "stages_s", "roadmap") + Num(m, "stages_s", "query") +
           Num(m, "stages_s", "smoothing");
}

std::string Seconds(double s) {
    if (s == 0) return "0";
    if (s < 0.001) return fmt::format("{:.1f} µs", 1e6 * s);
    if (s < 1) return fmt::format("{:.2f} ms", 1e3 * s);
    return fmt::format("{:.2f} s", s);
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

constexpr const char* kStyle =
    R"(body{font-family:system-ui,sans-serif;margin:2em auto;max-width:1200px;color:#222;padding:0 1em}
h1{margin-bottom:.2em}h2{border-top:1px solid #ccc;padding-top:1em}
table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:.3em .6em;text-align:left}
th{background:#f3f3f3}td.n{text-align:right;font-variant-numeric:tabular-nums}
.chip{display:inline-block;color:#fff;border-radius:.8em;padding:.05em .6em;margin:0 .1em;font-size:.9em}
.ok{color:#1a7f37}.bad{color:#c62828;font-weight:bold}.grid{display:grid;grid-template-columns:1fr 1fr;gap:1em}
.grid img,video{width:100%;border:1px solid #ddd}img.preview{width:128px;display:block}pre{background:#f6f6f6;padding:.6em;overflow-x:auto}
.muted{color:#666;font-size:.9em})";

// Reports a picture or video that fails to load, on the page and in the console (which is how
// the browser check in CI sees it): a broken link must not pass for a blank figure.
constexpr const char* kMissingFileCheck =
    R"(document.addEventListener('error',function(e){var t=e.target;
if(t&&(t.tagName==='IMG'||t.tagName==='VIDEO')){var s=t.getAttribute('src');console.error('mocapnav report: cannot load '+s);
var p=document.createElement('p');p.className='bad';p.textContent='missing or unplayable: '+s;t.insertAdjacentElement('afterend',p);}},true);)";

std::string ScenarioSection(const ScenarioRecord& s, const fs::path& out_dir) {
    const json& m = s.metrics;
    const std::string status = m.value("status", "unknown");
    const bool ok = status == "ok";
    std::string h = fmt::format("<h2 id=\"{0}\">{0} <span class=\"{1}\">{2}</span></h2>\n",
                                Html(m.value("name", "")), ok ? "ok" : "bad", Html(status));
    if (m.contains("description"))
        h += fmt::format("<p>{}</p>\n", Html(m.value("description", "")));
    if (!ok) {
        h += fmt::format("<p class=bad>{}</p>\n<p>Reproduce with:</p><pre>{}</pre>\n",
                         Html(m.value("error", "")), Html(m.value("repro", "")));
        // A worker that crashed or was killed: the end of what it wrote on stderr.
        if (m.contains("failure") && !m["failure"].value("stderr_tail", "").empty())
            h += fmt::format("<p>The end of its stderr (worker.log):</p><pre>{}</pre>\n",
                             Html(m["failure"].value("stderr_tail", "")));
    }
    if (m.contains("labels")) {
        const bool match = m.value("matches_paper", false);
        h += fmt::format(
            "<table><tr><th>behaviour sequence "
            "found</th><td>{}</td></tr><tr><th>paper</th><td>{}</td></tr>"
            "<tr><th>same</th><td class=\"{}\">{}</td></tr></table>\n",
            Chips(m, "labels"), Chips(m, "expected_labels"), match ? "ok" : "bad",
            match ? "yes" : "no");
    }
    const json outputs = m.value("outputs", json::object());
    auto file = [&](const char* key) -> std::string {
        if (!outputs.contains(key)) return "";
        const fs::path f = s.dir / outputs[key].get<std::string>();
        return fs::exists(f) ? Link(f, out_dir) : "";
    };
    std::string media;
    if (const std::string v = file("video"); !v.empty()) {
        // VP9 in WebM first (any browser), H.264 in MP4 as well.
        const fs::path webm = s.dir / "video.webm";
        media += fmt::format(
            "<div><video controls muted loop preload=metadata>{}<source src=\"{}\" "
            "type=\"video/mp4\"></video><p class=muted>video</p></div>\n",
            fs::exists(webm)
                ? fmt::format("<source src=\"{}\" type=\"video/webm\">", Link(webm, out_dir))
                : "",
            v);
    }
    if (const std::string st = file("strobe"); !st.empty())
        media += fmt::format(
            "<div><img alt=\"strobe\" src=\"{}\"><p class=muted>strobe: the character at evenly "
            "spaced instants</p></div>\n",
            st);
    for (const auto& [key, caption] : std::vector<std::pair<const char*, const char*>>{
             {"top_view",
              "top view: roadmap, searched, shortcut and smoothed paths (Fig. 14a/16a)"},
             {"box_heights", "box heights along the path (Fig. 14b/16b/18a)"},
             {"segments_pca",
              "classified segments among the database in PCA space (Fig. 15a/17a/18b)"},
             {"contacts", "feet and hands over time, contacts marked below zero"}}) {
        if (const std::string f = file(key); !f.empty())
            media += fmt::format("<div><img alt=\"{0}\" src=\"{1}\"><p class=muted>{0}</p></div>\n",
                                 caption, f);
    }
    if (!media.empty()) h += "<div class=grid>\n" + media + "</div>\n";
    if (outputs.contains("transitions") && outputs["transitions"].is_array()) {
        // One sheet per transition: 8 frames from 0.6 s before to 0.8 s after it, from the
        // side over three-quarters behind.
        std::string sheets;
        for (const json& t : outputs["transitions"]) {
            const fs::path f = s.dir / t.get<std::string>();
            if (!fs::exists(f)) continue;
            sheets += fmt::format(
                "<div><img alt=\"transition {0}\" src=\"{1}\" style=\"width:100%\"><p "
                "class=muted>{0}: 0.2 s apart, side over three-quarter view</p></div>\n",
                Html(f.stem().string()), Link(f, out_dir));
        }
        if (!sheets.empty()) h += "<h4>transitions</h4>\n" + sheets;
    }
    if (m.contains("quality") && m["quality"].is_object()) {
        const json& q = m["quality"];
        struct Row {
            const char* what;
            std::string value;
            const char* target;
        };
        const Row rows[] = {
            {"root deviation from the path, max",
             fmt::format("{:.3f} m", q.value("root_deviation_max_m", 0.0)), "&le; 0.15 m"},
            {"frames with a body capsule &gt; 1 cm inside an obstacle",
             fmt::format("{}", q.value("penetrating_frames", 0)), "0"},
            {"foot skating (Zhang et al. 2018)",
             fmt::format("{:.4f} m/s", q.value("foot_skating_mps", 0.0)), ""},
            {"foot skating reduction by the IK pass",
             fmt::format("{:.0f}%", 100 * Num(m, "comparisons", "foot_skating_reduction")),
             "&ge; 50%"},
            {"largest angular speed jump at a transition",
             fmt::format("{:.2f} rad/s", q.value("transition_speed_jump_rad_per_s", 0.0)), ""},
        };
        h += "<table><tr><th>quality</th><th>value</th><th>target</th></tr>\n";
        for (const Row& row : rows)
            h += fmt::format("<tr><td>{}</td><td class=n>{}</td><td>{}</td></tr>\n", row.what,
                             row.value, row.target);
        h += "</table>\n";
    }
    if (m.contains("render")) {
        const json& r = m["render"];
        h += fmt::format(
            "<p class=muted>{} frames rendered, {:.0f} ms a frame, {:.1f} Mrays/s (Embree ISA "
            "{}), character update {:.3f} ms a frame; "
            "scenario wall time {}; seed {}.</p>\n",
            r.value("frames", 0), r.value("render_ms_per_frame", 0.0), r.value("mrays_per_s", 0.0),
            r.value("embree_isa", "?"), r.value("update_ms_per_frame", 0.0),
            Seconds(m.value("wall_s", 0.0)), m.value("seed", 0L));
    }
    const std::vector<std::pair<const char*, const char*>> files = {
        {"plan", "plan.json"},      {"path", "path.csv"},
        {"motion", "motion.bvh"},   {"synthesis", "synthesis.json"},
        {"roadmap", "roadmap.vtp"}, {"ompl_log", "OMPL benchmark log"}};
    std::string links;
    for (const auto& [key, title] : files) {
        if (const std::string f = file(key); !f.empty())
            links += fmt::format(" <a href=\"{}\">{}</a>", f, title);
    }
    if (fs::exists(s.dir / "metrics.json"))
        links +=
            fmt::format(" <a href=\"{}\">metrics.json</a>", Link(s.dir / "metrics.json", out_dir));
    if (!links.empty()) h += "<p class=muted>files:" + links + "</p>\n";
    return h;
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
        return a.metrics.value("batch_index", 0) < b.metrics.value("batch_index", 0);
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
            m.value("seed", 0L), PlanningS(m), Num(m, "planning", "learning_s"),
            Num(m, "stages_s", "query"), Num(m, "stages_s", "smoothing"),
            Num(m, "stages_s", "segmentation"), Num(m, "stages_s", "classification"),
            Num(m, "stages_s", "synthesis"), Num(m, "stages_s", "render"),
            Num(m, "stages_s", "encode"), m.value("wall_s", 0.0),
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

void WriteReport(const std::vector<ScenarioRecord>& scenarios, const fs::path& out_dir) {
    fs::create_directories(out_dir);
    const fs::path dir = fs::absolute(out_dir).lexically_normal();
    const json& machine = Machine(scenarios);
    const std::string machine_line =
        fmt::format("{} ({} hardware threads), {} build, mocapnav {}",
                    machine.value("cpu", "unknown CPU"), machine.value("hardware_threads", 0),
                    machine.value("build_type", "?"), machine.value("git_revision", "?"));
    std::string data;
    for (const auto& s : scenarios) {
        if (!s.metrics.value("data", "").empty()) data = s.metrics.value("data", "");
    }
    const auto timings = Timings(scenarios);
    const auto [regression_html, regression_md] = RegressionSection(dir);
    int ok = 0, matching = 0;
    for (const auto& s : scenarios) {
        ok += s.metrics.value("status", "") == "ok" ? 1 : 0;
        matching += s.metrics.value("matches_paper", false) ? 1 : 0;
    }

    // index.html
    std::string h = fmt::format(
        "<!DOCTYPE html>\n<html lang=en><head><meta charset=utf-8><title>mocapnav: reproduction "
        "report</title>\n<style>{}</style>\n<script>{}</script></head><body>\n",
        kStyle, kMissingFileCheck);
    h += "<h1>mocapnav reproduction report</h1>\n";
    h += "<p>Arenas-Mena, Hayet and Esteves: motion planning and synthesis for virtual characters "
         "from motion capture, "
         "reproduced. Behaviour sequences, timings and quality of every scenario.</p>\n";
    h +=
        fmt::format("<p class=muted>Machine: {}<br>Data: {}</p>\n", Html(machine_line), Html(data));
    h += fmt::format("<p>{} of {} scenarios ran; {} found the paper's behaviour sequence.</p>\n",
                     ok, scenarios.size(), matching);
    h += "<table><tr><th>scenario</th><th>status</th><th>sequence found</th><th>paper</th><th>wall "
         "time</th><th>preview</th></tr>\n";
    for (const auto& s : scenarios) {
        const json& m = s.metrics;
        const fs::path preview = s.dir / "preview.webp";  // the looping preview of the video
        h += fmt::format(
            "<tr><td><a href=\"#{0}\">{0}</a></td><td "
            "class=\"{1}\">{2}</td><td>{3}</td><td>{4}</td><td class=n>{5}</td><td>{6}</td></tr>\n",
            Html(m.value("name", "")), m.value("status", "") == "ok" ? "ok" : "bad",
            Html(m.value("status", "")), Chips(m, "labels"), Chips(m, "expected_labels"),
            Seconds(m.value("wall_s", 0.0)),
            fs::exists(preview)
                ? fmt::format("<img class=preview alt=\"preview\" src=\"{}\">", Link(preview, dir))
                : "");
    }
    h += "</table>\n" + regression_html + "<h2>Timings beside the paper's</h2>\n";
    h += "<table><tr><th>scenario</th><th>stage</th><th>ours</th><th>paper (standard PC, "
         "2012)</th><th>speed-up</th></tr>\n";
    for (const auto& r : timings) {
        h += fmt::format(
            "<tr><td>{}</td><td>{}</td><td class=n>{}</td><td class=n>{}</td><td "
            "class=n>{}</td></tr>\n",
            Html(r.name), Html(r.stage), Seconds(r.ours),
            r.paper > 0 ? Seconds(r.paper) : "&ndash;", Speedup(r));
    }
    h += "</table>\n<p class=muted>Planning is the roadmap's learning plus the query plus "
         "shortcutting and smoothing, one "
         "scenario per thread. The paper gives timings for the walk-around and composite scenes "
         "only.</p>\n";
    for (const auto& s : scenarios) h += ScenarioSection(s, dir);
    h += "<p class=muted>Also: <a href=\"report.md\">report.md</a>, <a "
         "href=\"metrics.csv\">metrics.csv</a>.</p>\n</body></html>\n";
    core::WriteFileAtomic(dir / "index.html", h);

    // report.md
    std::string md = "# mocapnav reproduction report\n\n";
    md += fmt::format("Machine: {}  \nData: {}\n\n", machine_line, data);
    md += "| scenario | status | sequence found | paper | same |\n|---|---|---|---|---|\n";
    for (const auto& s : scenarios) {
        const json& m = s.metrics;
        md += fmt::format("| {} | {} | {} | {} | {} |\n", m.value("name", ""),
                          m.value("status", ""), Labels(m, "labels"), Labels(m, "expected_labels"),
                          m.value("matches_paper", false) ? "yes" : "no");
    }
    md += regression_md;
    md +=
        "\n## Timings beside the paper's\n\n| scenario | stage | ours | paper | speed-up "
        "|\n|---|---|---|---|---|\n";
    for (const auto& r : timings) {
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
    core::WriteFileAtomic(dir / "report.md", md);
    core::WriteFileAtomic(dir / "metrics.csv", MetricsCsv(scenarios));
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

}  // namespace mocapnav::report
