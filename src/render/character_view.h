#pragma once
// How the character shows in a frame: the share of its silhouette the viewer sees (the rest
// hidden behind static geometry) and the height of the silhouette on screen. Both from a
// grid of camera rays, traced once against the moving shapes alone and once against the
// whole world.

#include "render/camera.h"
#include "render/cutaway.h"
#include "render/render_world.h"

namespace mocapnav::render {

struct CharacterView {
    int silhouette_rays = 0;      // grid rays that meet the character with nothing else there
    double visible_fraction = 1;  // of those, the share that meet it first in the world
    double screen_height = 0;     // the silhouette's rows, over the image height (0 to 1)
};

// A `columns` x `rows` grid over the image of `camera` (one ray a cell centre), with the
// obstacles cut away as `cutaway` says.
CharacterView MeasureCharacterView(const RenderWorld& world, const Camera& camera, int columns,
                                   int rows, const Cutaway& cutaway = {});

}  // namespace mocapnav::render
