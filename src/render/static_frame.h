#pragma once
// Fixed cameras in the cached renderer: what the camera sees of the static world, rendered
// once (each pixel's colour, and the box around the points its samples hit). In a later
// frame from the same camera a pixel is copied from it unless the moving shapes could change
// it: their screen rectangle covers it, their shadow could fall on its points, or they come
// within the sky's occlusion range of them.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "render/denoiser.h"
#include "render/shapes.h"

namespace mocapnav::render {

struct StaticFrame {
    std::string key;  // the camera and settings it was rendered for
    int width = 0, height = 0;
    std::vector<Rgb> color;                    // per pixel, the static world alone
    std::vector<Eigen::AlignedBox3f> hit_box;  // per pixel; empty where it sees only sky
    DenoiseGuides guides;                      // when the frame is denoised
    // A copied pixel's guides: what it sees, with no noise to filter.
    void CopyGuides(size_t i, DenoiseGuides& to) const {
        if (guides.width == 0) return;
        to.albedo[i] = guides.albedo[i];
        to.normal[i] = guides.normal[i];
        to.depth[i] = guides.depth[i];
        to.coverage[i] = guides.coverage[i];
        to.variance[i] = 0;
    }
};

}  // namespace mocapnav::render
