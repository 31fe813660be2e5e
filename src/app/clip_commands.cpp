// mocapnav clip info | heights | sheet: one clip, or the whole data set, through the
// reduced analysis model (paper Sec. 4.1, 5; Fig. 5b and 6).

#include <cmath>
#include <cstdio>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "mocap/clip_library.h"
#include "motiondb/clip_analysis.h"
#include "motiondb/height_vector.h"
#include "report/figure.h"
#include "scenario/data_source.h"

namespace mocapnav::app {
namespace {
using motiondb::kNumPoints;

const char* kPointColors[kNumPoints] = {"#8c564b", "#ff7f0e", "#2ca02c", "#1f77b4", "#d62728"};

struct ClipOptions {
    std::string file;
    double unit_to_m = 0;
    std::string points;  // observed-point weights YAML
};

struct LoadedForInfo {
    mocap::ManifestEntry entry;
    mocap::Clip clip;
    motiondb::ClipAnalysis analysis;
};

motiondb::ObservedPointModel PointModel(const std::string& yaml) {
    return yaml.empty() ? motiondb::ObservedPointModel::PaperDefaults()
                        : motiondb::ObservedPointModel::FromYaml(yaml);
}

LoadedForInfo Load(const ClipOptions& o) {
    LoadedForInfo l;
    l.clip = mocap::LoadClipAnywhere(o.file, o.unit_to_m, &l.entry);
    l.analysis = motiondb::AnalyseClip(l.clip, o.file, PointModel(o.points));
    return l;
}

report::Panel HeightPanel(const Eigen::MatrixXd& rows, const std::string& title, bool legend) {
    report::Panel p;
    p.title = title;
    p.xlabel = "frame";
    p.ylabel = "height (m)";
    p.legend = legend;
    p.yrange = std::make_pair(0.0, std::max(2.0, rows.maxCoeff() + 0.1));
    for (int r = 0; r < kNumPoints; ++r) {
        report::Series s;
        s.title = legend ? std::string(motiondb::ObservedPointName(r)) : "";
        s.color = kPointColors[r];
        for (Eigen::Index c = 0; c < rows.cols(); ++c) {
            s.x.push_back(static_cast<double>(c));
            s.y.push_back(rows(r, c));
        }
        p.series.push_back(std::move(s));
    }
    return p;
}

std::string HeightsCsv(const Eigen::MatrixXd& rows, double dt, bool raw) {
    std::string csv = raw ? "frame,t_s" : "sample,t_norm";
    for (int r = 0; r < kNumPoints; ++r)
        csv += fmt::format(",{}_m", motiondb::ObservedPointName(r));
    csv += '\n';
    for (Eigen::Index c = 0; c < rows.cols(); ++c) {
        const double t = raw ? c * dt
                             : static_cast<double>(c) /
                                   static_cast<double>(std::max<Eigen::Index>(1, rows.cols() - 1));
        csv += fmt::format("{},{:.6f}", c, t);
        for (int r = 0; r < kNumPoints; ++r) csv += fmt::format(",{:.5f}", rows(r, c));
        csv += '\n';
    }
    return csv;
}

struct HeightsOptions {
    int m = 500;
    std::string centre = "largest-excursion";
    std::string output = "heights.csv";
    std::string plot;
    bool raw = false;
};

motiondb::HeightVectorParams VectorParams(int m, const std::string& centre) {
    motiondb::HeightVectorParams p;
    p.m = m;
    if (m < 2) throw core::InputError(fmt::format("-m {}: need at least 2 frames", m));
    if (!motiondb::ParseCentreRule(centre, p.centre)) {
        throw core::InputError(
            fmt::format("--centre {}: expected none, highest-peak or largest-excursion", centre));
    }
    return p;
}

void RunHeights(const ClipOptions& o, const HeightsOptions& h) {
    const LoadedForInfo l = Load(o);
    const auto params = VectorParams(h.m, h.centre);
    const motiondb::HeightVector hv = motiondb::MakeHeightVector(l.analysis.heights, params);
    const Eigen::MatrixXd rows =
        h.raw ? l.analysis.heights : motiondb::UnstackRows(hv.values, kNumPoints);
    core::WriteFileAtomic(h.output, HeightsCsv(rows, l.clip.frame_time_s, h.raw));
    std::printf("wrote %s (%ld %s x 5 points)\n", h.output.c_str(), static_cast<long>(rows.cols()),
                h.raw ? "frames" : "resampled frames");
    if (!h.plot.empty()) {
        report::Figure fig;
        fig.width_px = 900;
        fig.height_px = 480;
        const std::string what =
            h.raw ? "per frame" : fmt::format("resampled to m = {}, centre rule {}", h.m, h.centre);
        fig.panels.push_back(
            HeightPanel(rows,
                        fmt::format("{} ({}): heights of the five observed points, {}", l.clip.name,
                                    l.entry.label, what),
                        true));
        report::RenderFigure(fig, h.plot);
        std::printf("wrote %s\n", h.plot.c_str());
    }
}

void RunSheet(const DataOptions& data, const HeightsOptions& h) {
    const auto clips = data.Load();
    const auto params = VectorParams(h.m, h.centre);
    report::Figure fig;
    fig.title = fmt::format("Height vectors of {} clips (m = {}, {}): {}", clips.size(), h.m,
                            h.centre, data.Describe());
    fig.columns = 6;
    fig.width_px = 1800;
    fig.height_px = 250 * static_cast<int>((clips.size() + 5) / 6) + 60;
    for (const auto& c : clips) {
        const auto a = motiondb::AnalyseClip(c.clip, c.path.string());
        const auto hv = motiondb::MakeHeightVector(a.heights, params);
        fig.panels.push_back(HeightPanel(motiondb::UnstackRows(hv.values, kNumPoints),
                                         fmt::format("{} ({})", c.clip.name, c.entry.label),
                                         false));
        fig.panels.back().extra.push_back(fmt::format("set xtics {}", h.m / 2));
    }
    report::RenderFigure(fig, h.plot.empty() ? std::string("heights_sheet.png") : h.plot);
    std::printf("wrote %s (%zu clips; data: %s)\n",
                (h.plot.empty() ? "heights_sheet.png" : h.plot.c_str()), clips.size(),
                data.Describe().c_str());
}

}  // namespace

void AddClipCommands(CLI::App& app) {
    auto* clip = app.add_subcommand("clip", "inspect motion-capture clips");
    clip->require_subcommand(1);

    AddClipInfoCommand(*clip);
    AddClipRetargetCommand(*clip);

    static ClipOptions heights_opts;
    static HeightsOptions h;
    auto* heights = clip->add_subcommand(
        "heights", "the five observed point heights of one clip (paper Fig. 5b)");
    heights->add_option("file", heights_opts.file, "BVH file")
        ->required()
        ->check(CLI::ExistingFile);
    heights->add_option("-m", h.m, "frames after resampling");
    heights->add_option("--centre", h.centre,
                        "time-centring rule: none, highest-peak, largest-excursion");
    heights->add_option("-o,--output", h.output, "CSV file to write");
    heights->add_option("--plot", h.plot, "PNG figure to write");
    heights->add_flag("--raw", h.raw, "write the per-frame heights instead of the height vector");
    heights->add_option("--unit-to-m", heights_opts.unit_to_m, "metres per file unit");
    heights->add_option("--points", heights_opts.points,
                        "YAML file overriding the observed-point weights (Eq. 1)");
    heights->callback([] { RunHeights(heights_opts, h); });

    static DataOptions sheet_data;
    static HeightsOptions sheet_h;
    auto* sheet =
        clip->add_subcommand("sheet", "height vectors of every clip in one figure (paper Fig. 6)");
    AddDataOptions(*sheet, sheet_data);
    sheet->add_option("-m", sheet_h.m, "frames after resampling");
    sheet->add_option("--centre", sheet_h.centre, "time-centring rule");
    sheet->add_option("-o,--output", sheet_h.plot,
                      "PNG figure to write (default heights_sheet.png)");
    sheet->callback([] { RunSheet(sheet_data, sheet_h); });
}

}  // namespace mocapnav::app
