#include "render/image.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/plugin.h"
#include "render/image_codec.h"

namespace mocapnav::render {
namespace {

std::string Lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

void WriteFile(const std::filesystem::path& path, int width, int height, PixelType stored,
               PixelType given, const void* pixels, const std::vector<ImageAttribute>& attributes) {
    std::filesystem::create_directories(path.parent_path().empty() ? "." : path.parent_path());
    core::TempFile temp(path);
    const std::string error =
        Codec().write(temp.path().string(), width, height, stored, given, pixels, attributes);
    if (!error.empty()) throw core::InputError({path.string()}, error);
    temp.Commit();
}

// The first three channels of `path` as `want`; fewer channels is an error.
ReadPixels ReadFile(const std::filesystem::path& path, PixelType want,
                    const char* int_attribute = nullptr, int* int_value = nullptr) {
    ReadPixels px;
    const std::string error = Codec().read(path.string(), want, px, int_attribute, int_value);
    if (!error.empty()) throw core::InputError({path.string()}, error);
    if (px.channels < 3) throw core::InputError({path.string()}, "not an RGB image");
    return px;
}

}  // namespace

float SrgbSlope(float v) {
    v = std::clamp(v, 0.0f, 1.0f);
    return v <= 0.0031308f ? 12.92f : (1.055f / 2.4f) * std::pow(v, 1 / 2.4f - 1);
}

float LinearToSrgb(float v) {
    v = std::clamp(v, 0.0f, 1.0f);
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1 / 2.4f) - 0.055f;
}

std::vector<std::uint8_t> ToSrgb8(const Image& image) {
    // A table over 4096 linear levels: exact to well under one 8-bit step, and ~20x faster
    // than pow() per channel on a 720p frame.
    static const std::vector<std::uint8_t> table = [] {
        std::vector<std::uint8_t> t(4097);
        for (int i = 0; i <= 4096; ++i)
            t[static_cast<size_t>(i)] =
                static_cast<std::uint8_t>(std::lround(255 * LinearToSrgb(i / 4096.0f)));
        return t;
    }();
    std::vector<std::uint8_t> out(image.rgb.size());
    for (size_t i = 0; i < image.rgb.size(); ++i) {
        const float v = std::clamp(image.rgb[i], 0.0f, 1.0f);
        out[i] = table[static_cast<size_t>(std::lround(v * 4096))];
    }
    return out;
}

void WritePng(const std::filesystem::path& path, int width, int height,
              const std::vector<std::uint8_t>& srgb8) {
    // zlib level 1 and no row filter: rendered frames are noisy, so PNG's adaptive filters
    // cost time and even make files larger (960x540 frame: 11.8 ms and 257 KB, against
    // 23 ms / 336 KB with adaptive filters and 88 ms / 274 KB at the default level 6).
    WriteFile(path, width, height, PixelType::kUint8, PixelType::kUint8, srgb8.data(),
              {{"png:compressionLevel", 1, ""},
               {"png:filter", 8, ""},  // PNG_FILTER_NONE
               {"oiio:ColorSpace", 0, "sRGB"}});
}

void WriteImage(const std::filesystem::path& path, const Image& image) {
    const std::string ext = Lower(path.extension().string());
    if (ext == ".exr") {
        WriteFile(path, image.width, image.height, PixelType::kHalf, PixelType::kFloat,
                  image.rgb.data(), {{"compression", 0, "zip"}, {"oiio:ColorSpace", 0, "Linear"}});
        return;
    }
    if (ext == ".png") {
        WritePng(path, image.width, image.height, ToSrgb8(image));
        return;
    }
    if (ext != ".jpg" && ext != ".jpeg" && ext != ".tif" && ext != ".tiff") {
        throw core::InputError({path.string()},
                               "unknown image extension (expected .png, .exr, .jpg or .tif)");
    }
    const auto pixels = ToSrgb8(image);
    WriteFile(path, image.width, image.height, PixelType::kUint8, PixelType::kUint8, pixels.data(),
              {{"oiio:ColorSpace", 0, "sRGB"}});
}

void WriteStandardError(const std::filesystem::path& path, const Image& standard_error,
                        int samples) {
    WriteFile(path, standard_error.width, standard_error.height, PixelType::kHalf,
              PixelType::kFloat, standard_error.rgb.data(),
              {{"compression", 0, "zip"}, {"mocapnav:samples", samples, ""}});
}

std::vector<std::uint8_t> ReadImage8(const std::filesystem::path& path, int& width, int& height) {
    ReadPixels px = ReadFile(path, PixelType::kUint8);
    width = px.width;
    height = px.height;
    return std::move(px.bytes);
}

Image ReadImageFloat(const std::filesystem::path& path, const char* int_attribute, int* int_value) {
    ReadPixels px = ReadFile(path, PixelType::kFloat, int_attribute, int_value);
    Image image;
    image.width = px.width;
    image.height = px.height;
    image.rgb = std::move(px.floats);
    return image;
}

void DrawText(Image& image, int x, int y, const std::string& text, int size,
              const std::filesystem::path& font, const std::array<float, 3>& color, int shadow) {
    const std::string error = Codec().draw_text(image.rgb.data(), image.width, image.height, x, y,
                                                text, size, font.string(), color.data(), shadow);
    if (!error.empty()) throw core::InputError({font.string()}, error);
}

// As OpenImageIO's ImageBufAlgo::compare: over every channel of 0-1 values, a pixel fails
// when one of its channels differs by more than the threshold.
ImageComparison CompareImages(const std::filesystem::path& a, const std::filesystem::path& b,
                              float fail_threshold) {
    const Image A = ReadImageFloat(a), B = ReadImageFloat(b);
    ImageComparison c;
    c.same_size = A.width == B.width && A.height == B.height;
    if (!c.same_size) return c;
    double sum = 0;
    for (size_t p = 0; p < A.rgb.size() / 3; ++p) {
        bool fails = false;
        for (size_t k = 0; k < 3; ++k) {
            const double d = std::abs(static_cast<double>(A.rgb[3 * p + k]) -
                                      static_cast<double>(B.rgb[3 * p + k]));
            sum += d;
            c.max_error = std::max(c.max_error, d);
            fails |= d > static_cast<double>(fail_threshold);
        }
        c.failing_pixels += fails;
    }
    const double pixels = static_cast<double>(A.width) * A.height;
    c.mean_error = sum / std::max(1.0, 3 * pixels);
    c.failing_fraction = static_cast<double>(c.failing_pixels) / std::max(1.0, pixels);
    return c;
}

const ImageCodec& Codec() {
    static const ImageCodec* codec = [] {
        using Entry = const ImageCodec* (*)();
        return reinterpret_cast<Entry>(core::PluginSymbol("oiio", kImageCodecSymbol))();
    }();
    return *codec;
}

}  // namespace mocapnav::render
