// The OpenImageIO plugin (libmocapnav_oiio.so): every use of OpenImageIO in mocapnav, behind
// render/image_codec.h. Loaded on first use, so a command that touches no image does not pay
// for OpenImageIO's 261 shared libraries.

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include "render/image_codec.h"

namespace mocapnav::render {
namespace {

OIIO::TypeDesc Type(PixelType t) {
    switch (t) {
        case PixelType::kUint8:
            return OIIO::TypeDesc::UINT8;
        case PixelType::kHalf:
            return OIIO::TypeDesc::HALF;
        case PixelType::kFloat:
            return OIIO::TypeDesc::FLOAT;
    }
    return OIIO::TypeDesc::UINT8;
}

std::string Write(const std::string& path, int width, int height, PixelType stored, PixelType given,
                  const void* pixels, const std::vector<ImageAttribute>& attributes) {
    OIIO::ImageSpec spec(width, height, 3, Type(stored));
    for (const ImageAttribute& a : attributes) {
        if (a.text.empty()) {
            spec.attribute(a.name, a.value);
        } else {
            spec.attribute(a.name, a.text);
        }
    }
    auto out = OIIO::ImageOutput::create(path);
    if (!out) return "cannot write this image format: " + OIIO::geterror();
    if (!out->open(path, spec) || !out->write_image(Type(given), pixels) || !out->close())
        return "cannot write: " + out->geterror();
    return "";
}

std::string Read(const std::string& path, PixelType want, ReadPixels& px, const char* int_attribute,
                 int* int_value) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return "cannot read the image: " + OIIO::geterror();
    const OIIO::ImageSpec& spec = in->spec();
    px.width = spec.width;
    px.height = spec.height;
    px.channels = spec.nchannels;
    if (int_attribute && int_value) *int_value = spec.get_int_attribute(int_attribute, 0);
    if (spec.nchannels < 3) return "";
    const size_t n = static_cast<size_t>(px.width) * static_cast<size_t>(px.height) * 3;
    void* data = nullptr;
    if (want == PixelType::kFloat) {
        px.floats.resize(n);
        data = px.floats.data();
    } else {
        px.bytes.resize(n);
        data = px.bytes.data();
    }
    if (!in->read_image(0, 0, 0, 3, Type(want), data))
        return "corrupt or truncated image: " + in->geterror();
    in->close();
    return "";
}

std::string DrawText(float* rgb, int width, int height, int x, int y, const std::string& text,
                     int size, const std::string& font, const float color[3], int shadow) {
    OIIO::ImageBuf buf(OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::FLOAT), rgb);
    const float c[3] = {color[0], color[1], color[2]};
    if (!OIIO::ImageBufAlgo::render_text(buf, x, y, text, size, font, c,
                                         OIIO::ImageBufAlgo::TextAlignX::Left,
                                         OIIO::ImageBufAlgo::TextAlignY::Top, shadow))
        return "cannot draw text: " + buf.geterror();
    return "";
}

const ImageCodec kCodec{Write, Read, DrawText};

}  // namespace
}  // namespace mocapnav::render

extern "C" __attribute__((visibility("default"))) const mocapnav::render::ImageCodec*
mocapnav_image_codec() {
    return &mocapnav::render::kCodec;
}
