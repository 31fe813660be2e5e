#include "motiondb/behaviour_classifier.h"

#include <algorithm>
#include <map>
#include <numeric>

#include <fmt/format.h>

#include "core/error.h"

namespace mocapnav::motiondb {

std::string Classification::ToString() const {
    return fmt::format("Classification({}, nearest {} at {:.3f}, confidence {:.2f})", label,
                       nearest_label, distance, confidence);
}

Classification KnnVote(const Eigen::MatrixXd& points, const std::vector<std::string>& labels,
                       const Eigen::VectorXd& query, int k, double reject_distance) {
    MOCAPNAV_CHECK(points.rows() > 0 && points.cols() == query.size(),
                   "query dimension differs from the database");
    const auto n = static_cast<int>(points.rows());
    const int kk = std::clamp(k, 1, n);
    thread_local std::vector<double> dist;
    thread_local std::vector<int> order;
    dist.resize(static_cast<size_t>(n));
    order.resize(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i)
        dist[static_cast<size_t>(i)] = (points.row(i).transpose() - query).squaredNorm();
    std::iota(order.begin(), order.end(), 0);
    std::partial_sort(order.begin(), order.begin() + kk, order.end(), [&](int a, int b) {
        return dist[static_cast<size_t>(a)] < dist[static_cast<size_t>(b)] ||
               (dist[static_cast<size_t>(a)] == dist[static_cast<size_t>(b)] && a < b);
    });
    Classification c;
    c.coordinates = query;
    c.neighbours.assign(order.begin(), order.begin() + kk);
    c.distance = std::sqrt(dist[static_cast<size_t>(order[0])]);
    c.nearest_label = labels[static_cast<size_t>(order[0])];
    // Inverse-distance weights; ties go to the label of the nearest neighbour.
    std::vector<std::pair<std::string, double>> votes;
    double total = 0;
    for (int i : c.neighbours) {
        const double w = 1.0 / (std::sqrt(dist[static_cast<size_t>(i)]) + 1e-9);
        total += w;
        const std::string& l = labels[static_cast<size_t>(i)];
        auto it =
            std::find_if(votes.begin(), votes.end(), [&](const auto& v) { return v.first == l; });
        if (it == votes.end()) {
            votes.emplace_back(l, w);
        } else {
            it->second += w;
        }
    }
    const auto best =
        std::max_element(votes.begin(), votes.end(),
                         [](const auto& a, const auto& b) { return a.second < b.second; });
    c.label = best->first;
    c.confidence = best->second / total;
    if (reject_distance > 0 && c.distance > reject_distance) c.label = "unknown";
    return c;
}

Classification KnnVote(const Eigen::MatrixXd& points, const std::vector<std::string>& labels,
                       const Eigen::VectorXd& query, int k, double reject_distance,
                       const std::vector<std::string>& allowed) {
    std::vector<Eigen::Index> rows;
    for (size_t i = 0; i < labels.size(); ++i) {
        if (std::find(allowed.begin(), allowed.end(), labels[i]) != allowed.end())
            rows.push_back(static_cast<Eigen::Index>(i));
    }
    if (rows.empty()) return KnnVote(points, labels, query, k, reject_distance);
    Eigen::MatrixXd subset(static_cast<Eigen::Index>(rows.size()), points.cols());
    std::vector<std::string> sub_labels;
    for (size_t r = 0; r < rows.size(); ++r) {
        subset.row(static_cast<Eigen::Index>(r)) = points.row(rows[r]);
        sub_labels.push_back(labels[static_cast<size_t>(rows[r])]);
    }
    Classification c = KnnVote(subset, sub_labels, query, k, reject_distance);
    for (int& n : c.neighbours)
        n = static_cast<int>(rows[static_cast<size_t>(n)]);  // back to database indices
    return c;
}

Classification TwoStageVote(const Eigen::MatrixXd& points, const std::vector<std::string>& labels,
                            const Eigen::VectorXd& query, int k, double reject_distance, int first,
                            const std::vector<std::string>& allowed) {
    if (first <= 0 || first >= query.size())
        return KnnVote(points, labels, query, k, reject_distance, allowed);
    const std::string behaviour =
        KnnVote(points.leftCols(first), labels, query.head(first), k, 0, allowed).label;
    std::vector<std::string> group = {behaviour};
    if (IsGait(behaviour)) {
        group.clear();
        for (const std::string& l : labels)
            if (IsGait(l) && std::find(group.begin(), group.end(), l) == group.end())
                group.push_back(l);
    }
    if (!allowed.empty()) {
        std::erase_if(group, [&](const std::string& l) {
            return std::find(allowed.begin(), allowed.end(), l) == allowed.end();
        });
    }
    return KnnVote(points, labels, query, k, reject_distance, group);
}

double PelvisExcursion(const Eigen::VectorXd& height_vector) {
    const Eigen::Index m = height_vector.size() / kNumPoints;
    if (m < 1) return 0;
    const auto pelvis = height_vector.segment(static_cast<int>(ObservedPoint::kPelvis) * m, m);
    return pelvis.maxCoeff() - pelvis.minCoeff();
}

std::string GaitByExcursion(const std::vector<double>& excursions,
                            const std::vector<std::string>& labels, double query, int k) {
    MOCAPNAV_CHECK(!excursions.empty() && excursions.size() == labels.size(),
                   "no gait example to tell walk from run");
    Eigen::MatrixXd points(static_cast<Eigen::Index>(excursions.size()), 1);
    for (size_t i = 0; i < excursions.size(); ++i)
        points(static_cast<Eigen::Index>(i), 0) = excursions[i];
    return KnnVote(points, labels, Eigen::VectorXd::Constant(1, query), k, 0).label;
}

bool GaitExcursions::HasWalkAndRun() const {
    return std::find(labels.begin(), labels.end(), "walk") != labels.end() &&
           std::find(labels.begin(), labels.end(), "run") != labels.end();
}

GaitExcursions GaitExcursions::Of(const std::vector<MotionExample>& examples) {
    GaitExcursions g;
    for (const MotionExample& e : examples) {
        if (!IsGait(e.label)) continue;
        g.excursions.push_back(PelvisExcursion(e.height_vector));
        g.labels.push_back(e.label);
    }
    return g;
}

Classification WithGaitByExcursion(Classification c, const Eigen::VectorXd& height_vector,
                                   const GaitExcursions& gait, int k,
                                   const std::vector<std::string>& allowed) {
    auto allows = [&](const std::string& l) {
        return allowed.empty() || std::find(allowed.begin(), allowed.end(), l) != allowed.end();
    };
    if (!IsGait(c.label) || !allows("walk") || !allows("run") || !gait.HasWalkAndRun()) return c;
    c.label = GaitByExcursion(gait.excursions, gait.labels, PelvisExcursion(height_vector), k);
    return c;
}

Classification BehaviourClassifier::ClassifyAmong(const Eigen::VectorXd& height_vector,
                                                  const std::vector<std::string>& allowed) const {
    if (height_vector.size() != db_.pca().dimension())
        return Classify(height_vector);  // throws the size error
    return WithGaitByExcursion(
        TwoStageVote(db_.coordinates(), db_.example_labels(), db_.pca().Project(height_vector),
                     db_.config().neighbours, db_.reject_distance(),
                     db_.config().behaviour_components, allowed),
        height_vector, gait_, db_.config().neighbours, allowed);
}

Classification BehaviourClassifier::Classify(const Eigen::VectorXd& height_vector) const {
    if (height_vector.size() != db_.pca().dimension()) {
        throw core::InputError(
            fmt::format("height vector has {} values, the database expects {} (5 x m = {})",
                        height_vector.size(), db_.pca().dimension(), db_.config().vector.m));
    }
    return WithGaitByExcursion(
        TwoStageVote(db_.coordinates(), db_.example_labels(), db_.pca().Project(height_vector),
                     db_.config().neighbours, db_.reject_distance(),
                     db_.config().behaviour_components),
        height_vector, gait_, db_.config().neighbours);
}

Classification BehaviourClassifier::ClassifyHeights(const Eigen::MatrixXd& heights) const {
    return Classify(MakeHeightVector(heights, db_.config().vector).values);
}

}  // namespace mocapnav::motiondb
