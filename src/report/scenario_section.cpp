#include "report/scenario_section.h"

#include <algorithm>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "core/scenario_status.h"
#include "report/figure.h"
#include "report/report_markup.h"

namespace mocapnav::report {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// How each crawl rests on the floor (synthesis.json's behaviours.crawl.support), against the
// issue's targets: the supports down within 3 cm, sliding no more than walking feet skate.
std::string CrawlSupportTable(const json& m) {
    if (!m.contains("crawl_support") || !m["crawl_support"].is_array()) return "";
    std::string h = "<table><tr><th>crawl supports</th><th>value</th><th>target</th></tr>\n";
    for (const json& c : m["crawl_support"]) {
        const double frames = c.value("crawling_frames", 0.0);
        auto share = [&](const char* key) {
            return fmt::format("{:g} of {:g} frames", c.value(key, 0.0), frames);
        };
        auto slide = [&](const std::string& key) {
            return fmt::format("{:.4f}; {:.4f} m/s", c.value(key + "_mps", 0.0),
                               c.value(key + "_max_mps", 0.0));
        };
        const char* in_contact = "in contact frames";
        const char* walking = "&le; the feet's skating in walking";
        struct Row {
            const char* what;
            std::string value;
            const char* target;
        };
        const Row rows[] = {
            {"a knee within 3 cm of the floor", share("knees_on_floor_frames"), in_contact},
            {"a forearm or hand within 3 cm of the floor",
             share("forearms_or_hands_on_floor_frames"), in_contact},
            {"knee slide (mean; the worst knee)", slide("knee_slide"), walking},
            {"forearm or hand slide (mean; the worst joint)", slide("forearm_or_hand_slide"),
             walking},
            {"fastest arm joint about the pelvis",
             fmt::format("{:.1f} m/s", c.value("arm_speed_max_mps", 0.0)),
             "&lt; 5 m/s: no jump in a frame"},
            {"deepest under the floor (knee, forearm or hand)",
             fmt::format("{:.3f} m, {} frames over 1 cm", c.value("under_floor_max_m", 0.0),
                         c.value("under_floor_frames", 0.0)),
             "0"},
        };
        for (const Row& r : rows)
            h += fmt::format("<tr><td>{}</td><td class=n>{}</td><td>{}</td></tr>\n", r.what,
                             r.value, r.target);
    }
    return h + "</table>\n";
}

// The heading with the status, the description, and for a failure what went wrong.
std::string StatusBlock(const json& m, bool ok) {
    std::string h = fmt::format("<h2 id=\"{0}\">{0} <span class=\"{1}\">{2}</span></h2>\n",
                                Html(m.value("name", "")), ok ? "ok" : "bad",
                                Html(m.value("status", "unknown")));
    if (m.contains("description"))
        h += fmt::format("<p>{}</p>\n", Html(m.value("description", "")));
    if (ok) return h;
    h += fmt::format("<p class=bad>{}</p>\n<p>Reproduce with:</p><pre>{}</pre>\n",
                     Html(m.value("error", "")), Html(m.value("repro", "")));
    // A worker that crashed or was killed: the end of what it wrote on stderr.
    if (m.contains("failure") && !m["failure"].value("stderr_tail", "").empty())
        h += fmt::format("<p>The end of its stderr (worker.log):</p><pre>{}</pre>\n",
                         Html(m["failure"].value("stderr_tail", "")));
    return h;
}

// The behaviour sequence found beside the paper's.
std::string BehaviourTable(const json& m) {
    if (!m.contains("labels")) return "";
    const bool match = m.value("matches_paper", false);
    return fmt::format(
        "<table><tr><th>behaviour sequence "
        "found</th><td>{}</td></tr><tr><th>paper</th><td>{}</td></tr>"
        "<tr><th>same</th><td class=\"{}\">{}</td></tr></table>\n",
        Chips(m, "labels"), Chips(m, "expected_labels"), match ? "ok" : "bad",
        match ? "yes" : "no");
}

// The scenario's output files, as links from the page.
class ScenarioFiles {
  public:
    ScenarioFiles(const ScenarioRecord& s, const fs::path& page_dir)
        : s_(s),
          page_dir_(page_dir),
          outputs_(s.metrics.value("outputs", json::object())),
          undrawn_(UndrawnFigures(s.dir)) {}

    // The link to outputs[key], "" unless it names a file that is there.
    std::string Link(const char* key) const {
        if (!outputs_.contains(key) || !outputs_[key].is_string()) return "";
        const fs::path f = s_.dir / outputs_[key].get<std::string>();
        return fs::exists(f) ? report::Link(f, page_dir_) : "";
    }
    // A figure whose PNG is missing or older than its script is not shown (it would be
    // another run's): `mocapnav report --figures` draws it.
    std::string Figure(const char* key) const {
        const std::string f = Link(key);
        if (f.empty()) return "";
        const fs::path name = fs::path(outputs_[key].get<std::string>()).filename();
        const bool stale = std::any_of(undrawn_.begin(), undrawn_.end(),
                                       [&](const fs::path& u) { return u.filename() == name; });
        return stale ? "" : f;
    }
    std::string LinkTo(const fs::path& file) const { return report::Link(file, page_dir_); }
    const json& outputs() const { return outputs_; }
    size_t undrawn() const { return undrawn_.size(); }

  private:
    const ScenarioRecord& s_;
    const fs::path& page_dir_;
    const json outputs_;
    const std::vector<fs::path> undrawn_;
};

// The video, the strobe picture and the figures, in a grid.
std::string MediaGrid(const ScenarioRecord& s, const ScenarioFiles& files) {
    std::string media;
    if (const std::string v = files.Link("video"); !v.empty()) {
        // VP9 in WebM first (any browser), H.264 in MP4 as well.
        const fs::path webm = s.dir / "video.webm";
        media += fmt::format(
            "<div><video controls muted loop preload=metadata>{}<source src=\"{}\" "
            "type=\"video/mp4\"></video><p class=muted>video</p></div>\n",
            fs::exists(webm)
                ? fmt::format("<source src=\"{}\" type=\"video/webm\">", files.LinkTo(webm))
                : "",
            v);
    }
    if (const std::string st = files.Link("strobe"); !st.empty())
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
        if (const std::string f = files.Figure(key); !f.empty())
            media += fmt::format("<div><img alt=\"{0}\" src=\"{1}\"><p class=muted>{0}</p></div>\n",
                                 caption, f);
    }
    std::string h = media.empty() ? "" : "<div class=grid>\n" + media + "</div>\n";
    if (files.undrawn() > 0)
        h += fmt::format(
            "<p class=muted>{} figures are written as data and scripts, not yet drawn: "
            "<code>mocapnav report {} --figures</code> draws them.</p>\n",
            files.undrawn(), Html(s.dir.parent_path().string()));
    return h;
}

// One contact sheet per transition: 8 frames from 0.6 s before to 0.8 s after it, from the
// side over three-quarters behind.
std::string TransitionSheets(const ScenarioRecord& s, const ScenarioFiles& files) {
    const json& outputs = files.outputs();
    if (!outputs.contains("transitions") || !outputs["transitions"].is_array()) return "";
    std::string sheets;
    for (const json& t : outputs["transitions"]) {
        const fs::path f = s.dir / t.get<std::string>();
        if (!fs::exists(f)) continue;
        sheets += fmt::format(
            "<div><img alt=\"transition {0}\" src=\"{1}\" style=\"width:100%\"><p "
            "class=muted>{0}: 0.2 s apart, side over three-quarter view</p></div>\n",
            Html(f.stem().string()), files.LinkTo(f));
    }
    return sheets.empty() ? "" : "<h4>transitions</h4>\n" + sheets;
}

// Still frames before and after a change at the same frame numbers, where
// tools/before_after.sh left them (before_after/before_NNNNN.png beside after_NNNNN.png).
std::string BeforeAfter(const ScenarioRecord& s, const ScenarioFiles& files) {
    const fs::path dir = s.dir / "before_after";
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return "";
    std::vector<std::string> frames;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        const std::string name = e.path().filename().string();
        if (name.rfind("before_", 0) == 0 && fs::exists(dir / ("after_" + name.substr(7))))
            frames.push_back(name.substr(7));
    }
    std::sort(frames.begin(), frames.end());
    std::string rows;
    for (const std::string& f : frames) {
        const std::string number = fs::path(f).stem().string();
        rows += fmt::format(
            "<div><img alt=\"before, frame {0}\" src=\"{1}\"><p class=muted>before, frame "
            "{0}</p></div>\n<div><img alt=\"after, frame {0}\" src=\"{2}\"><p "
            "class=muted>after, frame {0}</p></div>\n",
            std::stoi(number), files.LinkTo(dir / ("before_" + f)),
            files.LinkTo(dir / ("after_" + f)));
    }
    return rows.empty() ? "" : "<h4>before and after</h4>\n<div class=grid>\n" + rows + "</div>\n";
}

// The motion's quality against the targets synthesis.json states (metrics.json's "targets").
std::string QualityTable(const json& m) {
    if (!m.contains("quality") || !m["quality"].is_object()) return "";
    const json& q = m["quality"];
    const json targets = m.value("targets", json::object());
    // "&le; 0.15 m" from the target `key` times `scale`, "&ndash;" when there is none.
    auto target = [&](const char* key, const char* relation, double scale, const char* unit) {
        if (!targets.contains(key) || !targets[key].is_number()) return std::string("&ndash;");
        return fmt::format("{}{:g}{}", relation, scale * targets[key].get<double>(), unit);
    };
    struct Row {
        const char* what;
        std::string value, target;
    };
    const Row rows[] = {
        {"root deviation from the path, max",
         fmt::format("{:.3f} m", q.value("root_deviation_max_m", 0.0)),
         target("root_deviation_max_m", "&le; ", 1, " m")},
        {"frames with a body capsule &gt; 1 cm inside an obstacle",
         fmt::format("{:g}", q.value("penetrating_frames", 0.0)),
         target("penetrating_frames", "", 1, "")},
        {"foot skating (Zhang et al. 2018)",
         fmt::format("{:.4f} m/s", q.value("foot_skating_mps", 0.0)),
         target("foot_skating_mps", "&le; ", 1, " m/s")},
        {"foot skating reduction by the IK pass",
         fmt::format("{:.0f}%", 100 * Num(m, "comparisons", "foot_skating_reduction")),
         target("foot_skating_reduction", "&ge; ", 100, "%")},
        {"largest angular speed jump at a transition",
         fmt::format("{:.2f} rad/s", q.value("transition_speed_jump_rad_per_s", 0.0)),
         target("transition_speed_jump_rad_per_s", "&le; ", 1, " rad/s")},
        {"largest one-frame pelvis step",
         fmt::format("{:.1f} mm", 1000 * q.value("pelvis_step_max_m", 0.0)),
         target("pelvis_step_max_m", "&le; ", 1000, " mm")},
    };
    std::string h = "<table><tr><th>quality</th><th>value</th><th>target</th></tr>\n";
    for (const Row& row : rows)
        h += fmt::format("<tr><td>{}</td><td class=n>{}</td><td>{}</td></tr>\n", row.what,
                         row.value, row.target);
    return h + "</table>\n";
}

// The rendering's speed and the scenario's wall time.
std::string RenderLine(const json& m) {
    if (!m.contains("render")) return "";
    const json& r = m["render"];
    return fmt::format(
        "<p class=muted>{:g} frames rendered, {:.0f} ms a frame, {:.1f} Mrays/s (Embree ISA "
        "{}), character update {:.3f} ms a frame; "
        "scenario wall time {}; seed {}.</p>\n",
        r.value("frames", 0.0), r.value("render_ms_per_frame", 0.0), r.value("mrays_per_s", 0.0),
        r.value("embree_isa", "?"), r.value("update_ms_per_frame", 0.0),
        Seconds(m.value("wall_s", 0.0)), m.contains("seed") ? m["seed"].dump() : "?");
}

// The skinned body's checks over every frame (render.json's `body`), as a clause.
std::string SkinnedBodyChecks(const json& b) {
    return fmt::format(
        "; skinned body of {} triangles: deepest part in another {:.1f} cm ({}), deepest fold "
        "at a hip or shoulder {:.1f} cm, volume within {:.1f}%, lowest point {:.1f} cm",
        b.value("triangles", 0), 100 * b.value("interpenetration_max_m", 0.0),
        Html(b.value("interpenetration_parts", "")), 100 * b.value("fold_max_m", 0.0),
        100 * b.value("volume_deviation_max", 0.0), 100 * b.value("lowest_point_m", 0.0));
}

// What the character was drawn as, how it shows and its body's checks (render.json's).
std::string BodyLine(const json& m) {
    if (!m.contains("render") || !m["render"].is_object()) return "";
    const json& r = m["render"];
    std::string h;
    if (r.contains("character_visible_fraction") && r["character_visible_fraction"].is_object()) {
        const json& v = r["character_visible_fraction"];
        h += fmt::format("character seen: {:.0f}% of its silhouette at least, {:.0f}% on average",
                         100 * v.value("min", 0.0), 100 * v.value("mean", 0.0));
        if (r.value("cutaway_frames", 0) > 0)
            h += fmt::format(" ({} frames cut away)", r.value("cutaway_frames", 0));
    }
    if (r.contains("body") && r["body"].is_object() && r["body"].value("kind", "") == "skinned")
        h += SkinnedBodyChecks(r["body"]);
    return h.empty() ? "" : "<p class=muted>" + h + "</p>\n";
}

// Links to the data files.
std::string FileLinks(const ScenarioRecord& s, const ScenarioFiles& files) {
    const std::vector<std::pair<const char*, const char*>> kinds = {
        {"plan", "plan.json"},      {"path", "path.csv"},
        {"motion", "motion.bvh"},   {"synthesis", "synthesis.json"},
        {"roadmap", "roadmap.vtp"}, {"ompl_log", "OMPL benchmark log"}};
    std::string links;
    for (const auto& [key, title] : kinds) {
        if (const std::string f = files.Link(key); !f.empty())
            links += fmt::format(" <a href=\"{}\">{}</a>", f, title);
    }
    if (fs::exists(s.dir / "metrics.json"))
        links +=
            fmt::format(" <a href=\"{}\">metrics.json</a>", files.LinkTo(s.dir / "metrics.json"));
    return links.empty() ? "" : "<p class=muted>files:" + links + "</p>\n";
}

}  // namespace

std::string ScenarioSection(const ScenarioRecord& s, const fs::path& page_dir) {
    const json& m = s.metrics;
    const bool ok = core::ReadScenarioStatus(m.value("status", "")) == core::ScenarioStatus::kOk;
    const ScenarioFiles files(s, page_dir);
    return StatusBlock(m, ok) + BehaviourTable(m) + MediaGrid(s, files) + BeforeAfter(s, files) +
           TransitionSheets(s, files) + QualityTable(m) + CrawlSupportTable(m) + RenderLine(m) +
           BodyLine(m) + FileLinks(s, files);
}
}  // namespace mocapnav::report
