#include "scenario/db_figures.h"

#include <fmt/format.h>

#include "report/figure.h"

namespace mocapnav::scenario {
namespace {

report::Panel ScatterPanel(const motiondb::MotionDatabase& db, const std::string& title) {
    report::Panel p;
    p.title = title;
    p.three_d = db.pca().components() >= 3;
    p.xlabel = "component 1";
    p.ylabel = "component 2";
    p.zlabel = "component 3";
    for (const std::string& label : db.config().labels) {
        report::Series s;
        s.title = label;
        s.color = report::LabelColor(label);
        s.style = "points pt 7 ps 1.3";
        for (Eigen::Index i = 0; i < db.coordinates().rows(); ++i) {
            if (db.example_labels()[static_cast<size_t>(i)] != label) continue;
            s.x.push_back(db.coordinates()(i, 0));
            s.y.push_back(db.pca().components() > 1 ? db.coordinates()(i, 1) : 0.0);
            s.z.push_back(db.pca().components() > 2 ? db.coordinates()(i, 2) : 0.0);
        }
        if (!s.x.empty()) p.series.push_back(std::move(s));
    }
    return p;
}

}  // namespace

void DrawDatabaseFigure(const motiondb::MotionDatabase& db, const std::filesystem::path& png) {
    report::Figure fig;
    fig.width_px = 1000;
    fig.height_px = 800;
    fig.panels.push_back(ScatterPanel(
        db, fmt::format("{} examples in the first components ({:.0f}% of the variance in {})",
                        db.examples().size(), 100 * db.pca().ExplainedShare(db.pca().components()),
                        db.pca().components())));
    report::RenderFigure(fig, png);
}

void DrawQueryFigure(const motiondb::MotionDatabase& db, const motiondb::Classification& query,
                     const std::string& query_name, const std::filesystem::path& png) {
    report::Figure fig;
    fig.width_px = 1000;
    fig.height_px = 800;
    report::Panel p =
        ScatterPanel(db, fmt::format("{} classified as {} (distance {:.2f}, confidence {:.2f})",
                                     query_name, query.label, query.distance, query.confidence));
    auto coord = [&](const Eigen::VectorXd& y, int i) { return i < y.size() ? y[i] : 0.0; };
    report::Series q;
    q.title = "query";
    q.color = report::LabelColor("query");
    q.style = "points pt 5 ps 2.5";
    q.x = {coord(query.coordinates, 0)};
    q.y = {coord(query.coordinates, 1)};
    q.z = {coord(query.coordinates, 2)};
    const Eigen::VectorXd nn = db.coordinates().row(query.neighbours.front()).transpose();
    report::Series link;
    link.title = "nearest: " + db.examples()[static_cast<size_t>(query.neighbours.front())].clip;
    link.color = "#000000";
    link.style = "linespoints pt 6 ps 3";
    link.x = {q.x[0], coord(nn, 0)};
    link.y = {q.y[0], coord(nn, 1)};
    link.z = {q.z[0], coord(nn, 2)};
    p.series.push_back(std::move(q));
    p.series.push_back(std::move(link));
    fig.panels.push_back(std::move(p));
    report::RenderFigure(fig, png);
}

void DrawSegmentsFigure(const motiondb::MotionDatabase& db,
                        const std::vector<segment::ClassifiedSegment>& segments,
                        const std::string& title, const std::filesystem::path& png,
                        report::FigureMode figures) {
    report::Figure fig;
    fig.width_px = 1000;
    fig.height_px = 800;
    report::Panel p = ScatterPanel(db, title);
    auto coord = [&](const Eigen::VectorXd& y, int i) { return i < y.size() ? y[i] : 0.0; };
    for (size_t i = 0; i < segments.size(); ++i) {
        const motiondb::Classification& c = segments[i].classification;
        if (c.coordinates.size() == 0) continue;
        report::Series q;
        q.title = fmt::format("segment {}: {}", i + 1, segments[i].label);
        q.color = report::LabelColor(segments[i].label);
        q.style = "points pt 5 ps 2.8";
        q.x = {coord(c.coordinates, 0)};
        q.y = {coord(c.coordinates, 1)};
        q.z = {coord(c.coordinates, 2)};
        p.extra.push_back(fmt::format("set label {} '{}' at {},{},{} offset 1.5,1.5 front", i + 1,
                                      i + 1, q.x[0], q.y[0], q.z[0]));
        p.series.push_back(std::move(q));
    }
    fig.panels.push_back(std::move(p));
    report::RenderFigure(fig, png, figures);
}

void DrawReconstructionFigure(const motiondb::PcaModel& pca, const Eigen::VectorXd& height_vector,
                              int m, const std::string& name, const std::filesystem::path& png) {
    report::Figure fig;
    const int n = std::min(16, pca.components());
    fig.columns = 4;
    fig.width_px = 1600;
    fig.height_px = 300 * ((n + 3) / 4) + 60;
    fig.title =
        fmt::format("{} (not in the database) reconstructed with 1..{} components", name, n);
    const Eigen::VectorXd y = pca.Project(height_vector);
    for (int k = 1; k <= n; ++k) {
        const Eigen::VectorXd r = pca.Reconstruct(y, k);
        report::Panel p;
        p.title = fmt::format(
            "{} component{}, rms error {:.3f} m", k, k > 1 ? "s" : "",
            std::sqrt((r - height_vector).squaredNorm() / static_cast<double>(r.size())));
        p.legend = false;
        p.yrange = std::make_pair(0.0, 2.0);
        p.extra.push_back(fmt::format("set xtics {}", m / 2));
        for (int point = 0; point < 5; ++point) {
            report::Series orig, rec;
            orig.color = "#bbbbbb";
            orig.line_width = 3;
            rec.color = point == 4 ? "#d62728" : (point == 0 ? "#8c564b" : "#1f77b4");
            for (int c = 0; c < m; ++c) {
                orig.x.push_back(c);
                orig.y.push_back(height_vector[point * m + c]);
                rec.x.push_back(c);
                rec.y.push_back(r[point * m + c]);
            }
            p.series.push_back(std::move(orig));
            p.series.push_back(std::move(rec));
        }
        fig.panels.push_back(std::move(p));
    }
    report::RenderFigure(fig, png);
}

}  // namespace mocapnav::scenario
