#pragma once
// Classification of height vectors (paper Sec. 5.3, 6.2): k nearest neighbours among the
// database's examples in the space of its principal components.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "motiondb/motion_database.h"

namespace mocapnav::motiondb {

struct Classification {
    std::string label;            // the winning label, or "unknown" when rejected
    std::string nearest_label;    // the label of the nearest example, even when rejected
    double distance = 0;          // to the nearest example
    double confidence = 0;        // the winner's share of the inverse-distance-weighted vote
    std::vector<int> neighbours;  // example indices, nearest first
    Eigen::VectorXd coordinates;  // of the query
    std::string ToString() const;
};

// The vote among the k nearest rows of `points` to `query` (any dimension, so the same vote
// serves the PCA coordinates and the raw-vector baseline). A nearest distance above
// `reject_distance` (when > 0) gives "unknown".
Classification KnnVote(const Eigen::MatrixXd& points, const std::vector<std::string>& labels,
                       const Eigen::VectorXd& query, int k, double reject_distance);
// The same vote among the rows whose label is in `allowed` (all rows when none is).
Classification KnnVote(const Eigen::MatrixXd& points, const std::vector<std::string>& labels,
                       const Eigen::VectorXd& query, int k, double reject_distance,
                       const std::vector<std::string>& allowed);

// The two-stage vote (`first` > 0 and below the points' dimension): the behaviour among the
// k nearest in the first `first` coordinates, then the final vote in all of them among the
// examples of that behaviour (walk and run together: the gait), which gives the label, the
// distance, the confidence and the rejection. Otherwise the vote above. `allowed` as above.
Classification TwoStageVote(const Eigen::MatrixXd& points, const std::vector<std::string>& labels,
                            const Eigen::VectorXd& query, int k, double reject_distance, int first,
                            const std::vector<std::string>& allowed = {});

// How far the pelvis rises and falls over a height vector of 5m values (its row's range, m):
// a run's flight lifts and drops it about twice as far as a walk's steps, whatever the speed
// or the turn, where the first principal components mix the two.
double PelvisExcursion(const Eigen::VectorXd& height_vector);

// Walk against run: the label most of the k examples nearest in pelvis excursion share (the
// nearest one's on a tie). `excursions` and `labels` are the gait examples'.
std::string GaitByExcursion(const std::vector<double>& excursions,
                            const std::vector<std::string>& labels, double query, int k);

// The gait examples' pelvis excursions and labels, taken once per database (or fold).
struct GaitExcursions {
    std::vector<double> excursions;
    std::vector<std::string> labels;
    bool HasWalkAndRun() const;
    static GaitExcursions Of(const std::vector<MotionExample>& examples);
};

// The classification `c` of `height_vector` with walk against run told apart by pelvis
// excursion among `gait` (when `c` is a gait and both walk and run are allowed and there).
Classification WithGaitByExcursion(Classification c, const Eigen::VectorXd& height_vector,
                                   const GaitExcursions& gait, int k,
                                   const std::vector<std::string>& allowed = {});

class BehaviourClassifier {
  public:
    // The database must outlive the classifier.
    explicit BehaviourClassifier(const MotionDatabase& db)
        : db_(db), gait_(GaitExcursions::Of(db.examples())) {}

    // Classifies a height vector of 5m values (the database's m).
    Classification Classify(const Eigen::VectorXd& height_vector) const;
    // Makes the height vector of a 5 x F height series with the database's parameters, then
    // classifies it.
    Classification ClassifyHeights(const Eigen::MatrixXd& heights) const;
    // Votes only among examples whose label is in `allowed` (all when none of them exists).
    Classification ClassifyAmong(const Eigen::VectorXd& height_vector,
                                 const std::vector<std::string>& allowed) const;

  private:
    const MotionDatabase& db_;
    GaitExcursions gait_;
};

}  // namespace mocapnav::motiondb
