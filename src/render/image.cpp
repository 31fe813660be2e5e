#include "render/image.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/error.h"

namespace mocapnav::render {
namespace {

std::string Lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

void WriteWithOiio(const std::filesystem::path& path, const OIIO::ImageSpec& spec,
                   OIIO::TypeDesc format, const void* pixels) {
    std::filesystem::create_directories(path.parent_path().empty() ? "." : path.parent_path());
    core::TempFile temp(path);
    auto out = OIIO::ImageOutput::create(temp.path().string());
    if (!out) {
        throw core::InputError({path.string()},
                               fmt::format("cannot write this image format: {}", OIIO::geterror()));
    }
    if (!out->open(temp.path().string(), spec) || !out->write_image(format, pixels) ||
        !out->close()) {
        throw core::InputError({path.string()}, fmt::format("cannot write: {}", out->geterror()));
    }
    temp.Commit();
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
    OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
    // zlib level 1 and no row filter: rendered frames are noisy, so PNG's adaptive filters
    // cost time and even make files larger (960x540 frame: 11.8 ms and 257 KB, against
    // 23 ms / 336 KB with adaptive filters and 88 ms / 274 KB at the default level 6).
    spec.attribute("png:compressionLevel", 1);
    spec.attribute("png:filter", 8);  // PNG_FILTER_NONE
    spec.attribute("oiio:ColorSpace", "sRGB");
    WriteWithOiio(path, spec, OIIO::TypeDesc::UINT8, srgb8.data());
}

void WriteImage(const std::filesystem::path& path, const Image& image) {
    const std::string ext = Lower(path.extension().string());
    if (ext == ".exr") {
        OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::HALF);
        spec.attribute("compression", "zip");
        spec.attribute("oiio:ColorSpace", "Linear");
        WriteWithOiio(path, spec, OIIO::TypeDesc::FLOAT, image.rgb.data());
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
    OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", "sRGB");
    const auto pixels = ToSrgb8(image);
    WriteWithOiio(path, spec, OIIO::TypeDesc::UINT8, pixels.data());
}

void WriteStandardError(const std::filesystem::path& path, const Image& standard_error,
                        int samples) {
    OIIO::ImageSpec spec(standard_error.width, standard_error.height, 3, OIIO::TypeDesc::HALF);
    spec.attribute("compression", "zip");
    spec.attribute("mocapnav:samples", samples);
    WriteWithOiio(path, spec, OIIO::TypeDesc::FLOAT, standard_error.rgb.data());
}

std::vector<std::uint8_t> ReadImage8(const std::filesystem::path& path, int& width, int& height) {
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) {
        throw core::InputError({path.string()},
                               fmt::format("cannot read the image: {}", OIIO::geterror()));
    }
    const OIIO::ImageSpec& spec = in->spec();
    width = spec.width;
    height = spec.height;
    if (spec.nchannels < 3) throw core::InputError({path.string()}, "not an RGB image");
    std::vector<std::uint8_t> pixels(static_cast<size_t>(width) * static_cast<size_t>(height) * 3);
    if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, pixels.data())) {
        throw core::InputError({path.string()}, fmt::format("cannot read: {}", in->geterror()));
    }
    in->close();
    return pixels;
}

ImageComparison CompareImages(const std::filesystem::path& a, const std::filesystem::path& b,
                              float fail_threshold) {
    OIIO::ImageBuf A(a.string()), B(b.string());
    if (!A.read() || !B.read()) {
        throw core::InputError(
            {(!A.initialized() ? a : b).string()},
            fmt::format("cannot read the image: {}{}", A.geterror(), B.geterror()));
    }
    ImageComparison c;
    c.same_size = A.spec().width == B.spec().width && A.spec().height == B.spec().height;
    if (!c.same_size) return c;
    const OIIO::ImageBufAlgo::CompareResults r =
        OIIO::ImageBufAlgo::compare(A, B, fail_threshold, fail_threshold);
    c.mean_error = r.meanerror;
    c.max_error = r.maxerror;
    c.failing_pixels = static_cast<long>(r.nfail);
    c.failing_fraction =
        static_cast<double>(r.nfail) / (static_cast<double>(A.spec().width) * A.spec().height);
    return c;
}

}  // namespace mocapnav::render
