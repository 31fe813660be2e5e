#include "report/figure.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <thread>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/palette.h"
#include "report/process.h"

namespace mocapnav::report {
namespace {

namespace fs = std::filesystem;

std::string Quote(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

std::string DataBlocks(const Figure& f) {
    std::string out;
    for (const Panel& p : f.panels) {
        for (const Series& s : p.series) {
            for (size_t i = 0; i < s.x.size(); ++i) {
                out += fmt::format("{:.6g} {:.6g}", s.x[i], i < s.y.size() ? s.y[i] : 0.0);
                if (p.three_d) out += fmt::format(" {:.6g}", i < s.z.size() ? s.z[i] : 0.0);
                out += '\n';
            }
            if (s.x.empty()) out += "nan nan nan\n";  // keeps the block index stable
            out += "\n\n";
        }
    }
    return out;
}

std::string PanelScript(const Panel& p, const std::string& dat, int& block) {
    std::string gp;
    gp += fmt::format("set title {}\nset xlabel {}\nset ylabel {}\n", Quote(p.title),
                      Quote(p.xlabel), Quote(p.ylabel));
    if (p.three_d)
        gp += fmt::format("set zlabel {} rotate parallel\nset view 60,35\n", Quote(p.zlabel));
    gp += p.xrange ? fmt::format("set xrange [{}:{}]\n", p.xrange->first, p.xrange->second)
                   : "set autoscale x\n";
    gp += p.yrange ? fmt::format("set yrange [{}:{}]\n", p.yrange->first, p.yrange->second)
                   : "set autoscale y\n";
    gp += p.equal_axes ? "set size ratio -1\n" : "set size noratio\n";
    gp += p.legend ? "set key outside right top\n" : "unset key\n";
    for (const std::string& e : p.extra) gp += e + "\n";
    gp += p.three_d ? "splot " : "plot ";
    for (size_t i = 0; i < p.series.size(); ++i) {
        const Series& s = p.series[i];
        gp += fmt::format("{}{} index {} using 1:2{} with {} lw {}{} {}", i ? ", \\\n     " : "",
                          Quote(dat), block++, p.three_d ? ":3" : "", s.style, s.line_width,
                          s.color.empty() ? "" : fmt::format(" lc rgb {}", Quote(s.color)),
                          s.title.empty() ? "notitle" : "title " + Quote(s.title));
    }
    gp += "\n";
    for (const std::string& e : p.extra) {
        if (e.rfind("set label", 0) == 0 || e.rfind("set arrow", 0) == 0 ||
            e.rfind("set object", 0) == 0) {
            gp += "unset label\nunset arrow\nunset object\n";
            break;
        }
    }
    return gp;
}

// Draws every figure of `pngs` (their scripts beside them) in one gnuplot process fed a
// script that visits each figure's folder in turn: a process costs as much as drawing a
// figure. Each PNG is written to a temporary file and renamed once gnuplot has finished.
// Returns "" or what went wrong.
std::string DrawInOneProcess(const std::vector<fs::path>& pngs) {
    std::vector<std::unique_ptr<core::TempFile>> temps;
    std::string driver = "# Figures drawn by mocapnav, one after another\n";
    for (const fs::path& png : pngs) {
        temps.push_back(std::make_unique<core::TempFile>(png));
        const fs::path gp = fs::path(png).replace_extension(".gp");
        // Run in the figure's folder so the script's relative data path resolves.
        driver += fmt::format("cd {}\noutfile = {}\nload {}\nunset output\nreset session\n",
                              Quote(fs::absolute(png).parent_path().string()),
                              Quote(temps.back()->path().filename().string()),
                              Quote(gp.filename().string()));
    }
    core::TempFile script(fs::temp_directory_path() / "mocapnav-figures.gp");
    core::WriteFileAtomic(script.path(), driver);
    const ProcessResult r = RunProcess({"gnuplot", script.path().string()});
    if (r.exit_code != 0)
        return fmt::format("gnuplot failed drawing {} figures from {}: {}", pngs.size(),
                           pngs.front().parent_path().string(), r.output.substr(0, 2000));
    for (auto& t : temps) t->Commit();
    return "";
}

}  // namespace

std::string LabelColor(const std::string& label) { return std::string(core::LabelColorHex(label)); }

bool ParseFigureMode(const std::string& text, FigureMode& mode) {
    for (const FigureMode m : {FigureMode::kDraw, FigureMode::kScript, FigureMode::kNone}) {
        if (text == FigureModeName(m)) {
            mode = m;
            return true;
        }
    }
    return false;
}

const char* FigureModeName(FigureMode mode) {
    switch (mode) {
        case FigureMode::kDraw:
            return "draw";
        case FigureMode::kScript:
            return "script";
        case FigureMode::kNone:
            return "none";
    }
    return "?";
}

void WriteFigureScript(const Figure& figure, const fs::path& png) {
    const fs::path dat = fs::path(png).replace_extension(".dat");
    const fs::path gp_path = fs::path(png).replace_extension(".gp");
    core::WriteFileAtomic(dat, DataBlocks(figure));
    const int rows =
        static_cast<int>((figure.panels.size() + static_cast<size_t>(figure.columns) - 1) /
                         static_cast<size_t>(std::max(1, figure.columns)));
    std::string gp = fmt::format(
        "# Figure written by mocapnav; data in {}. Rerun: gnuplot {}\n"
        "set terminal pngcairo size {},{} noenhanced font 'DejaVu Sans,10'\n"
        "if (!exists('outfile')) outfile = {}\nset output outfile\nset grid\n",
        dat.filename().string(), gp_path.filename().string(), figure.width_px, figure.height_px,
        Quote(png.filename().string()));
    if (figure.panels.size() > 1) {
        gp += fmt::format("set multiplot layout {},{} title {}\n", rows, figure.columns,
                          Quote(figure.title));
    }
    int block = 0;
    for (const Panel& p : figure.panels) gp += PanelScript(p, dat.filename().string(), block);
    if (figure.panels.size() > 1) gp += "unset multiplot\n";
    core::WriteFileAtomic(gp_path, gp);
}

void RenderFigure(const Figure& figure, const fs::path& png, FigureMode mode) {
    if (mode == FigureMode::kNone) return;
    WriteFigureScript(figure, png);
    if (mode == FigureMode::kDraw) DrawFigures({png});
}

void DrawFigures(const std::vector<fs::path>& pngs, int parallel) {
    if (pngs.empty()) return;
    if (!ProgramOnPath("gnuplot")) {
        throw core::InputError({pngs.front().string()},
                               "cannot draw the figure: gnuplot is not installed (ci/install-deps "
                               "installs gnuplot-nox)");
    }
    const size_t n = std::min(pngs.size(), static_cast<size_t>(std::max(1, parallel)));
    std::vector<std::string> errors(n);
    std::vector<std::thread> threads;
    for (size_t t = 0; t < n; ++t) {
        threads.emplace_back([&, t] {
            std::vector<fs::path> mine;
            for (size_t i = t; i < pngs.size(); i += n) mine.push_back(pngs[i]);
            errors[t] = DrawInOneProcess(mine);
        });
    }
    for (std::thread& t : threads) t.join();
    for (const std::string& e : errors)
        if (!e.empty()) throw core::InputError(e);
}

std::vector<fs::path> UndrawnFigures(const fs::path& dir) {
    std::vector<fs::path> out;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        const fs::path& gp = e.path();
        if (gp.extension() != ".gp" || gp.filename().string().rfind("fig_", 0) != 0) continue;
        const fs::path png = fs::path(gp).replace_extension(".png");
        std::error_code missing;
        const auto drawn = fs::last_write_time(png, missing);
        if (missing || drawn < fs::last_write_time(gp)) out.push_back(png);
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace mocapnav::report
