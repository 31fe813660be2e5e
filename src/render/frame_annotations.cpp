#include "render/frame_annotations.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include <fmt/format.h>

#include "core/error.h"
#include "core/palette.h"

namespace mocapnav::render {
namespace {

void FillRect(Image& image, int x0, int y0, int x1, int y1, const std::array<float, 3>& c,
              float alpha = 1) {
    x0 = std::clamp(x0, 0, image.width);
    x1 = std::clamp(x1, 0, image.width);
    y0 = std::clamp(y0, 0, image.height);
    y1 = std::clamp(y1, 0, image.height);
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            float* p = image.Pixel(x, y);
            for (int k = 0; k < 3; ++k)
                p[k] = (1 - alpha) * p[k] + alpha * c[static_cast<size_t>(k)];
        }
    }
}

void Caption(Image& image, int x, int y, const std::string& text, int size,
             const std::array<float, 3>& color) {
    // A drop shadow keeps the caption readable over the bright floor and the sky.
    DrawText(image, x, y, text, size, CaptionFont(), color, std::max(1, size / 12));
}

}  // namespace

FrameAnnotations ParseAnnotations(const std::vector<std::string>& items, const std::string& title,
                                  const std::string& where) {
    FrameAnnotations a;
    a.title = title;
    for (const std::string& item : items) {
        if (item == "timeline") {
            a.timeline = true;
        } else if (item == "name") {
            a.name = true;
        } else if (item == "label") {
            a.label = true;
        } else if (item == "all") {
            a.timeline = a.name = a.label = true;
        } else if (item != "none") {
            throw core::InputError(
                fmt::format("{} {}: expected timeline, name, label, all or none", where, item));
        }
    }
    return a;
}

std::string CaptionFont() {
    if (const char* env = std::getenv("MOCAPNAV_FONT"); env && *env) {
        if (!std::filesystem::exists(env))
            throw core::InputError({env}, "MOCAPNAV_FONT: no such font file");
        return env;
    }
    for (const char* f : {"/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf",
                          "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"})
        if (std::filesystem::exists(f)) return f;
    throw core::InputError(
        "the video's captions need a TrueType font: install fonts-dejavu-core (ci/install-deps "
        "does) or set MOCAPNAV_FONT to a .ttf file");
}

void TagFrame(Image& image, const Camera& camera, const std::vector<NameTag>& tags) {
    const int size = std::max(9, image.height / 32);
    for (const NameTag& t : tags) {
        Eigen::Vector2f at;
        if (!camera.Project(t.at, at) || at.x() < 0 || at.x() > 1 || at.y() < 0 || at.y() > 1)
            continue;
        // About half a caption's width to the left: 0.55 of its size a character.
        const int x = static_cast<int>(at.x() * static_cast<float>(image.width)) -
                      static_cast<int>(0.28 * size * static_cast<double>(t.text.size()));
        const int y = static_cast<int>(at.y() * static_cast<float>(image.height)) - size;
        Caption(image, x, y, t.text, size, t.color);
    }
}

void AnnotateFrame(Image& image, const FrameAnnotations& a, int frame,
                   const std::vector<std::string>& frame_labels) {
    const int w = image.width, h = image.height;
    const int n = static_cast<int>(frame_labels.size());
    const int text = std::max(10, h / 24);
    const int margin = std::max(4, h / 60);
    if (a.timeline && n > 0) {
        const int bar = std::max(4, h / 45), y1 = h - margin, y0 = y1 - bar;
        const int x0 = margin, x1 = w - margin;
        auto x_of = [&](int f) { return x0 + (x1 - x0) * f / n; };
        FillRect(image, x0 - 1, y0 - 1, x1 + 1, y1 + 1, {0.02f, 0.02f, 0.02f}, 0.6f);
        for (int f = 0; f < n;) {
            int g = f;
            while (g < n &&
                   frame_labels[static_cast<size_t>(g)] == frame_labels[static_cast<size_t>(f)])
                ++g;
            FillRect(image, x_of(f), y0, x_of(g), y1,
                     core::LabelColorLinear(frame_labels[static_cast<size_t>(f)]));
            f = g;
        }
        const int mx = x_of(std::clamp(frame, 0, n - 1));
        FillRect(image, mx - 1, y0 - bar / 2, mx + 2, y1 + bar / 2, {1, 1, 1});
    }
    int y = margin;
    if (a.name && !a.title.empty()) {
        Caption(image, margin, y, a.title, text, {0.95f, 0.95f, 0.95f});
        y += text + margin / 2;
    }
    if (a.label && frame >= 0 && frame < n) {
        const std::string& label = frame_labels[static_cast<size_t>(frame)];
        const int chip = text;
        FillRect(image, margin, y + chip / 6, margin + chip * 2 / 3, y + chip * 5 / 6,
                 core::LabelColorLinear(label));
        Caption(image, margin + chip, y, label, text, {0.95f, 0.95f, 0.95f});
    }
}

}  // namespace mocapnav::render
