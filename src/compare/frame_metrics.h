#pragma once
// How two renders of the same frame differ, in the measures rendering engineers use: mean
// absolute and RMS error, PSNR, the largest error and where it is, the share of pixels over a
// per-pixel threshold, SSIM, and a perceptual measure (FLIP, Andersson et al. 2020: flip.h).
// PSNR and SSIM are computed as FFmpeg's psnr and ssim filters do on RGB frames (8-bit
// values; SSIM over 8x8 windows stepped by 4 pixels, the planes averaged), so a user can check
// a verdict with `ffmpeg -lavfi ssim`.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace mocapnav::compare {

// An 8-bit RGB image as read from a frame file, 3 bytes a pixel, top row first.
struct Rgb8Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;
};

// Reads a frame (PNG, JPEG, EXR, ... through OpenImageIO) as 8-bit RGB. A missing, corrupt or
// truncated file is an InputError naming it.
Rgb8Image ReadFrame(const std::filesystem::path& path);

// A pixel rectangle left out of a comparison (e.g. a timestamp overlay).
struct Mask {
    int x = 0, y = 0, width = 0, height = 0;
    bool Contains(int px, int py) const {
        return px >= x && px < x + width && py >= y && py < y + height;
    }
};

// Whether any of the masks covers the pixel.
inline bool Masked(const std::vector<Mask>& masks, int x, int y) {
    for (const Mask& m : masks)
        if (m.Contains(x, y)) return true;
    return false;
}

struct FrameMetrics {
    double mae = 0, rmse = 0;  // 0-1 of full scale, over every channel of every pixel
    double psnr_db = 0;        // kPsnrIdentical when the frames are the same
    double max_abs = 0;        // the largest channel difference, 0-1
    int max_x = 0, max_y = 0, max_channel = 0;
    double fail_fraction = 0;  // pixels with a channel over the threshold
    double ssim = 1;           // FFmpeg's "All" value
    double flip = 0;           // mean FLIP error, 0 (the same) to 1
};

// PSNR reported for identical frames (FFmpeg says "inf"; JSON has no infinity).
inline constexpr double kPsnrIdentical = 100;

// Compares two frames of the same size (InputError naming both sizes otherwise). A pixel
// fails when a channel differs by more than `pixel_threshold` (0-1); masked pixels count as
// equal in every measure.
FrameMetrics CompareFrames(const Rgb8Image& a, const Rgb8Image& b, double pixel_threshold,
                           const std::vector<Mask>& masks = {});

// FFmpeg's SSIM of two same-sized RGB frames (the average of the three planes' SSIM).
double Ssim(const Rgb8Image& a, const Rgb8Image& b);

// Writes a frame as a PNG, atomically.
void WriteFrame(const Rgb8Image& image, const std::filesystem::path& png);

// Writes a heat map of the per-pixel largest channel difference (black 0, through red and
// yellow to white at `full_scale` and above) as a PNG, atomically.
void WriteDifferenceMap(const Rgb8Image& a, const Rgb8Image& b, double full_scale,
                        const std::filesystem::path& png);

}  // namespace mocapnav::compare
