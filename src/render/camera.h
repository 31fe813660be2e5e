#pragma once
// Pinhole cameras and the framings the figures use: `side` (the paper's view, across the
// direction of travel), `top` (Fig. 14a), `three-quarter` (raised and diagonal) framing the
// whole path, and `follow`, which keeps the character in view from the side.

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace mocapnav::render {

struct Camera {
    Eigen::Vector3f eye = Eigen::Vector3f::Zero();
    Eigen::Vector3f forward = Eigen::Vector3f::UnitX();  // unit
    Eigen::Vector3f right = -Eigen::Vector3f::UnitY();   // unit
    Eigen::Vector3f up = Eigen::Vector3f::UnitZ();       // unit
    float tan_half_vfov = 0.4f;
    float aspect = 16.0f / 9.0f;  // width / height

    // Direction through image position (sx, sy) in [0, 1]^2, (0, 0) the top-left corner.
    Eigen::Vector3f Direction(float sx, float sy) const;
    // Image position of a world point in [0, 1]^2 (outside for points off screen); false when
    // it is behind the camera.
    bool Project(const Eigen::Vector3f& p, Eigen::Vector2f& image) const;
};

Camera LookAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, float vfov_deg,
              float aspect, const Eigen::Vector3f& up_hint = Eigen::Vector3f::UnitZ());

// demo: a three-quarter view from behind that follows the character, critically damped so it
// glides rather than swings with each step, its heading from the path travelled (not the
// pelvis) and its aim led ahead so the next obstacle comes into view before it is reached.
enum class CameraKind { kSide, kFollow, kTop, kThreeQuarter, kDemo };
std::string_view CameraKindName(CameraKind kind);
// Parses "side", "follow", "top", "three-quarter" or "demo"; false when it is none.
bool ParseCameraKind(std::string_view name, CameraKind& kind);

// What a framing must keep in view.
struct Framing {
    Eigen::AlignedBox3f bounds;                  // the path with the character's height, obstacles
    Eigen::Vector2f travel = {1, 0};             // main direction of travel (start to goal)
    std::vector<Eigen::Vector3f> trajectory;     // the character's root, per frame (follow, demo)
    float fps = 30;                              // frames a second of the trajectory
    std::vector<Eigen::AlignedBox3f> obstacles;  // what the demo camera shows as it nears
    float vfov_deg = 40;
};

// Whether the camera of `kind` is the same in every frame (all but `follow` and `demo`).
inline bool IsFixedCamera(CameraKind kind) {
    return kind != CameraKind::kFollow && kind != CameraKind::kDemo;
}

// The camera of `kind` for frame `frame` (only `follow` and `demo` depend on the frame).
Camera FrameCamera(CameraKind kind, const Framing& framing, float aspect, int frame);

}  // namespace mocapnav::render
