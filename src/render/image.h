#pragma once
// Images: linear RGB floats while rendering; 8-bit sRGB for PNG and video, half-float linear
// for EXR. Files go through OpenImageIO, loaded on first use (render/image_codec.h), and are
// written atomically.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace mocapnav::render {

struct Image {
    int width = 0, height = 0;
    std::vector<float> rgb;  // linear, row-major from the top row, 3 floats a pixel
    Image() = default;
    Image(int w, int h) : width(w), height(h), rgb(static_cast<size_t>(3 * w * h), 0.0f) {}
    float* Pixel(int x, int y) { return rgb.data() + 3 * (static_cast<size_t>(y) * width + x); }
    const float* Pixel(int x, int y) const {
        return rgb.data() + 3 * (static_cast<size_t>(y) * static_cast<size_t>(width) + x);
    }
};

// sRGB transfer function of one linear value in [0, 1] (clamped).
float LinearToSrgb(float linear);
// d sRGB / d linear at v (clamped to [0, 1], as LinearToSrgb clamps).
float SrgbSlope(float linear);
// The image as 8-bit sRGB, 3 bytes a pixel.
std::vector<std::uint8_t> ToSrgb8(const Image& image);

// Writes by extension: .png (8-bit sRGB, fast zlib level), .exr (linear half floats),
// .jpg/.tif (8-bit sRGB). Atomic: an interrupted write leaves no file behind.
void WriteImage(const std::filesystem::path& path, const Image& image);
// Writes 8-bit sRGB pixels (as ToSrgb8 gives) to a PNG atomically.
void WritePng(const std::filesystem::path& path, int width, int height,
              const std::vector<std::uint8_t>& srgb8);

// Writes a standard-error image (RenderFrame's, in 8-bit sRGB steps) as a float EXR that
// records the samples a pixel it was estimated from (attribute "mocapnav:samples").
void WriteStandardError(const std::filesystem::path& path, const Image& standard_error,
                        int samples);

// Reads any image OpenImageIO reads, as 8-bit RGB (first three channels). Throws InputError.
std::vector<std::uint8_t> ReadImage8(const std::filesystem::path& path, int& width, int& height);
// The same as floats (0-1 for 8-bit files, as stored for float ones); with `int_attribute`,
// that attribute's value (0 when absent) into `*int_value`.
Image ReadImageFloat(const std::filesystem::path& path, const char* int_attribute = nullptr,
                     int* int_value = nullptr);

// Draws `text` at (x, y), top left, `size` pixels high in the .ttf `font`, with a drop
// shadow of `shadow` pixels. Throws InputError.
void DrawText(Image& image, int x, int y, const std::string& text, int size,
              const std::filesystem::path& font, const std::array<float, 3>& color, int shadow);

// Golden comparison as OpenImageIO's ImageBufAlgo::compare: a pixel fails when a channel
// differs by more than `fail_threshold` (0-1 of full scale).
struct ImageComparison {
    bool same_size = false;
    double mean_error = 0, max_error = 0;  // 0-1 of full scale
    long failing_pixels = 0;
    double failing_fraction = 0;
};
ImageComparison CompareImages(const std::filesystem::path& a, const std::filesystem::path& b,
                              float fail_threshold);

}  // namespace mocapnav::render
