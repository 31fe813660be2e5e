#include "motiondb/evaluation.h"

#include <algorithm>
#include <set>

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <nlohmann/json.hpp>

#include "core/stage.h"
#include "motiondb/behaviour_classifier.h"
#include "motiondb/kernel_pca.h"
#include "motiondb/motion_database.h"

namespace mocapnav::motiondb {
namespace {

struct Fold {
    std::vector<size_t> test, train;
};

std::vector<Fold> MakeFolds(const std::vector<MotionExample>& examples, HoldOut hold_out) {
    std::vector<Fold> folds;
    if (hold_out == HoldOut::kExample) {
        for (size_t i = 0; i < examples.size(); ++i) {
            Fold f;
            f.test = {i};
            for (size_t j = 0; j < examples.size(); ++j) {
                if (j != i) f.train.push_back(j);
            }
            folds.push_back(std::move(f));
        }
        return folds;
    }
    std::vector<std::string> clips;
    for (const MotionExample& e : examples) {
        const std::string id = e.collection + "/" + e.clip;
        if (std::find(clips.begin(), clips.end(), id) == clips.end()) clips.push_back(id);
    }
    for (const std::string& id : clips) {
        Fold f;
        for (size_t j = 0; j < examples.size(); ++j) {
            (examples[j].collection + "/" + examples[j].clip == id ? f.test : f.train).push_back(j);
        }
        folds.push_back(std::move(f));
    }
    return folds;
}

// Predicted labels of a fold's test examples.
std::vector<std::string> RunFold(const std::vector<MotionExample>& examples, const Fold& fold,
                                 const DatabaseConfig& config, EvalMethod method) {
    std::vector<MotionExample> train;
    for (size_t i : fold.train) train.push_back(examples[i]);
    std::vector<std::string> labels;
    for (const MotionExample& e : train) labels.push_back(e.label);
    const Eigen::MatrixXd rows = StackHeightVectors(train);
    std::vector<std::string> predicted;
    if (method == EvalMethod::kRawVectors) {
        for (size_t i : fold.test) {
            predicted.push_back(
                KnnVote(rows, labels, examples[i].height_vector, config.neighbours, 0).label);
        }
        return predicted;
    }
    const PcaModel full =
        method == EvalMethod::kKernelPca ? FitKernelPca(rows, 0) : FitCovariancePca(rows, 0);
    const int k = config.variance_share > 0
                      ? ComponentsForShare(full.eigenvalues, config.variance_share)
                      : std::min(config.components, full.components());
    const PcaModel pca = full.Truncated(std::max(1, k));
    const Eigen::MatrixXd coords = pca.ProjectRows(rows);
    const GaitExcursions gait = GaitExcursions::Of(train);
    for (size_t i : fold.test) {
        const Eigen::VectorXd& hv = examples[i].height_vector;
        predicted.push_back(
            WithGaitByExcursion(TwoStageVote(coords, labels, pca.Project(hv), config.neighbours, 0,
                                             config.behaviour_components),
                                hv, gait, config.neighbours)
                .label);
    }
    return predicted;
}

}  // namespace

std::string_view EvalMethodName(EvalMethod m) {
    switch (m) {
        case EvalMethod::kKernelPca:
            return "kernel-pca";
        case EvalMethod::kCovariancePca:
            return "covariance-pca";
        case EvalMethod::kRawVectors:
            return "raw-vectors";
    }
    return "?";
}

double EvalResult::LocomotionAsOneAccuracy() const {
    if (!total) return 0;
    int right = correct;
    for (size_t t = 0; t < labels.size(); ++t) {
        for (size_t p = 0; p < labels.size(); ++p)
            if (t != p && IsGait(labels[t]) && IsGait(labels[p])) right += confusion[t][p];
    }
    return static_cast<double>(right) / total;
}

double EvalResult::Precision(size_t label) const {
    int predicted = 0;
    for (const auto& row : confusion) predicted += row[label];
    return predicted ? static_cast<double>(confusion[label][label]) / predicted : 0;
}

double EvalResult::Recall(size_t label) const {
    int actual = 0;
    for (int v : confusion[label]) actual += v;
    return actual ? static_cast<double>(confusion[label][label]) / actual : 0;
}

EvalResult Evaluate(const std::vector<MotionExample>& examples, const DatabaseConfig& config,
                    EvalMethod method, HoldOut hold_out) {
    const core::Stopwatch watch;
    EvalResult r;
    r.method = method;
    r.hold_out = hold_out;
    for (const std::string& l : config.labels) {
        if (std::any_of(examples.begin(), examples.end(),
                        [&](const MotionExample& e) { return e.label == l; })) {
            r.labels.push_back(l);
        }
    }
    r.confusion.assign(r.labels.size(), std::vector<int>(r.labels.size(), 0));
    const std::vector<Fold> folds = MakeFolds(examples, hold_out);
    std::vector<std::vector<std::string>> predicted(folds.size());
    tbb::parallel_for(size_t{0}, folds.size(), [&](size_t f) {
        predicted[f] = RunFold(examples, folds[f], config, method);
    });
    auto index = [&](const std::string& l) {
        return static_cast<size_t>(std::find(r.labels.begin(), r.labels.end(), l) -
                                   r.labels.begin());
    };
    for (size_t f = 0; f < folds.size(); ++f) {
        std::set<std::string> train_labels;
        for (size_t i : folds[f].train) train_labels.insert(examples[i].label);
        for (size_t t = 0; t < folds[f].test.size(); ++t) {
            const std::string& truth = examples[folds[f].test[t]].label;
            r.confusion[index(truth)][index(predicted[f][t])] += 1;
            r.total += 1;
            r.correct += truth == predicted[f][t] ? 1 : 0;
            r.unlearnable += train_labels.count(truth) ? 0 : 1;
            if (truth != predicted[f][t]) {
                const MotionExample& e = examples[folds[f].test[t]];
                r.misses.push_back(fmt::format("{}/{} frames {}-{}: {} -> {}", e.collection, e.clip,
                                               e.window.first, e.window.last, truth,
                                               predicted[f][t]));
            }
        }
    }
    r.seconds = watch.Elapsed();
    return r;
}

nlohmann::json EvalResult::ToJson() const {
    nlohmann::json per_label = nlohmann::json::object();
    for (size_t i = 0; i < labels.size(); ++i)
        per_label[labels[i]] = {{"precision", Precision(i)}, {"recall", Recall(i)}};
    return {{"method", std::string(EvalMethodName(method))},
            {"hold_out", hold_out == HoldOut::kClip ? "clip" : "example"},
            {"accuracy", accuracy()},
            {"accuracy_walk_run_as_one", LocomotionAsOneAccuracy()},
            {"correct", correct},
            {"total", total},
            {"unlearnable", unlearnable},
            {"labels", labels},
            {"confusion", confusion},
            {"per_label", per_label},
            {"misses", misses},
            {"seconds", seconds}};
}

std::string EvalResult::ToString() const {
    std::string s = fmt::format(
        "{} (leave one {} out): accuracy {:.1f}% ({} of {}; {:.1f}% with walk and run as one), "
        "{:.2f} s\n",
        EvalMethodName(method), hold_out == HoldOut::kClip ? "clip" : "example", 100 * accuracy(),
        correct, total, 100 * LocomotionAsOneAccuracy(), seconds);
    if (unlearnable) {
        s +=
            fmt::format("  {} held-out examples had no example of their label left to learn from\n",
                        unlearnable);
    }
    s += fmt::format("  {:>8} |", "true\\pred");
    for (const std::string& l : labels) s += fmt::format(" {:>6}", l);
    s += " | precision recall\n";
    for (size_t i = 0; i < labels.size(); ++i) {
        s += fmt::format("  {:>8} |", labels[i]);
        for (int v : confusion[i]) s += fmt::format(" {:>6}", v);
        s += fmt::format(" | {:>9.2f} {:>6.2f}\n", Precision(i), Recall(i));
    }
    return s;
}

}  // namespace mocapnav::motiondb
