#pragma once
// FLIP (Andersson et al., "FLIP: A Difference Evaluator for Alternating Images", HPG 2020),
// the LDR version, written from the paper: the perceptual measure of `mocapnav compare`.
// A colour pipeline (the images filtered by the eye's contrast sensitivity in a linearised
// opponent space, then compared by HyAB distance in Hunt-adjusted L*a*b*) and a feature
// pipeline (edges and points of the luminance, by Gaussian derivatives) give a per-pixel
// error in [0, 1]; the frame's value is its mean. Every filter is separable, so a 960x540
// frame pair costs tens of milliseconds on one core (OIIO's Yee took 1.5 s).

#include <vector>

#include "compare/frame_metrics.h"

namespace mocapnav::compare {

struct FlipSettings {
    // Pixels per degree of visual angle: the paper's default, a 0.7 m wide 4K monitor
    // seen from 0.7 m.
    double pixels_per_degree = 67.0;
};

// The per-pixel FLIP error of two frames of the same size (InputError otherwise), row-major.
std::vector<float> FlipErrorMap(const Rgb8Image& reference, const Rgb8Image& test,
                                const FlipSettings& settings = {});

// The mean of FlipErrorMap.
double MeanFlip(const Rgb8Image& reference, const Rgb8Image& test,
                const FlipSettings& settings = {});

}  // namespace mocapnav::compare
