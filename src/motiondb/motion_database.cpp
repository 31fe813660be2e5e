#include "motiondb/motion_database.h"

#include <algorithm>

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "core/error.h"
#include "motiondb/behaviour_classifier.h"

namespace mocapnav::motiondb {

std::vector<SourceClip> PrepareSourceClips(const std::vector<mocap::LibraryClip>& clips,
                                           const DatabaseConfig& config) {
    std::vector<const mocap::LibraryClip*> chosen;
    for (const mocap::LibraryClip& c : clips) {
        if (config.Selects(c.collection, c.clip.name, c.entry.label)) chosen.push_back(&c);
    }
    for (const std::string& name : config.clips) {
        if (std::none_of(clips.begin(), clips.end(),
                         [&](const mocap::LibraryClip& c) { return c.clip.name == name; })) {
            throw core::InputError(fmt::format(
                "the motion database config names clip '{}', which is not in the data", name));
        }
    }
    std::vector<SourceClip> out(chosen.size());
    tbb::parallel_for(size_t{0}, chosen.size(), [&](size_t i) {
        if (core::InterruptRequested()) return;  // Ctrl-C: the clips left are not analysed
        const mocap::LibraryClip& c = *chosen[i];
        out[i].collection = c.collection;
        out[i].name = c.clip.name;
        out[i].label = c.entry.label;
        out[i].fps = c.clip.fps();
        out[i].analysis = AnalyseClip(c.clip, c.path.string());
    });
    core::ThrowIfInterrupted();
    return out;
}

std::vector<MotionExample> MakeExamples(const std::vector<SourceClip>& clips,
                                        const DatabaseConfig& config) {
    std::vector<std::vector<MotionExample>> per_clip(clips.size());
    tbb::parallel_for(size_t{0}, clips.size(), [&](size_t i) {
        const SourceClip& c = clips[i];
        for (const ExampleWindow& w : CutClip(c.analysis.heights, c.fps, c.label, config.cutting)) {
            MotionExample e;
            e.label = c.label;
            e.clip = c.name;
            e.collection = c.collection;
            e.window = w;
            e.fps = c.fps;
            e.params = ComputeExampleParams(c.analysis, w, c.fps);
            const Eigen::MatrixXd part =
                c.analysis.heights.middleCols(w.first, w.last - w.first + 1);
            e.height_vector = MakeHeightVector(part, config.vector).values;
            per_clip[i].push_back(std::move(e));
        }
    });
    std::vector<MotionExample> out;
    for (auto& v : per_clip) {
        for (auto& e : v) out.push_back(std::move(e));
    }
    return out;
}

Eigen::MatrixXd StackHeightVectors(const std::vector<MotionExample>& examples) {
    MOCAPNAV_CHECK(!examples.empty(), "no examples");
    Eigen::MatrixXd rows(static_cast<Eigen::Index>(examples.size()),
                         examples[0].height_vector.size());
    for (size_t i = 0; i < examples.size(); ++i)
        rows.row(static_cast<Eigen::Index>(i)) = examples[i].height_vector.transpose();
    return rows;
}

MotionDatabase MotionDatabase::Build(std::vector<MotionExample> examples,
                                     const DatabaseConfig& config, std::string data) {
    if (examples.size() < 3) {
        throw core::InputError(
            fmt::format("the motion database needs at least 3 examples, the selection gives {}",
                        examples.size()));
    }
    MotionDatabase db;
    db.config_ = config;
    db.examples_ = std::move(examples);
    db.data_ = std::move(data);
    const PcaModel full = FitKernelPca(StackHeightVectors(db.examples_), 0);
    const int k = config.variance_share > 0
                      ? ComponentsForShare(full.eigenvalues, config.variance_share)
                      : std::min(config.components, full.components());
    db.pca_ = full.Truncated(std::max(1, k));
    db.Finish();
    // Reject distance: a multiple of the typical gap between an example and its nearest
    // other example in component space.
    std::vector<double> nearest;
    for (Eigen::Index i = 0; i < db.coordinates_.rows(); ++i) {
        double best = 1e300;
        for (Eigen::Index j = 0; j < db.coordinates_.rows(); ++j) {
            if (i != j)
                best = std::min(best, (db.coordinates_.row(i) - db.coordinates_.row(j)).norm());
        }
        nearest.push_back(best);
    }
    std::nth_element(nearest.begin(), nearest.begin() + static_cast<long>(nearest.size() / 2),
                     nearest.end());
    db.reject_distance_ = config.reject_factor * nearest[nearest.size() / 2];
    return db;
}

void MotionDatabase::Finish() {
    labels_.clear();
    for (const MotionExample& e : examples_) labels_.push_back(e.label);
    coordinates_ = pca_.ProjectRows(StackHeightVectors(examples_));
}

Eigen::MatrixXd MotionDatabase::HeightVectorRows() const { return StackHeightVectors(examples_); }

std::string MotionDatabase::ToString() const {
    std::vector<std::string> counts;
    for (const std::string& l : config_.labels) {
        counts.push_back(fmt::format("{} {}", std::count(labels_.begin(), labels_.end(), l), l));
    }
    return fmt::format(
        "MotionDatabase({} examples: {}; {} components holding {:.1f}% of the variance; m = {})",
        examples_.size(), fmt::join(counts, ", "), pca_.components(),
        100 * pca_.ExplainedShare(pca_.components()), config_.vector.m);
}

}  // namespace mocapnav::motiondb
