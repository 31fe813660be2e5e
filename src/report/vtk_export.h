#pragma once
// Polylines and points with per-point data as VTK XML PolyData (.vtp), for ParaView.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace mocapnav::report {

struct PolyData {
    std::vector<Eigen::Vector3d> points;
    std::vector<std::vector<int>>
        lines;              // each a polyline of point indices (fewer than 2: skipped)
    bool vertices = false;  // also emit every point as a vertex cell
    std::vector<std::pair<std::string, std::vector<double>>> point_scalars;  // one value per point
    std::vector<std::pair<std::string, std::vector<double>>>
        line_scalars;  // one value per written line
};

// Writes the file atomically; throws InputError when VTK cannot write it.
void WriteVtp(const PolyData& data, const std::filesystem::path& path);
// Reads the points and polylines of a .vtp file (no scalars); throws InputError naming it.
PolyData ReadVtp(const std::filesystem::path& path);

}  // namespace mocapnav::report
