// The demo video's overlays: the behaviour timeline along the bottom, the name and the current
// label at the top left, nothing elsewhere.

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/palette.h"
#include "render/frame_annotations.h"

namespace mocapnav::render {
namespace {

Image Grey(int w, int h) {
    Image img(w, h);
    std::fill(img.rgb.begin(), img.rgb.end(), 0.3f);
    return img;
}

std::vector<std::string> WalkJumpWalk() {
    std::vector<std::string> labels(30, "walk");
    for (int f = 10; f < 20; ++f) labels[static_cast<size_t>(f)] = "jump";
    return labels;
}

bool Near(const float* p, const std::array<float, 3>& c) {
    return std::abs(p[0] - c[0]) < 1e-4f && std::abs(p[1] - c[1]) < 1e-4f &&
           std::abs(p[2] - c[2]) < 1e-4f;
}

TEST(FrameAnnotations, ParsesTheListAndNamesAnUnknownItem) {
    const FrameAnnotations all = ParseAnnotations({"all"}, "x", "--overlay");
    EXPECT_TRUE(all.timeline && all.name && all.label);
    const FrameAnnotations some = ParseAnnotations({"timeline", "label"}, "x", "--overlay");
    EXPECT_TRUE(some.timeline && some.label && !some.name);
    EXPECT_FALSE(ParseAnnotations({"none"}, "x", "--overlay").Any());
    try {
        ParseAnnotations({"timeline", "clock"}, "x", "--overlay");
        FAIL() << "no error";
    } catch (const core::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("--overlay clock"), std::string::npos) << e.what();
    }
}

TEST(FrameAnnotations, TimelineShowsTheSegmentsAndTheCurrentFrame) {
    Image img = Grey(300, 180);
    FrameAnnotations a;
    a.timeline = true;
    AnnotateFrame(img, a, 25, WalkJumpWalk());
    // The bar's middle row: walk, then jump over frames 10-19, then walk; a white marker at 25.
    int bar_y = -1;
    for (int y = img.height - 1; y > img.height / 2 && bar_y < 0; --y)
        if (Near(img.Pixel(img.width / 2, y), core::LabelColorLinear("jump"))) bar_y = y;
    ASSERT_GE(bar_y, 0) << "no jump colour at the bottom";
    const int x0 = 4, x1 = img.width - 4;  // margins at this size
    auto x_of = [&](int f) { return x0 + (x1 - x0) * f / 30; };
    EXPECT_TRUE(Near(img.Pixel(x_of(5), bar_y), core::LabelColorLinear("walk")));
    EXPECT_TRUE(Near(img.Pixel(x_of(15), bar_y), core::LabelColorLinear("jump")));
    EXPECT_TRUE(Near(img.Pixel(x_of(25), bar_y), {1, 1, 1}));  // the marker
    EXPECT_TRUE(Near(img.Pixel(x_of(22), bar_y), core::LabelColorLinear("walk")));
    // Above the bar the frame is untouched.
    for (int y = 0; y < bar_y - 10; ++y)
        for (int x = 0; x < img.width; x += 7) ASSERT_FLOAT_EQ(img.Pixel(x, y)[0], 0.3f);
}

TEST(FrameAnnotations, CaptionsStayInTheTopLeftCorner) {
    Image img = Grey(320, 180);
    FrameAnnotations a;
    a.name = a.label = true;
    a.title = "walk-jump-walk";
    AnnotateFrame(img, a, 15, WalkJumpWalk());
    int changed_top_left = 0, changed_elsewhere = 0;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            const bool changed = img.Pixel(x, y)[0] != 0.3f;
            (x < img.width / 2 && y < img.height / 3 ? changed_top_left : changed_elsewhere) +=
                changed;
        }
    }
    EXPECT_GT(changed_top_left, 200);  // two lines of text and the label's chip
    EXPECT_EQ(changed_elsewhere, 0);
    // The chip has the label's colour.
    bool chip = false;
    for (int y = 0; y < img.height / 3 && !chip; ++y)
        for (int x = 0; x < 30 && !chip; ++x)
            chip = Near(img.Pixel(x, y), core::LabelColorLinear("jump"));
    EXPECT_TRUE(chip);
}

TEST(FrameAnnotations, NothingAskedLeavesTheFrameAlone) {
    Image img = Grey(64, 36);
    const Image before = img;
    AnnotateFrame(img, FrameAnnotations{}, 3, WalkJumpWalk());
    EXPECT_EQ(img.rgb, before.rgb);
}

}  // namespace
}  // namespace mocapnav::render
