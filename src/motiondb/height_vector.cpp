#include "motiondb/height_vector.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "core/error.h"

namespace mocapnav::motiondb {
namespace {

using mocap::BodyPart;

constexpr std::array<std::string_view, kNumPoints> kPointNames = {"feet", "knees", "pelvis",
                                                                  "spine", "head"};

double RowMedian(const Eigen::MatrixXd& m, Eigen::Index row) {
    std::vector<double> v(static_cast<size_t>(m.cols()));
    for (Eigen::Index c = 0; c < m.cols(); ++c) v[static_cast<size_t>(c)] = m(row, c);
    const size_t mid = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + static_cast<long>(mid), v.end());
    return v[mid];
}

}  // namespace

std::string_view ObservedPointName(int point) { return kPointNames[static_cast<size_t>(point)]; }

ObservedPointModel ObservedPointModel::PaperDefaults() {
    ObservedPointModel m;
    m.points[0].terms = {{BodyPart::kLeftFoot, 0.5}, {BodyPart::kRightFoot, 0.5}};
    m.points[1].terms = {{BodyPart::kLeftKnee, 0.5}, {BodyPart::kRightKnee, 0.5}};
    m.points[2].terms = {{BodyPart::kPelvis, 1.0}};
    m.points[3].terms = {{BodyPart::kSpine, 1.0}};
    m.points[4].terms = {{BodyPart::kHead, 1.0}};
    return m;
}

ObservedPointModel ObservedPointModel::FromYaml(const std::filesystem::path& path) {
    ObservedPointModel model = PaperDefaults();
    YAML::Node root;
    try {
        root = YAML::LoadFile(path.string());
    } catch (const YAML::Exception& e) {
        throw core::InputError({path.string(), e.mark.line + 1, e.mark.column + 1}, e.msg);
    }
    auto where = [&](const YAML::Node& n) {
        return core::SourceLocation{path.string(), n.Mark().line + 1, n.Mark().column + 1};
    };
    if (!root.IsMap()) throw core::InputError({path.string()}, "expected a map of observed points");
    for (const auto& kv : root) {
        const std::string point = kv.first.as<std::string>();
        const auto it = std::find(kPointNames.begin(), kPointNames.end(), point);
        if (it == kPointNames.end())
            throw core::InputError(where(kv.first),
                                   fmt::format("{}: unknown observed point", point));
        PointWeights w;
        for (const auto& term : kv.second) {
            const std::string key = term.first.as<std::string>();
            const double value = term.second.as<double>();
            BodyPart part{};
            if (key == "offset_m") {
                w.offset_m = value;
            } else if (mocap::ParseBodyPart(key, part)) {
                w.terms.emplace_back(part, value);
            } else {
                throw core::InputError(where(term.first),
                                       fmt::format("{}.{}: unknown body part", point, key));
            }
        }
        if (w.terms.empty())
            throw core::InputError(where(kv.first), fmt::format("{}: no joint weights", point));
        model.points[static_cast<size_t>(it - kPointNames.begin())] = w;
    }
    return model;
}

Eigen::SparseMatrix<double> WeightMatrix(const ObservedPointModel& model,
                                         const mocap::BodyPartMap& parts, int num_joints) {
    std::vector<Eigen::Triplet<double>> t;
    for (int p = 0; p < kNumPoints; ++p) {
        for (const auto& [part, weight] : model.points[static_cast<size_t>(p)].terms)
            t.emplace_back(p, parts[part], weight);
    }
    Eigen::SparseMatrix<double> w(kNumPoints, num_joints);
    w.setFromTriplets(t.begin(), t.end());
    return w;
}

Eigen::MatrixXd ComputePointHeights(const mocap::JointPositions& positions,
                                    const Eigen::SparseMatrix<double>& w,
                                    const ObservedPointModel& model, double floor_z_m) {
    const int frames = positions.num_frames();
    Eigen::MatrixXd out(kNumPoints, frames);
    Eigen::VectorXd z(positions.num_joints());
    for (int f = 0; f < frames; ++f) {
        z = positions.Frame(f).row(2).transpose();
        out.col(f) = w * z;
    }
    for (int p = 0; p < kNumPoints; ++p)
        out.row(p).array() += model.points[static_cast<size_t>(p)].offset_m - floor_z_m;
    return out;
}

std::string_view CentreRuleName(CentreRule rule) {
    switch (rule) {
        case CentreRule::kNone:
            return "none";
        case CentreRule::kHighestPeak:
            return "highest-peak";
        case CentreRule::kLargestExcursion:
            return "largest-excursion";
    }
    return "?";
}

bool ParseCentreRule(std::string_view name, CentreRule& rule) {
    for (CentreRule r :
         {CentreRule::kNone, CentreRule::kHighestPeak, CentreRule::kLargestExcursion}) {
        if (CentreRuleName(r) == name) {
            rule = r;
            return true;
        }
    }
    return false;
}

Eigen::MatrixXd ResampleRows(const Eigen::MatrixXd& rows, int m) {
    MOCAPNAV_CHECK(rows.cols() >= 2 && m >= 2, "resampling needs at least two samples");
    Eigen::MatrixXd out(rows.rows(), m);
    const double scale = static_cast<double>(rows.cols() - 1) / (m - 1);
    for (int c = 0; c < m; ++c) {
        const double x = c * scale;
        const auto i = std::min(static_cast<Eigen::Index>(x), rows.cols() - 2);
        const double t = x - static_cast<double>(i);
        out.col(c) = (1 - t) * rows.col(i) + t * rows.col(i + 1);
    }
    return out;
}

namespace {
// The middle of the run of frames around the maximum that stay within `share` of it: the
// maximum itself for a sharp peak, the middle of a plateau (the planner's boxes hold their
// height while over or under an obstacle) rather than its first frame.
int PlateauMiddle(const Eigen::VectorXd& signal, double share) {
    Eigen::Index best = 0;
    const double top = signal.maxCoeff(&best);
    const double floor = signal.minCoeff();
    const double level = floor + share * (top - floor);
    Eigen::Index a = best, b = best;
    while (a > 0 && signal[a - 1] >= level) --a;
    while (b + 1 < signal.size() && signal[b + 1] >= level) ++b;
    return static_cast<int>((a + b) / 2);
}
}  // namespace

int FindCentreFrame(const Eigen::MatrixXd& heights, CentreRule rule) {
    constexpr double kPlateauShare = 0.995;
    if (rule == CentreRule::kHighestPeak) {
        return PlateauMiddle(heights.row(heights.rows() - 1).transpose(), kPlateauShare);
    }
    if (rule == CentreRule::kLargestExcursion) {
        Eigen::VectorXd median(heights.rows());
        for (Eigen::Index r = 0; r < heights.rows(); ++r) median[r] = RowMedian(heights, r);
        return PlateauMiddle((heights.colwise() - median).cwiseAbs().colwise().sum().transpose(),
                             kPlateauShare);
    }
    return static_cast<int>(heights.cols() / 2);
}

Eigen::MatrixXd TimeCentre(const Eigen::MatrixXd& heights, int centre) {
    const auto n = heights.cols();
    const auto shift = n / 2 - centre;
    Eigen::MatrixXd out(heights.rows(), n);
    for (Eigen::Index c = 0; c < n; ++c)
        out.col(c) = heights.col(std::clamp<Eigen::Index>(c - shift, 0, n - 1));
    return out;
}

Eigen::VectorXd StackRows(const Eigen::MatrixXd& rows) {
    Eigen::VectorXd v(rows.size());
    for (Eigen::Index r = 0; r < rows.rows(); ++r)
        v.segment(r * rows.cols(), rows.cols()) = rows.row(r).transpose();
    return v;
}

Eigen::MatrixXd UnstackRows(const Eigen::VectorXd& stacked, int rows) {
    const auto cols = stacked.size() / rows;
    Eigen::MatrixXd m(rows, cols);
    for (int r = 0; r < rows; ++r) m.row(r) = stacked.segment(r * cols, cols).transpose();
    return m;
}

std::string_view HeightReferenceName(HeightReference r) {
    return r == HeightReference::kFloor ? "floor" : "ends-baseline";
}

bool ParseHeightReference(std::string_view name, HeightReference& r) {
    for (HeightReference x : {HeightReference::kFloor, HeightReference::kEndsBaseline}) {
        if (HeightReferenceName(x) == name) {
            r = x;
            return true;
        }
    }
    return false;
}

Eigen::MatrixXd RelativeToEnds(const Eigen::MatrixXd& rows, double share) {
    const auto n = rows.cols();
    const auto k = std::max<Eigen::Index>(
        1, static_cast<Eigen::Index>(std::lround(share * static_cast<double>(n))));
    Eigen::MatrixXd out = rows;
    std::vector<double> v;
    for (Eigen::Index r = 0; r < rows.rows(); ++r) {
        v.clear();
        for (Eigen::Index c = 0; c < k; ++c) v.push_back(rows(r, c));
        for (Eigen::Index c = n - k; c < n; ++c) v.push_back(rows(r, c));
        std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
        out.row(r).array() -= v[v.size() / 2];
    }
    return out;
}

HeightVector MakeHeightVector(const Eigen::MatrixXd& heights, const HeightVectorParams& params) {
    HeightVector hv;
    hv.m = params.m;
    Eigen::MatrixXd resampled = ResampleRows(heights, params.m);
    if (params.reference == HeightReference::kEndsBaseline) resampled = RelativeToEnds(resampled);
    if (params.centre != CentreRule::kNone) {
        hv.centre_column = FindCentreFrame(resampled, params.centre);
        resampled = TimeCentre(resampled, hv.centre_column);
    }
    hv.values = StackRows(resampled);
    return hv;
}

}  // namespace mocapnav::motiondb
