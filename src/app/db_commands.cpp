// mocapnav db build | eval | classify: the motion database of paper Sec. 5.

#include <cstdio>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "core/error.h"
#include "core/stage.h"
#include "mocap/clip_library.h"
#include "motiondb/behaviour.h"
#include "motiondb/behaviour_classifier.h"
#include "motiondb/clip_analysis.h"
#include "motiondb/evaluation.h"
#include "scenario/data_source.h"
#include "scenario/db_figures.h"
#include "scenario/pipeline.h"

namespace mocapnav::app {
namespace {
namespace fs = std::filesystem;
using motiondb::MotionDatabase;

struct DbOptions {
    DataOptions data;
    std::string config;
    std::string output = "motiondb.bin";
    int components = 0;          // 0: the config's
    double variance_share = -1;  // < 0: the config's
    std::string figures;
    bool json = false;
    bool skip_covariance = false;
};

motiondb::DatabaseConfig Config(const DbOptions& o) {
    motiondb::DatabaseConfig c = LoadDatabaseConfig(o.config);
    if (o.components > 0) c.components = o.components;
    if (o.variance_share >= 0) c.variance_share = o.variance_share;
    return c;
}

void WriteFigures(const MotionDatabase& db, const fs::path& dir) {
    fs::create_directories(dir);
    DrawDatabaseFigure(db, dir / "fig07_database.png");
    // Fig. 12 and 13 use a held-out example: the database is refitted without its clip.
    size_t pick = 0;
    for (size_t i = 0; i < db.examples().size(); ++i) {
        if (motiondb::BehaviourOf(db.examples()[i].label) == motiondb::Behaviour::kJump) pick = i;
    }
    const motiondb::MotionExample& held = db.examples()[pick];
    std::vector<motiondb::MotionExample> rest;
    for (const auto& e : db.examples()) {
        if (e.clip != held.clip) rest.push_back(e);
    }
    const MotionDatabase without = MotionDatabase::Build(rest, db.config(), db.data_description());
    const motiondb::BehaviourClassifier classifier(without);
    const std::string name = fmt::format("{} frames {}-{} ({})", held.clip, held.window.first,
                                         held.window.last, held.label);
    DrawQueryFigure(without, classifier.Classify(held.height_vector), name,
                    dir / "fig12_query.png");
    const motiondb::PcaModel full = motiondb::FitKernelPca(without.HeightVectorRows(), 16);
    DrawReconstructionFigure(full, held.height_vector, db.config().vector.m, name,
                             dir / "fig13_reconstruction.png");
    std::printf("figures: %s/fig07_database.png, fig12_query.png, fig13_reconstruction.png\n",
                dir.c_str());
}

void RunBuild(const DbOptions& o) {
    core::StageTimes times;
    const MotionDatabase db = BuildDatabase(o.data, Config(o), &times);
    db.Save(o.output);
    std::printf("%s\n", db.ToString().c_str());
    std::printf("data: %s\n", db.data_description().c_str());
    std::printf("explained variance per component:\n");
    double cumulative = 0;
    for (Eigen::Index k = 0; k < std::min<Eigen::Index>(db.pca().eigenvalues.size(), 10); ++k) {
        const double share = db.pca().eigenvalues[k] / db.pca().eigenvalues.sum();
        cumulative += share;
        std::printf("  %2ld: %5.1f%%  (cumulative %5.1f%%)%s\n", static_cast<long>(k + 1),
                    100 * share, 100 * cumulative, k < db.pca().components() ? "  <- kept" : "");
    }
    std::printf("timings: %s\n", times.ToString().c_str());
    std::printf("wrote %s\n", o.output.c_str());
    if (!o.figures.empty()) WriteFigures(db, o.figures);
}

void RunEval(const DbOptions& o) {
    const motiondb::DatabaseConfig config = Config(o);
    const auto examples = BuildExamples(o.data, config, nullptr);
    nlohmann::json out = {{"data", o.data.Describe()},
                          {"examples", examples.size()},
                          {"config", config.ToJson()},
                          {"results", nlohmann::json::array()}};
    const std::pair<motiondb::EvalMethod, motiondb::HoldOut> runs[] = {
        {motiondb::EvalMethod::kKernelPca, motiondb::HoldOut::kClip},
        {motiondb::EvalMethod::kCovariancePca, motiondb::HoldOut::kClip},
        {motiondb::EvalMethod::kRawVectors, motiondb::HoldOut::kClip},
        {motiondb::EvalMethod::kKernelPca, motiondb::HoldOut::kExample}};
    if (!o.json)
        std::printf("%zu examples; data: %s\n\n", examples.size(), o.data.Describe().c_str());
    for (const auto& [method, hold_out] : runs) {
        if (o.skip_covariance && method == motiondb::EvalMethod::kCovariancePca) continue;
        const motiondb::EvalResult r = motiondb::Evaluate(examples, config, method, hold_out);
        out["results"].push_back(r.ToJson());
        if (!o.json) std::printf("%s\n", r.ToString().c_str());
    }
    if (o.json) std::printf("%s\n", out.dump(2).c_str());
}

// A heights CSV written by 'mocapnav clip heights': per-frame ("frame,t_s,...", with --raw)
// or an already resampled height vector ("sample,t_norm,...").
struct HeightsInput {
    Eigen::MatrixXd heights;  // 5 x rows
    double fps = 0;           // 0 for a resampled vector
};

HeightsInput ReadHeightsCsv(const fs::path& path) {
    std::ifstream in(path);
    if (!in) throw core::InputError({path.string()}, "cannot open");
    std::string header;
    std::getline(in, header);
    const bool per_frame = header.rfind("frame,t_s,", 0) == 0;
    if (!per_frame && header.rfind("sample,t_norm,", 0) != 0) {
        throw core::InputError({path.string(), 1},
                               "expected a header 'frame,t_s,...' or 'sample,t_norm,...' "
                               "as written by 'mocapnav clip heights'");
    }
    std::vector<std::array<double, 7>> rows;
    std::string line;
    int line_no = 1;
    while (std::getline(in, line)) {
        ++line_no;
        if (line.empty()) continue;
        std::stringstream ss(line);
        std::string cell;
        std::array<double, 7> v{};
        size_t n = 0;
        while (std::getline(ss, cell, ',')) {
            if (n == 7) throw core::InputError({path.string(), line_no}, "more than 7 columns");
            try {
                v[n++] = std::stod(cell);
            } catch (const std::exception&) {
                throw core::InputError({path.string(), line_no},
                                       fmt::format("'{}' is not a number", cell));
            }
        }
        if (n != 7)
            throw core::InputError({path.string(), line_no},
                                   "expected 7 columns (index, time, 5 heights)");
        rows.push_back(v);
    }
    if (rows.size() < 2)
        throw core::InputError({path.string()}, "needs at least 2 rows of heights");
    HeightsInput out;
    out.heights.resize(5, static_cast<Eigen::Index>(rows.size()));
    for (size_t c = 0; c < rows.size(); ++c) {
        for (int r = 0; r < 5; ++r)
            out.heights(r, static_cast<Eigen::Index>(c)) = rows[c][static_cast<size_t>(r) + 2];
    }
    if (per_frame) {
        const double span = rows.back()[1] - rows.front()[1];
        if (span <= 0) throw core::InputError({path.string()}, "t_s does not increase");
        out.fps = static_cast<double>(rows.size() - 1) / span;
    }
    return out;
}

struct ClassifyOptions {
    std::string database, input, figure;
    bool json = false;
    bool whole = false;
};

void RunClassify(const ClassifyOptions& o) {
    const MotionDatabase db = MotionDatabase::Load(o.database);
    HeightsInput input;
    if (fs::path(o.input).extension() == ".csv") {
        input = ReadHeightsCsv(o.input);
    } else {
        const mocap::Clip clip = mocap::LoadClipAnywhere(o.input, 0);
        input.heights = motiondb::AnalyseClip(clip, o.input).heights;
        input.fps = clip.fps();
    }
    // Database examples are windows of a fixed length: a longer clip is classified by the
    // window of that length around its largest excursion, unless --whole.
    motiondb::ExampleWindow window{0, static_cast<int>(input.heights.cols()) - 1, -1};
    if (!o.whole && input.fps > 0)
        window = motiondb::QueryWindow(input.heights, input.fps, db.config().cutting);
    const Eigen::MatrixXd heights =
        input.heights.middleCols(window.first, window.last - window.first + 1);
    const std::string span =
        input.fps > 0
            ? fmt::format("{:.2f}-{:.2f} s", window.first / input.fps, window.last / input.fps)
            : std::string("whole vector");
    const motiondb::BehaviourClassifier classifier(db);
    const motiondb::Classification c = classifier.ClassifyHeights(heights);
    const auto& nearest = db.examples()[static_cast<size_t>(c.neighbours.front())];
    if (o.json) {
        std::printf("%s\n",
                    nlohmann::json{{"input", o.input},
                                   {"label", c.label},
                                   {"nearest_label", c.nearest_label},
                                   {"distance", c.distance},
                                   {"confidence", c.confidence},
                                   {"reject_distance", db.reject_distance()},
                                   {"window", span},
                                   {"nearest_example",
                                    {{"clip", nearest.clip}, {"first", nearest.window.first}}}}
                        .dump(2)
                        .c_str());
    } else {
        std::printf(
            "%s [%s]: %s (distance %.3f to %s frames %d-%d, confidence %.2f; reject beyond %.3f)\n",
            o.input.c_str(), span.c_str(), c.label.c_str(), c.distance, nearest.clip.c_str(),
            nearest.window.first, nearest.window.last, c.confidence, db.reject_distance());
    }
    if (!o.figure.empty()) DrawQueryFigure(db, c, fs::path(o.input).filename().string(), o.figure);
}

}  // namespace

void AddDbCommands(CLI::App& app) {
    auto* db = app.add_subcommand("db", "the motion database: kernel PCA over height vectors");
    db->require_subcommand(1);

    static DbOptions build_opts;
    auto* build = db->add_subcommand("build", "build the database from the clips and save it");
    AddDataOptions(*build, build_opts.data);
    build->add_option("--config", build_opts.config,
                      "database config YAML (default: the paper's 16 clips)");
    build->add_option("-o,--output", build_opts.output, "database file to write");
    build->add_option("--components", build_opts.components,
                      "principal components to keep (default 3)");
    build->add_option("--variance-share", build_opts.variance_share,
                      "keep the smallest k holding this share of the variance (e.g. 0.9)");
    build->add_option("--figures", build_opts.figures, "folder for Fig. 7, 12 and 13");
    build->callback([] { RunBuild(build_opts); });

    static DbOptions eval_opts;
    auto* eval = db->add_subcommand(
        "eval", "leave-one-clip-out accuracy: kernel PCA, covariance PCA, raw vectors");
    AddDataOptions(*eval, eval_opts.data);
    eval->add_option("--config", eval_opts.config, "database config YAML");
    eval->add_option("--components", eval_opts.components, "principal components to keep");
    eval->add_flag("--json", eval_opts.json, "print JSON");
    eval->add_flag("--skip-covariance", eval_opts.skip_covariance,
                   "skip covariance PCA (same accuracy as kernel PCA by construction)");
    eval->callback([] { RunEval(eval_opts); });

    static ClassifyOptions classify_opts;
    auto* classify =
        db->add_subcommand("classify", "classify a clip or a heights CSV against a saved database");
    classify->add_option("database", classify_opts.database, "motiondb.bin")
        ->required()
        ->check(CLI::ExistingFile);
    classify->add_option("input", classify_opts.input, "FILE.bvh or heights.csv")
        ->required()
        ->check(CLI::ExistingFile);
    classify->add_flag("--json", classify_opts.json, "print JSON");
    classify->add_option("--figure", classify_opts.figure,
                         "PNG of the query among the examples (Fig. 12)");
    classify->add_flag(
        "--whole", classify_opts.whole,
        "classify the whole clip, not the database-length window around its largest excursion");
    classify->callback([] { RunClassify(classify_opts); });
}

}  // namespace mocapnav::app
