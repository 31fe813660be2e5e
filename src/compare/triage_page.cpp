#include "compare/triage_page.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/markup.h"

namespace mocapnav::compare {
namespace {

namespace fs = std::filesystem;

constexpr size_t kMaxShownFrames = 24;  // a scenario's frames shown in full, worst first

std::string Html(const std::string& s) { return core::EscapeMarkup(s); }

int Rank(const std::string& status) { return status == "fail" ? 2 : status == "warn" ? 1 : 0; }

constexpr const char* kStyle =
    R"(body{font-family:system-ui,sans-serif;margin:1.5em auto;max-width:1300px;color:#222;padding:0 1em}
h2{border-top:1px solid #ccc;padding-top:.8em}.fail{color:#c62828}.warn{color:#b26a00}.pass{color:#1a7f37}
.badge{font-weight:bold;text-transform:uppercase}pre{background:#f6f6f6;padding:.6em;overflow-x:auto}
table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #ccc;padding:.2em .5em;text-align:left;font-size:.92em}
.trio{display:grid;grid-template-columns:repeat(3,1fr);gap:.5em}.trio img{width:100%;border:1px solid #ddd}
.swap{position:relative;display:inline-block;width:100%;max-width:640px}.swap img{width:100%;display:block}
.swap img.top{position:absolute;left:0;top:0;clip-path:inset(0 0 0 var(--pos,50%))}
.swap input{width:100%}figure{margin:0}figcaption{font-size:.85em;color:#555}
.bar{position:sticky;top:0;background:#fff;padding:.4em 0;border-bottom:1px solid #ddd}
.frame{border:1px solid #eee;padding:.5em;margin:.6em 0})";

// In <head>, so it listens before the first picture can fail to load.
constexpr const char* kMissingImageCheck =
    R"(document.addEventListener('error',function(e){var t=e.target;if(t&&t.tagName==='IMG'){
console.error('mocapnav compare: cannot load '+t.getAttribute('src'));}},true);)";

constexpr const char* kScript =
    R"(function filter(){var q=document.getElementById('q').value.toLowerCase();
document.querySelectorAll('section.scenario').forEach(function(s){
var on=document.getElementById('show-'+s.dataset.status).checked;
s.style.display=(on&&s.dataset.name.toLowerCase().indexOf(q)>=0)?'':'none';});}
function copyAccept(){navigator.clipboard&&navigator.clipboard.writeText(document.getElementById('accept').textContent);})";

// A chart of one measure over the frames: points coloured by the frame's status, the warn
// and fail levels dashed, each point's value in its tooltip.
template <typename Get>
std::string Chart(const ScenarioComparison& s, const std::string& label, Get get, double warn,
                  double fail, double lo, double hi) {
    // Higher-is-better measures keep their range ([lo, hi] is where the levels are); others
    // widen to their largest value.
    constexpr double kW = 600, kH = 110, kPad = 4;
    const size_t n = s.frames.size();
    if (!(warn > fail))
        for (const FrameResult& f : s.frames) hi = std::max(hi, get(f));
    const auto x = [&](size_t i) {
        return kPad + (kW - 2 * kPad) * (n > 1 ? double(i) / double(n - 1) : 0.5);
    };
    const auto y = [&](double v) {
        const double t = std::clamp((v - lo) / (hi - lo), 0.0, 1.0);
        return kH - kPad - (kH - 2 * kPad) * t;
    };
    std::string svg = fmt::format(
        "<figure><svg viewBox=\"0 0 {} {}\" width=\"{}\" height=\"{}\" role=\"img\">"
        "<rect width=\"100%\" height=\"100%\" fill=\"#fafafa\"/>",
        kW, kH, kW, kH);
    for (const auto& [level, color] : {std::pair{warn, "#b26a00"}, std::pair{fail, "#c62828"}})
        if (std::isfinite(level))
            svg += fmt::format(
                "<line x1=\"0\" x2=\"{}\" y1=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" "
                "stroke-dasharray=\"4 3\"/>",
                kW, y(level), y(level), color);
    std::string line;
    for (size_t i = 0; i < n; ++i) line += fmt::format("{:.1f},{:.1f} ", x(i), y(get(s.frames[i])));
    svg += fmt::format("<polyline fill=\"none\" stroke=\"#888\" points=\"{}\"/>", line);
    for (size_t i = 0; i < n; ++i) {
        const FrameResult& f = s.frames[i];
        svg += fmt::format(
            "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"2.5\" class=\"{}\" fill=\"currentColor\">"
            "<title>{} {}: {:.5g}</title></circle>",
            x(i), y(get(f)), f.status, Html(f.file), Html(label), get(f));
    }
    return svg +
           fmt::format(
               "</svg><figcaption>{} per frame (dashed: warn and fail)</figcaption></figure>\n",
               Html(label));
}

// Copies a frame file into images/ and returns its path relative to the page.
std::string CopyImage(const fs::path& from, const fs::path& dir, const std::string& name) {
    const fs::path rel = fs::path("images") / name;
    fs::create_directories((dir / rel).parent_path());
    core::TempFile temp(dir / rel);
    fs::copy_file(from, temp.path(), fs::copy_options::overwrite_existing);
    temp.Commit();
    return rel.string();
}

std::string FrameViewer(const ScenarioComparison& s, const FrameResult& f, const fs::path& dir) {
    // The extension of the file shown (a video's frames are saved as PNG).
    const std::string stem = fs::path(f.file).stem().string(),
                      ext = f.baseline.extension().string();
    const std::string base = CopyImage(f.baseline, dir, s.name + "/baseline_" + stem + ext);
    const std::string cand = CopyImage(f.candidate, dir, s.name + "/candidate_" + stem + ext);
    std::string diff = f.difference_map;
    if (diff.empty()) {
        diff = (fs::path("images") / s.name / ("difference_" + stem + ".png")).string();
        fs::create_directories((dir / diff).parent_path());
        WriteDifferenceMap(ReadFrame(f.baseline), ReadFrame(f.candidate), 0.1, dir / diff);
    }
    const FrameMetrics& m = f.metrics;
    std::string h = fmt::format(
        "<div class=\"frame\" id=\"{0}-{1}\"><b>{2}</b> <span class=\"badge {3}\">{3}</span> "
        "PSNR {4:.2f} dB, SSIM {5:.5f}, max {6:.3f} at ({7}, {8}), over threshold {9:.5f}, "
        "FLIP {10:.5f}",
        Html(s.name), f.index, Html(f.file), f.status, m.psnr_db, m.ssim, m.max_abs, m.max_x,
        m.max_y, m.fail_fraction, m.flip);
    if (f.noise)
        h +=
            fmt::format(", noise: {:.6f} of the pixels significant (max t {:.1f}, critical {:.1f})",
                        f.noise->significant_fraction, f.noise->max_t, f.noise->critical_t);
    h += fmt::format(
        "<div class=\"trio\"><figure><img src=\"{0}\" "
        "alt=\"baseline\"><figcaption>baseline</figcaption>"
        "</figure><figure><img src=\"{1}\" "
        "alt=\"candidate\"><figcaption>candidate</figcaption></figure>"
        "<figure><img src=\"{2}\" alt=\"difference\"><figcaption>difference (black: none, white: "
        "large)</figcaption></figure></div>"
        "<div class=\"swap\"><img src=\"{0}\" alt=\"baseline\"><img class=\"top\" src=\"{1}\" "
        "alt=\"candidate\"><input type=\"range\" min=\"0\" max=\"100\" value=\"50\" "
        "aria-label=\"swap baseline (left) and candidate (right)\" "
        "oninput=\"this.parentNode.style.setProperty('--pos',this.value+'%')\"></div>"
        "<figcaption>slide: baseline on the left, candidate on the right</figcaption></div>\n",
        Html(base), Html(cand), Html(diff));
    return h;
}

std::string ScenarioSection(const ScenarioComparison& s, const fs::path& dir) {
    std::string h = fmt::format(
        "<section class=\"scenario\" data-name=\"{0}\" data-status=\"{1}\"><h2 id=\"{0}\">{0} "
        "<span class=\"badge {1}\">{1}</span> <small>{2} frames{3}</small></h2>\n",
        Html(s.name), s.status, s.frames.size(), s.isa.empty() ? "" : ", ISA " + Html(s.isa));
    std::vector<const Check*> checks;
    for (const Check& c : s.checks) checks.push_back(&c);
    std::stable_sort(checks.begin(), checks.end(), [](const Check* a, const Check* b) {
        return Rank(a->status) > Rank(b->status);
    });
    h += "<table><tr><th>check</th><th>status</th><th>measured</th></tr>\n";
    for (const Check* c : checks)
        h += fmt::format("<tr><td>{}</td><td class=\"badge {}\">{}</td><td>{}</td></tr>\n",
                         Html(c->name), c->status, c->status, Html(c->message));
    h += "</table>\n";
    if (s.frames.empty()) return h + "</section>\n";
    const Tolerances& t = s.tolerances;
    if (s.frames.front().noise) {
        const Level& l = t.noise.significant_fraction;
        h += Chart(
            s, "share of significant pixels (noise test)",
            [](const FrameResult& f) { return f.noise ? f.noise->significant_fraction : 0.0; },
            l.warn, l.fail, 0, 2 * l.fail);
    } else {
        h += Chart(
            s, "share of pixels over the threshold",
            [](const FrameResult& f) { return f.metrics.fail_fraction; }, t.fail_fraction.warn,
            t.fail_fraction.fail, 0, 2 * t.fail_fraction.fail);
    }
    h += Chart(
        s, "PSNR (dB)", [](const FrameResult& f) { return f.metrics.psnr_db; }, t.psnr_db.warn,
        t.psnr_db.fail, 20, 60);
    h += Chart(
        s, "SSIM", [](const FrameResult& f) { return f.metrics.ssim; }, t.ssim.warn, t.ssim.fail,
        0.9, 1.0);
    // The frames to show: every failing or warning one (worst first, capped), else the worst.
    std::vector<const FrameResult*> shown;
    for (const FrameResult& f : s.frames) shown.push_back(&f);
    std::stable_sort(shown.begin(), shown.end(), [](const FrameResult* a, const FrameResult* b) {
        if (Rank(a->status) != Rank(b->status)) return Rank(a->status) > Rank(b->status);
        return a->metrics.psnr_db < b->metrics.psnr_db;
    });
    const size_t bad = static_cast<size_t>(std::count_if(
        s.frames.begin(), s.frames.end(), [](const FrameResult& f) { return f.status != "pass"; }));
    const size_t count = std::clamp<size_t>(bad, 1, kMaxShownFrames);
    if (bad > count)
        h += fmt::format("<p>The {} worst of the {} frames that fail or warn:</p>\n", count, bad);
    else if (bad == 0)
        h += "<p>Its worst frame (every frame passes):</p>\n";
    for (size_t i = 0; i < count; ++i) h += FrameViewer(s, *shown[i], dir);
    return h + "</section>\n";
}

}  // namespace

void WriteTriagePage(const Comparison& c, const std::string& accept_command, const fs::path& dir) {
    std::vector<const ScenarioComparison*> order;
    for (const ScenarioComparison& s : c.scenarios) order.push_back(&s);
    std::stable_sort(order.begin(), order.end(), [](const auto* a, const auto* b) {
        return Rank(a->status) > Rank(b->status);
    });
    int counts[3] = {};
    for (const auto* s : order) ++counts[Rank(s->status)];
    std::string h = fmt::format(
        "<!doctype html><html lang=\"en\"><head><meta charset=\"utf-8\">"
        "<title>mocapnav compare: {0}</title><style>{1}</style><script>{8}</script></head><body>\n"
        "<h1>mocapnav compare: <span class=\"badge {0}\">{0}</span></h1>\n"
        "<p>{2} fail, {3} warn, {4} pass; compared on {5} in {6:.1f} s.</p>\n"
        "<p>To accept the candidate as the new baseline:</p><pre id=\"accept\">{7}</pre>"
        "<button onclick=\"copyAccept()\">copy</button>\n"
        "<div class=\"bar\"><input id=\"q\" placeholder=\"filter scenarios\" "
        "oninput=\"filter()\"> ",
        c.status, kStyle, counts[2], counts[1], counts[0], Html(c.machine), c.seconds,
        Html(accept_command), kMissingImageCheck);
    for (const char* st : {"fail", "warn", "pass"})
        h += fmt::format(
            "<label class=\"{0}\"><input type=\"checkbox\" id=\"show-{0}\" checked "
            "onchange=\"filter()\"> {0}</label> ",
            st);
    h += "</div>\n";
    for (const auto* s : order) h += ScenarioSection(*s, dir);
    h += fmt::format("<script>{}</script></body></html>\n", kScript);
    core::WriteFileAtomic(dir / "index.html", h);
}

}  // namespace mocapnav::compare
