#pragma once
// Small worlds with known answers for the renderer's tests.

#include <memory>

#include "render/render_world.h"
#include "render/renderer.h"

namespace mocapnav::testing {

std::shared_ptr<const render::EmbreeDevice> TestDevice();

// A uniform floor (no checker) of albedo `albedo`, nothing else.
render::StaticWorld PlainFloor(float albedo);

// A box mesh (centre, size) of one albedo.
render::Mesh BoxMesh(const Eigen::Vector3f& center, const Eigen::Vector3f& size,
                     const render::Rgb& albedo);

// Sun only, no sky, no background light: shading is exactly albedo * sun * cos.
render::Lighting SunOnly(const Eigen::Vector3f& to_sun, float sun);

// A small scene with a box, a path strip, a capsule figure and a sphere, for goldens and
// determinism. `box_shift_m` moves the box along x (a deliberate change).
render::StaticWorld GoldenWorld(float box_shift_m = 0);
render::DynamicShapes GoldenFigure();

}  // namespace mocapnav::testing
