#include "render/character_view.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/single_rays.h"

namespace mocapnav::render {
namespace {

// The cells of the grid the moving shapes' bounds cover on screen (all when any corner is
// behind the camera).
void ScreenRect(const Eigen::AlignedBox3f& box, const Camera& camera, int columns, int rows,
                int& x0, int& x1, int& y0, int& y1) {
    x0 = 0, x1 = columns - 1, y0 = 0, y1 = rows - 1;
    Eigen::AlignedBox2f screen;
    for (int c = 0; c < 8; ++c) {
        Eigen::Vector2f p;
        if (!camera.Project(box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c)), p)) return;
        screen.extend(p);
    }
    x0 = std::clamp(static_cast<int>(std::floor(screen.min().x() * columns)), 0, columns - 1);
    x1 = std::clamp(static_cast<int>(std::ceil(screen.max().x() * columns)), 0, columns - 1);
    y0 = std::clamp(static_cast<int>(std::floor(screen.min().y() * rows)), 0, rows - 1);
    y1 = std::clamp(static_cast<int>(std::ceil(screen.max().y() * rows)), 0, rows - 1);
}

}  // namespace

CharacterView MeasureCharacterView(const RenderWorld& world, const Camera& camera, int columns,
                                   int rows, const Cutaway& cutaway) {
    CharacterView view;
    if (world.dynamic_bounds().isEmpty() || columns < 1 || rows < 1) return view;
    int x0, x1, y0, y1;
    ScreenRect(world.dynamic_bounds(), camera, columns, rows, x0, x1, y0, y1);
    int visible = 0, top = rows, bottom = -1;
    for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
            const float sx = (static_cast<float>(x) + 0.5f) / static_cast<float>(columns),
                        sy = (static_cast<float>(y) + 0.5f) / static_cast<float>(rows);
            const Eigen::Vector3f d = camera.Direction(sx, sy);
            const float inf = std::numeric_limits<float>::infinity();
            const float t = HitDistance(world.dynamic_scene(), camera.eye, d, 0, inf, inf);
            if (!std::isfinite(t)) continue;
            ++view.silhouette_rays;
            top = std::min(top, y), bottom = std::max(bottom, y);
            // Cut away, only what lies beyond the cut plane can hide the character.
            const float from = cutaway.CutDistance(camera, d, sx, sy);
            const bool hidden =
                from < t && Occluded(world.static_scene(), camera.eye, d, from, 0.9999f * t);
            visible += hidden ? 0 : 1;
        }
    }
    if (view.silhouette_rays > 0) {
        view.visible_fraction = static_cast<double>(visible) / view.silhouette_rays;
        view.screen_height = static_cast<double>(bottom - top + 1) / rows;
    }
    return view;
}

}  // namespace mocapnav::render
