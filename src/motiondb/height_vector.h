#pragma once
// The paper's reduced model for analysis (Sec. 4.1 and 5): the heights of five observed
// points per frame, resampled to m frames, time-centred and stacked into a 5m vector.

#include <array>
#include <filesystem>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "mocap/body_parts.h"
#include "mocap/forward_kinematics.h"

namespace mocapnav::motiondb {

// The observed points, lowest first (the paper's vertices 2, 5, 8, 11 and 14). The same
// order indexes the planner's boxes h1..h5, so both models compare row by row.
enum class ObservedPoint : int { kFeet, kKnees, kPelvis, kSpine, kHead };
inline constexpr int kNumPoints = 5;
// "feet", "knees", "pelvis", "spine", "head".
std::string_view ObservedPointName(int point);

// One row of W (Eq. 1): the joints (as body parts) a vertex follows and their weights, and
// the vertex's height above the weighted joints in the bind pose.
struct PointWeights {
    std::vector<std::pair<mocap::BodyPart, double>> terms;
    double offset_m = 0.0;
};

// The sparse weight matrix W of Eq. 1 by body part, so one model serves every dialect.
struct ObservedPointModel {
    std::array<PointWeights, kNumPoints> points;
    // The paper's example weights: head, spine and pelvis follow one joint (w = 1); the knee
    // and feet vertices take 0.5 of the left and 0.5 of the right joint.
    static ObservedPointModel PaperDefaults();
    // Reads overrides from YAML: {feet: {left_foot: 0.5, right_foot: 0.5}, head: {...}, ...};
    // an `offset_m` key sets the vertex offset. Unknown keys are errors naming file:line.
    static ObservedPointModel FromYaml(const std::filesystem::path& path);
};

// W as a 5 x num_joints sparse matrix for one skeleton.
Eigen::SparseMatrix<double> WeightMatrix(const ObservedPointModel& model,
                                         const mocap::BodyPartMap& parts, int num_joints);

// Heights of the five points in every frame (5 x frames), measured from `floor_z_m`.
// Eq. 1 telescopes to p_j(t) = sum_i w_ij a_i(c_t) + offset_j, so no bind pose is needed.
Eigen::MatrixXd ComputePointHeights(const mocap::JointPositions& positions,
                                    const Eigen::SparseMatrix<double>& w,
                                    const ObservedPointModel& model, double floor_z_m);

// Which frame time-centring puts at the middle (Sec. 5.2).
enum class CentreRule {
    kNone,
    kHighestPeak,       // the paper's rule: the frame where the highest point peaks
    kLargestExcursion,  // the frame farthest from the clip's median pose (a jump's apex or a
                        // bend's lowest point), summed over the five points
};
std::string_view CentreRuleName(CentreRule rule);
bool ParseCentreRule(std::string_view name, CentreRule& rule);

// What heights are measured from.
enum class HeightReference {
    kFloor,         // the paper's: heights above the floor
    kEndsBaseline,  // each point relative to its own level at the ends of the piece (the
                    // median of the first and last 15% of frames): the shape of the motion,
                    // the same for subjects of any size
};
std::string_view HeightReferenceName(HeightReference r);
bool ParseHeightReference(std::string_view name, HeightReference& r);

struct HeightVectorParams {
    int m = 500;  // frames after resampling (paper: 500)
    CentreRule centre = CentreRule::kLargestExcursion;
    HeightReference reference = HeightReference::kFloor;
};

// Subtracts from each row its median over the first and last `share` of the columns.
Eigen::MatrixXd RelativeToEnds(const Eigen::MatrixXd& rows, double share = 0.15);

// Each row resampled to m samples by linear interpolation over normalised time.
Eigen::MatrixXd ResampleRows(const Eigen::MatrixXd& rows, int m);
// The column that time-centring moves to the middle: the peak of the rule's signal, or the
// middle of its plateau when it holds (within 0.5%) its maximum for several frames.
int FindCentreFrame(const Eigen::MatrixXd& heights, CentreRule rule);
// Shifts the columns so that `centre` lands at cols/2. Padding: the vacated columns hold the
// nearest end value ("hold ends"), so no height jumps to zero at the borders.
Eigen::MatrixXd TimeCentre(const Eigen::MatrixXd& heights, int centre);
// [row 0, row 1, ...] as one vector of rows*cols, and back.
Eigen::VectorXd StackRows(const Eigen::MatrixXd& rows);
Eigen::MatrixXd UnstackRows(const Eigen::VectorXd& stacked, int rows);

// A height vector: 5m stacked heights, plus where its centre came from.
struct HeightVector {
    Eigen::VectorXd values;
    int m = 0;
    int centre_column = -1;  // column (after resampling, before shifting) that was centred
};

// Resample -> time-centre -> stack, for a 5 x F height series of any length F >= 2.
HeightVector MakeHeightVector(const Eigen::MatrixXd& heights, const HeightVectorParams& params);

}  // namespace mocapnav::motiondb
