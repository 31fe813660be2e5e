#include "render/cutaway.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace mocapnav::render {
namespace {

// The porthole: the silhouette's screen bounds grown by a quarter and a margin of 2% of the
// image, so the body never touches the rim.
constexpr float kGrow = 1.25f, kMargin = 0.02f;
// The rim's width, as a share of the image (3 pixels at 540 rows).
constexpr float kRim = 0.006f;

}  // namespace

Cutaway Cutaway::Around(const Eigen::AlignedBox3f& character, const Camera& camera) {
    Cutaway c;
    if (character.isEmpty()) return c;
    Eigen::AlignedBox2f screen;
    for (int k = 0; k < 8; ++k) {
        Eigen::Vector2f p;
        if (!camera.Project(character.corner(static_cast<Eigen::AlignedBox3f::CornerType>(k)), p))
            return c;  // the character behind the camera: nothing to cut for
        screen.extend(p);
    }
    c.on = true;
    c.centre = screen.center();
    // An ellipse through the corners of a box of half-sizes h has radii sqrt(2) h.
    c.radii = (1.41421356f * kGrow * 0.5f * screen.sizes()).array() + kMargin;
    c.depth_m = (character.center() - camera.eye).dot(camera.forward);
    return c;
}

float Cutaway::Ellipse(float sx, float sy) const {
    const float x = (sx - centre.x()) / radii.x(), y = (sy - centre.y()) / radii.y();
    return x * x + y * y;
}

float Cutaway::CutDistance(const Camera& camera, const Eigen::Vector3f& d, float sx,
                           float sy) const {
    if (!on || Ellipse(sx, sy) >= 1) return 0;
    const float along = d.dot(camera.forward);
    return along > 1e-6f ? depth_m / along : 0;
}

bool Cutaway::OnRim(float sx, float sy) const {
    if (!on) return false;
    // sqrt(e) - 1 is the distance beyond the rim in radii; times the smaller radius, nearly
    // the distance in the image.
    const float beyond = std::sqrt(Ellipse(sx, sy)) - 1;
    return beyond >= 0 && beyond * std::min(radii.x(), radii.y()) < kRim;
}

bool ParseCutawayMode(const char* text, CutawayMode& mode) {
    if (!std::strcmp(text, "auto")) return mode = CutawayMode::kAuto, true;
    if (!std::strcmp(text, "on")) return mode = CutawayMode::kOn, true;
    if (!std::strcmp(text, "off")) return mode = CutawayMode::kOff, true;
    return false;
}

}  // namespace mocapnav::render
