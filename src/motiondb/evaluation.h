#pragma once
// Measures what the paper shows only in pictures: how well height vectors classify.

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "motiondb/database_config.h"
#include "motiondb/motion_example.h"

namespace mocapnav::motiondb {

// How examples are compared: kernel PCA (the paper), covariance PCA (same coordinates, the
// costly route), or the raw 5m vectors (no reduction).
enum class EvalMethod { kKernelPca, kCovariancePca, kRawVectors };
std::string_view EvalMethodName(EvalMethod m);

// Which examples are held out together.
enum class HoldOut { kClip, kExample };

struct EvalResult {
    EvalMethod method = EvalMethod::kKernelPca;
    HoldOut hold_out = HoldOut::kClip;
    std::vector<std::string> labels;          // row/column order of the confusion matrix
    std::vector<std::vector<int>> confusion;  // [true][predicted], no reject (pure k-NN vote)
    int total = 0, correct = 0;
    double seconds = 0;  // wall time of the whole evaluation
    double accuracy() const { return total ? static_cast<double>(correct) / total : 0; }
    // The share right when walk and run count as one behaviour, locomotion: the planner and
    // the synthesis treat them so (the gait blend covers both speeds).
    double LocomotionAsOneAccuracy() const;
    double Precision(size_t label) const;
    double Recall(size_t label) const;
    // Examples whose label has no example left in the database when they are held out.
    int unlearnable = 0;
    // Every misclassified example: "collection/clip frames A-B: truth -> predicted".
    std::vector<std::string> misses;
    nlohmann::json ToJson() const;
    std::string ToString() const;
};

// Holds out each clip (every example of it) or each example in turn, builds the database
// from the rest with the config's parameters, and classifies the held-out examples.
EvalResult Evaluate(const std::vector<MotionExample>& examples, const DatabaseConfig& config,
                    EvalMethod method, HoldOut hold_out);

}  // namespace mocapnav::motiondb
