#pragma once
// Figures as PNG through gnuplot (headless, pngcairo). Beside each PNG its data (.dat) and
// script (.gp) are kept, so a user can restyle a figure without rerunning the pipeline.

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

// Writes `png` (atomically) plus `<stem>.dat` and `<stem>.gp` beside it, then runs gnuplot.
// Throws core::InputError when gnuplot is missing or fails.
void RenderFigure(const Figure& figure, const std::filesystem::path& png);

}  // namespace mocapnav::report
