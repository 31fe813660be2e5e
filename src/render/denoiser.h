#pragma once
// An edge-aware denoiser for rendered frames: the edge-avoiding a-trous wavelet filter
// (Dammertz et al. 2010) with the variance-guided luminance weight of SVGF (Schied et al.
// 2017), applied to the light a surface receives rather than to its colour. Each pixel's
// colour is divided by its albedo, filtered, and multiplied back, so the floor's checker and
// the mannequin's limb colours stay sharp while the noise in their shading is smoothed.
//
// The guides are what the camera samples hit, averaged per pixel: albedo, normal and depth,
// and the variance of the pixel's luminance. Neighbours are weighted down where the normal
// turns, the depth breaks off its local slope, the albedo changes, or the luminance differs
// by more than its noise explains; a pixel with no noise keeps its value. Every output pixel
// depends only on the input, so the result is the same on any number of threads.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "render/image.h"
#include "render/shapes.h"

namespace mocapnav::render {

struct DenoiseGuides {
    int width = 0, height = 0;
    std::vector<Rgb> albedo;              // mean albedo of the samples' first hits
    std::vector<Eigen::Vector3f> normal;  // mean normal facing the camera (not unit)
    std::vector<float> depth;             // mean camera distance of the hits, metres
    std::vector<float> coverage;          // share of the samples that hit a surface
    std::vector<float> variance;          // of the pixel's mean luminance; < 0: unknown
    DenoiseGuides() = default;
    DenoiseGuides(int w, int h) { Resize(w, h); }
    void Resize(int w, int h);  // keeps the memory; the values are undefined
    size_t Index(int x, int y) const {
        return static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x);
    }
};

struct DenoiseSettings {
    int passes = 4;             // a-trous levels: taps 1, 2, 4, 8 pixels apart
    float sigma_luminance = 4;  // in standard deviations of the pixel's noise
    float normal_power = 32;    // weight (n_p . n_q)^power (a power of two)
    float sigma_depth = 1;      // in depth gradients times the tap distance
    float sigma_albedo = 0.3f;  // albedo difference (largest channel) that e-folds a weight
};

struct DenoiseStats {
    long filtered_pixels = 0;  // pixels with noise to filter (the rest are copied)
};

// Denoises `image` in place. Pixels the sky shows through (coverage < 1) are left as they
// are and do not contribute. Where the variance is unknown (one sample a pixel) it is
// estimated from the neighbours. Throws InternalError when the sizes disagree.
DenoiseStats Denoise(Image& image, const DenoiseGuides& guides,
                     const DenoiseSettings& settings = {});

}  // namespace mocapnav::render
