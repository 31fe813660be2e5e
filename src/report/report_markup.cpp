#include "report/report_markup.h"

#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "core/markup.h"
#include "core/palette.h"

namespace mocapnav::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kStyle =
    R"(body{font-family:system-ui,sans-serif;margin:2em auto;max-width:1200px;color:#222;padding:0 1em}
h1{margin-bottom:.2em}h2{border-top:1px solid #ccc;padding-top:1em}
table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:.3em .6em;text-align:left}
th{background:#f3f3f3}td.n{text-align:right;font-variant-numeric:tabular-nums}
.chip{display:inline-block;color:#fff;border-radius:.8em;padding:.05em .6em;margin:0 .1em;font-size:.9em}
.ok{color:#1a7f37}.bad{color:#c62828;font-weight:bold}.grid{display:grid;grid-template-columns:1fr 1fr;gap:1em}
.grid img,video{width:100%;border:1px solid #ddd}img.preview{width:128px;display:block}pre{background:#f6f6f6;padding:.6em;overflow-x:auto}
.muted{color:#666;font-size:.9em}table.sortable th{cursor:pointer}tr.total td{font-weight:bold})";

// Reports a picture or video that fails to load, on the page and in the console (which is how
// the browser check in CI sees it): a broken link must not pass for a blank figure.
constexpr const char* kMissingFileCheck =
    R"(document.addEventListener('error',function(e){var t=e.target;
if(t&&(t.tagName==='IMG'||t.tagName==='VIDEO')){var s=t.getAttribute('src');console.error('mocapnav report: cannot load '+s);
var p=document.createElement('p');p.className='bad';p.textContent='missing or unplayable: '+s;t.insertAdjacentElement('afterend',p);}},true);)";

// Tables of class "sortable" sort by a column when its header is clicked (numbers as numbers,
// a second click reverses), so a summary of a thousand scenarios can be ordered by status,
// family or time without a server.
constexpr const char* kSortableTables =
    R"(document.addEventListener('click',function(e){var th=e.target.closest('table.sortable th');if(!th)return;
var tb=th.closest('table'),i=Array.prototype.indexOf.call(th.parentNode.children,th),rows=Array.prototype.slice.call(tb.rows,1);
var d=th.dataset.dir==='asc'?-1:1;th.dataset.dir=d>0?'asc':'desc';
var key=function(r){var t=r.cells[i]?r.cells[i].textContent.trim():'';var n=parseFloat(t);return isNaN(n)?t:n;};
rows.sort(function(a,b){var x=key(a),y=key(b);if(typeof x===typeof y)return (x<y?-1:x>y?1:0)*d;return (typeof x==='number'?-1:1)*d;});
rows.forEach(function(r){r.parentNode.appendChild(r);});
tb.querySelectorAll('tr.total').forEach(function(r){r.parentNode.appendChild(r);});});)";

}  // namespace

std::string Html(const std::string& s) { return core::EscapeMarkup(s); }

std::string Link(const fs::path& file, const fs::path& from_dir) {
    const std::string rel = fs::relative(file, from_dir).generic_string();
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
std::string PageHead(const std::string& title) {
    return fmt::format(
        "<!DOCTYPE html>\n<html lang=en><head><meta charset=utf-8><title>{}</title>\n"
        "<style>{}</style>\n<script>{}\n{}</script></head><body>\n",
        Html(title), kStyle, kMissingFileCheck, kSortableTables);
}

}  // namespace mocapnav::report
