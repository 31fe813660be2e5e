#pragma once
// Figures of the motion database: the paper's Fig. 7, 12 and 13.

#include <filesystem>
#include <string>
#include <vector>

#include "motiondb/behaviour_classifier.h"
#include "motiondb/motion_database.h"
#include "report/figure.h"
#include "segment/path_segmenter.h"

namespace mocapnav::scenario {

// Fig. 7: the examples in the first three components, coloured by label.
void DrawDatabaseFigure(const motiondb::MotionDatabase& db, const std::filesystem::path& png);
// Fig. 12: a query projected among the examples, its nearest neighbour marked.
void DrawQueryFigure(const motiondb::MotionDatabase& db, const motiondb::Classification& query,
                     const std::string& query_name, const std::filesystem::path& png);
// Fig. 12/17a/18b for a whole path: the examples with every classified segment of a path
// projected among them, marked and numbered in path order.
void DrawSegmentsFigure(const motiondb::MotionDatabase& db,
                        const std::vector<segment::ClassifiedSegment>& segments,
                        const std::string& title, const std::filesystem::path& png,
                        report::FigureMode figures = report::FigureMode::kDraw);
// Fig. 13: one height vector reconstructed with 1..N components of a PCA fitted without it.
void DrawReconstructionFigure(const motiondb::PcaModel& pca, const Eigen::VectorXd& height_vector,
                              int m, const std::string& name, const std::filesystem::path& png);

}  // namespace mocapnav::scenario
