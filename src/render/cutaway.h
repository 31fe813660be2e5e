#pragma once
// A cut-away view: where static geometry hides the character, the obstacles in front of it are
// cut away inside a porthole around its silhouette, down to a plane through the character's
// middle, square to the view. A ray that is inside an obstacle at that plane shows the cut
// face, darker, so the obstacle's thickness still reads, and a dark rim outlines the porthole
// on the obstacles. The floor is never cut, and shadows stay those of the whole obstacles.

#include <Eigen/Geometry>

#include "render/camera.h"

namespace mocapnav::render {

struct Cutaway {
    bool on = false;
    Eigen::Vector2f centre{0.5f, 0.5f};  // the porthole's centre and radii, in [0, 1] image units
    Eigen::Vector2f radii{0.1f, 0.1f};
    float depth_m = 0;  // the cut plane's distance from the eye along the view

    // The porthole round the moving shapes' bounds as `camera` sees them.
    static Cutaway Around(const Eigen::AlignedBox3f& character, const Camera& camera);
    // Where along the ray through image point (sx, sy) (direction `d`) the cut ends, or 0
    // where the ray is outside the porthole.
    float CutDistance(const Camera& camera, const Eigen::Vector3f& d, float sx, float sy) const;
    // Whether (sx, sy) lies on the porthole's rim, just outside it.
    bool OnRim(float sx, float sy) const;

  private:
    float Ellipse(float sx, float sy) const;  // < 1 inside the porthole
};

// --cutaway: always, never, or where static geometry covers more than 15% of the character's
// silhouette (auto, the default for the demo camera).
enum class CutawayMode { kAuto, kOn, kOff };
bool ParseCutawayMode(const char* text, CutawayMode& mode);
inline constexpr double kCutawayBelowVisible = 0.85;

}  // namespace mocapnav::render
