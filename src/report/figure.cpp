#include "report/figure.h"

#include <cmath>
#include <map>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/palette.h"
#include "report/process.h"

namespace mocapnav::report {
namespace {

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

}  // namespace

std::string LabelColor(const std::string& label) { return std::string(core::LabelColorHex(label)); }

void RenderFigure(const Figure& figure, const std::filesystem::path& png) {
    if (!ProgramOnPath("gnuplot")) {
        throw core::InputError({png.string()},
                               "cannot draw the figure: gnuplot is not installed (ci/install-deps "
                               "installs gnuplot-nox)");
    }
    const std::filesystem::path dat = std::filesystem::path(png).replace_extension(".dat");
    const std::filesystem::path gp_path = std::filesystem::path(png).replace_extension(".gp");
    core::WriteFileAtomic(dat, DataBlocks(figure));

    core::TempFile temp(png);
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

    // Run in the figure's folder so the script's relative data path resolves.
    const std::string dir = std::filesystem::absolute(png).parent_path().string();
    const ProcessResult r = RunProcess(
        {"gnuplot", "-e",
         fmt::format("cd {}; outfile={}", Quote(dir), Quote(temp.path().filename().string())),
         std::filesystem::absolute(gp_path).string()});
    if (r.exit_code != 0) {
        throw core::InputError({gp_path.string()}, "gnuplot failed: " + r.output.substr(0, 2000));
    }
    temp.Commit();
}

}  // namespace mocapnav::report
