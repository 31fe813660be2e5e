#pragma once
// Internal to render/: the entry points of the OpenImageIO plugin (libmocapnav_oiio.so,
// render/oiio_plugin.cpp), which image.cpp loads on first use (core/plugin.h says why). Plain
// functions over plain buffers: nothing of OpenImageIO's crosses the boundary. Each returns ""
// or what went wrong; the callers turn that into core::InputError naming the file.

#include <cstdint>
#include <string>
#include <vector>

namespace mocapnav::render {

enum class PixelType { kUint8, kHalf, kFloat };

// A named attribute of an image file: an int, or text when `text` is not empty.
struct ImageAttribute {
    std::string name;
    int value = 0;
    std::string text;
};

// Pixels read from a file: its first three channels, row by row, in the type asked for.
struct ReadPixels {
    int width = 0, height = 0, channels = 0;
    std::vector<std::uint8_t> bytes;  // kUint8
    std::vector<float> floats;        // kFloat
};

struct ImageCodec {
    // Writes `width` x `height` RGB `pixels` of type `given` to `path`, stored as `stored`,
    // with the format chosen by the extension.
    std::string (*write)(const std::string& path, int width, int height, PixelType stored,
                         PixelType given, const void* pixels,
                         const std::vector<ImageAttribute>& attributes);
    // Reads the first three channels of `path` as `want` (kUint8 or kFloat); with
    // `int_attribute`, its value (or 0) into `*int_value`. An image of fewer than three
    // channels comes back with `channels` set and no pixels.
    std::string (*read)(const std::string& path, PixelType want, ReadPixels& out,
                        const char* int_attribute, int* int_value);
    // Draws `text` onto linear RGB floats at (x, y), top left, in `font` (a .ttf path, or ""
    // for OpenImageIO's own), `size` pixels high, with a drop shadow of `shadow` pixels.
    std::string (*draw_text)(float* rgb, int width, int height, int x, int y,
                             const std::string& text, int size, const std::string& font,
                             const float color[3], int shadow);
};

// The symbol the plugin exports: `const ImageCodec* mocapnav_image_codec()`.
inline constexpr const char* kImageCodecSymbol = "mocapnav_image_codec";
// The codec, loaded on first use (throws core::InputError when the plugin cannot be).
const ImageCodec& Codec();

}  // namespace mocapnav::render
