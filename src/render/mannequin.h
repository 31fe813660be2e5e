#pragma once
// A mannequin made from a skeleton: round cones along the bones, sized from the bone lengths
// (thigh, shin, arm thickness scale with the leg), a torso filled across the hips and
// shoulders, a head sphere and a nose that shows where the character faces. Coloured by body
// side (left blue, right red) or by the behaviour segment a frame belongs to.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "mocap/body_parts.h"
#include "mocap/skeleton.h"
#include "render/shapes.h"

namespace mocapnav::render {

class Mannequin {
  public:
    Mannequin(const mocap::Skeleton& skeleton, const mocap::BodyPartMap& parts, double unit_to_m);

    // The shapes of one pose. `joints` holds every joint's position in scene metres (3 x
    // joints, as mocap::ComputeFramePositions gives). With `behaviour`, the body takes that
    // colour (left limbs darker so the sides still read); otherwise colours are by side.
    void Pose(const Eigen::Matrix3Xd& joints, const std::optional<Rgb>& behaviour,
              DynamicShapes& out) const;

    int num_bones() const { return static_cast<int>(bones_.size()); }
    double scale() const { return scale_; }  // leg length / 0.85 m

  private:
    enum class Side { kCentre, kLeft, kRight };
    struct Bone {
        int from = 0, to = 0;
        float radius_from = 0, radius_to = 0;
        Side side = Side::kCentre;
    };
    Rgb Color(Side side, const std::optional<Rgb>& behaviour) const;

    std::vector<Bone> bones_;
    int head_ = -1, head_end_ = -1, left_hip_ = -1, right_hip_ = -1;
    std::vector<int> shoulders_;  // arm roots, left then right, when found
    double scale_ = 1;
};

}  // namespace mocapnav::render
