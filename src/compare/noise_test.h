#pragma once
// Noise-aware comparison, for renders that differ only in their sampling (after Mitsuba 3's
// statistical tests): each pixel's difference is tested against the noise both renders
// carry, as estimated by the renderer (`--variance` writes every pixel's standard error).
// A channel is significant when |a - b| / sqrt(se_a^2 + se_b^2 + quantisation) exceeds the
// Student-t critical value at level alpha / N (Bonferroni over the N channels tested), so
// the level does not depend on the image size. A few samples a pixel give heavier tails
// than the t model (measured: 1 to 2 channels of a frame in about one frame of ten), so the
// verdict tolerates a small fraction of significant pixels (tolerance.h); a moved obstacle
// makes hundreds.

#include <filesystem>
#include <vector>

#include "compare/frame_metrics.h"

namespace mocapnav::compare {

// A frame's standard-error image: 3 floats a pixel, in 8-bit sRGB steps, estimated from
// `samples` samples a pixel.
struct StandardErrorImage {
    int width = 0, height = 0, samples = 0;
    std::vector<float> se;
};

// The standard-error image of a frame `D/NAME.png` is `D/variance/NAME.exr`.
std::filesystem::path StandardErrorPath(const std::filesystem::path& frame);

// Reads one (written by render::WriteStandardError); InputError naming the file otherwise.
StandardErrorImage ReadStandardError(const std::filesystem::path& path);

struct NoiseTestSettings {
    double alpha = 0.01;  // chance that two unbiased renders fail, over the whole frame
    // Each pixel's variance is the mean over a (2r+1)^2 window: the noise of a render is
    // smooth in the image while its estimate from a few samples a pixel is not (4 samples
    // can agree by chance in a penumbra).
    int pool_radius = 1;
};

struct NoiseTestResult {
    long tested = 0, significant = 0;  // channels
    double significant_fraction = 0;   // pixels with a significant channel, of all pixels
    double max_t = 0;                  // the largest |t| and where
    int max_x = 0, max_y = 0;
    double critical_t = 0;
    int dof = 0;
};

// Tests two frames of the same size against their standard-error images (same size too;
// InputError otherwise). Masked pixels are not tested.
NoiseTestResult NoiseTest(const Rgb8Image& a, const Rgb8Image& b, const StandardErrorImage& se_a,
                          const StandardErrorImage& se_b, const NoiseTestSettings& settings,
                          const std::vector<Mask>& masks = {});

}  // namespace mocapnav::compare
