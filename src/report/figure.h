#pragma once
// Figures as PNG through gnuplot (headless, pngcairo). Beside each PNG its data (.dat) and
// script (.gp) are kept, so a user can restyle a figure without rerunning the pipeline, and
// a figure can be drawn later from them (FigureMode::kScript).

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mocapnav::report {

struct Series {
    std::string title;            // legend entry; empty for none
    std::vector<double> x, y, z;  // z only for 3-D panels
    std::string style = "lines";  // a gnuplot "with" clause: lines, points pt 7 ps 1.2, ...
    std::string color;            // "#rrggbb" or empty for the default cycle
    double line_width = 1.5;
};

struct Panel {
    std::string title, xlabel, ylabel, zlabel;
    std::vector<Series> series;
    std::optional<std::pair<double, double>> xrange, yrange;
    bool three_d = false;
    bool equal_axes = false;
    bool legend = true;
    std::vector<std::string> extra;  // raw gnuplot commands for this panel (labels, arrows)
};

struct Figure {
    std::string title;
    int width_px = 1000, height_px = 560;
    int columns = 1;  // panels are laid out in a grid of this many columns
    std::vector<Panel> panels;
};

// A colour per behaviour label, the same in every figure and the report.
std::string LabelColor(const std::string& label);

// How figures are produced. kDraw: the PNG now, with its data and script beside it. kScript:
// the data and script only (a few ms a figure where drawing takes 50), so that a batch of
// many scenarios is not held up by drawing; DrawFigures or `mocapnav report --figures` draws
// them later. kNone: no file at all.
enum class FigureMode { kDraw, kScript, kNone };
// "draw", "script", "none"; false for anything else.
bool ParseFigureMode(const std::string& text, FigureMode& mode);
const char* FigureModeName(FigureMode mode);

// Writes `<stem>.dat` and `<stem>.gp` of the PNG `png` (atomically, each).
void WriteFigureScript(const Figure& figure, const std::filesystem::path& png);
// WriteFigureScript, then with kDraw DrawFigures({png}). Throws core::InputError when
// gnuplot is missing or fails.
void RenderFigure(const Figure& figure, const std::filesystem::path& png,
                  FigureMode mode = FigureMode::kDraw);
// Draws each PNG from the script beside it, atomically, `parallel` gnuplot processes at
// once, each drawing many figures: not a process per figure. Throws core::InputError.
void DrawFigures(const std::vector<std::filesystem::path>& pngs, int parallel = 1);
// The PNGs of `dir`'s figure scripts (fig_*.gp) that are missing or older than their script.
std::vector<std::filesystem::path> UndrawnFigures(const std::filesystem::path& dir);

}  // namespace mocapnav::report
