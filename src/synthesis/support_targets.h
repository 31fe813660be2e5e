#pragma once
// Where a crawl's support point (a knee, a wrist, an elbow) rests on the floor over the
// frames, what it is carried to between rests, and how far over the floor it keeps while it
// sweeps along. Internal to the synthesis stage (PlantCrawlSupports).

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "synthesis/rig.h"

namespace mocapnav::synthesis {

// Targets (file frame) of one support point over frames, where `set`: kRest where it rests,
// kCarried where a rest's correction is carried or faded. A knee takes only x and z.
constexpr char kRest = 1, kCarried = 2;
struct PointTargets {
    std::vector<Eigen::Vector3d> at;
    std::vector<char> set;
    std::vector<double> lift_m;  // over the floor, stepping from one rest to the next
};

// Moves a rest's spot (frames a..b, the point at its mean there) where it must be.
using PlaceRest = std::function<Eigen::Vector3d(int a, int b, const Eigen::Vector3d& mean)>;

// Where joint j rests over the frames (`p`: joint positions, file units; `arm`: a wrist or
// elbow, else a knee; `radius_m` its capsule's): empty when no frame is crawling (pelvis below
// `crawl_pelvis_m`).
PointTargets PlanSupport(const CharacterRig& rig, const std::vector<Eigen::Matrix3Xd>& p, int j,
                         bool arm, double radius_m, double fps, double crawl_pelvis_m,
                         const PlaceRest& place = {});

// How far above the floor joint j keeps at frame f while it sweeps along (m).
double SweepClearance(const CharacterRig& rig, const std::vector<Eigen::Matrix3Xd>& p,
                      const PointTargets& t, int j, size_t f, double fps);

}  // namespace mocapnav::synthesis
