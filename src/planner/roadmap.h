#pragma once
// The roadmap of the learning phase (paper Sec. 6.1), exported from OMPL's PRM into a
// compact, immutable form that the query phase searches and that can be saved, so that a
// second query loads it instead of rebuilding it.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "planner/box_model.h"

namespace mocapnav::planner {

class PlanningContext;

struct Milestone {
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    double heading_rad = 0;  // a line: the query chooses the direction along it
    BoxHeights heights{};    // Chainmail-repaired heights at the milestone
};

struct RoadmapEdge {
    int a = 0, b = 0;
    double length_m = 0;  // arc length of the Bezier local path
};

struct LearningStats {
    double seconds = 0;
    long milestones = 0, edges = 0, components = 0;
    long sampler_attempts = 0, repaired_samples = 0, rejected_samples = 0;
    long curve_checks = 0, curve_samples = 0, collision_tests = 0;
};

struct Roadmap {
    static constexpr std::uint32_t kFileVersion = 1;
    std::vector<Milestone> milestones;
    std::vector<RoadmapEdge> edges;
    LearningStats stats;
    // Identifies the scene, box model and planner settings the roadmap was built for.
    std::uint64_t fingerprint = 0;

    // Edge indices touching each milestone.
    std::vector<std::vector<int>> Adjacency() const;
    // Number of connected components.
    long Components() const;
    void Save(const std::filesystem::path& path) const;
    // Throws InputError naming the file for a bad tag, version, size or checksum.
    static Roadmap Load(const std::filesystem::path& path);
};

// A fingerprint of what a roadmap depends on (scene geometry, box model, planner settings).
std::uint64_t RoadmapFingerprint(const PlanningContext& context);

// Grows OMPL's PRM, with the context's Chainmail sampler and Bezier motion validator, to the
// settings' milestone count, and exports it.
Roadmap LearnRoadmap(PlanningContext& context);

}  // namespace mocapnav::planner
