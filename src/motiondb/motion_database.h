#pragma once
// The motion database (paper Sec. 5): labelled examples, their kernel-PCA coordinates, and
// what a classifier needs. Built once, then immutable and shared read-only; saved to one
// versioned file that loads without the BVH files.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mocap/clip_library.h"
#include "motiondb/clip_analysis.h"
#include "motiondb/database_config.h"
#include "motiondb/kernel_pca.h"
#include "motiondb/motion_example.h"

namespace mocapnav::motiondb {

// A clip ready to be cut into examples.
struct SourceClip {
    std::string collection;  // "cmu" or "extra"
    std::string name;        // file stem
    std::string label;
    double fps = 120;
    ClipAnalysis analysis;
};

// Analyses the clips the config selects (in parallel; order kept).
std::vector<SourceClip> PrepareSourceClips(const std::vector<mocap::LibraryClip>& clips,
                                           const DatabaseConfig& config);

// Cuts each clip by the config's rule and makes the examples' height vectors and parameters.
std::vector<MotionExample> MakeExamples(const std::vector<SourceClip>& clips,
                                        const DatabaseConfig& config);

class MotionDatabase {
  public:
    // The file format version this build writes and reads.
    static constexpr std::uint32_t kFileVersion = 1;

    // Fits the PCA (k components, or the smallest k holding config.variance_share) and the
    // reject distance. `data` says which motion data the examples came from.
    static MotionDatabase Build(std::vector<MotionExample> examples, const DatabaseConfig& config,
                                std::string data);

    // Writes the database atomically. Load() checks the magic tag, version, sizes and a
    // checksum, and throws InputError naming the file when any is wrong.
    void Save(const std::filesystem::path& path) const;
    static MotionDatabase Load(const std::filesystem::path& path);

    const DatabaseConfig& config() const { return config_; }
    const std::vector<MotionExample>& examples() const { return examples_; }
    const PcaModel& pca() const { return pca_; }
    // N x k coordinates of the examples.
    const Eigen::MatrixXd& coordinates() const { return coordinates_; }
    const std::vector<std::string>& example_labels() const { return labels_; }
    double reject_distance() const { return reject_distance_; }
    const std::string& data_description() const { return data_; }
    // Each example's height vector as a row (N x 5m).
    Eigen::MatrixXd HeightVectorRows() const;
    std::string ToString() const;

  private:
    void Finish();  // derives labels_ and coordinates_ from examples_ and pca_

    DatabaseConfig config_;
    std::vector<MotionExample> examples_;
    PcaModel pca_;
    Eigen::MatrixXd coordinates_;
    std::vector<std::string> labels_;
    double reject_distance_ = 0;
    std::string data_;
};

// Rows of the examples' height vectors (N x 5m).
Eigen::MatrixXd StackHeightVectors(const std::vector<MotionExample>& examples);

}  // namespace mocapnav::motiondb
