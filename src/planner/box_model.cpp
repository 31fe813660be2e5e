#include "planner/box_model.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/error.h"

namespace mocapnav::planner {
namespace {

constexpr double kReferenceStature = 1.57;
constexpr BoxHeights kReferenceNeutral = {0.07, 0.47, 0.97, 1.20, 1.38};
// Footprint half extents (depth along the heading, width across) at the reference stature:
// the feet box covers a stride, the upper boxes the trunk, shoulders and head.
constexpr double kHalfDepth[kNumBoxes] = {0.30, 0.22, 0.17, 0.15, 0.12};
constexpr double kHalfWidth[kNumBoxes] = {0.17, 0.17, 0.20, 0.24, 0.11};
// How far each point may rise (jump clips: feet 0.28-0.48 m) and sink in a bend (clip 02_06).
constexpr double kRise[kNumBoxes] = {0.50, 0.45, 0.45, 0.45, 0.45};
constexpr double kSink[kNumBoxes] = {0.0, 0.10, 0.38, 0.56, 0.68};
constexpr double kCompressBelow[kNumBoxes - 1] = {0.07, 0.01, 0.01, 0.01};
constexpr double kCompressAbove[kNumBoxes - 1] = {0.10, 0.30, 0.18, 0.12};
// The crawl posture as a fraction of the walking point heights: the median heights of the
// crawling frames of ACCAD A11 (prone crawl on forearms and knees, `mocapnav clip heights
// --raw`) over those of the same subject's walk B03 (feet 0.13/0.13, knees 0.066/0.454,
// pelvis 0.230/0.945, spine 0.275/1.169, head 0.316/1.521 m). The feet stay on the floor.
constexpr double kCrawlFraction[kNumBoxes] = {1.0, 0.145, 0.243, 0.235, 0.208};

}  // namespace

BoxModelParams BoxModelParams::FromStature(double stature_m) {
    BoxHeights neutral;
    for (int i = 0; i < kNumBoxes; ++i)
        neutral[static_cast<size_t>(i)] =
            kReferenceNeutral[static_cast<size_t>(i)] * stature_m / kReferenceStature;
    return FromPointHeights(neutral, stature_m);
}

BoxModelParams BoxModelParams::FromPointHeights(const BoxHeights& neutral, double stature_m) {
    BoxModelParams p;
    p.stature_m = stature_m;
    const double s = stature_m / kReferenceStature;
    std::array<double, kNumBoxes + 1> bounds{};
    bounds[0] = 0;
    for (int i = 1; i < kNumBoxes; ++i)
        bounds[static_cast<size_t>(i)] =
            0.5 * (neutral[static_cast<size_t>(i - 1)] + neutral[static_cast<size_t>(i)]);
    bounds[kNumBoxes] = stature_m;
    for (int i = 0; i < kNumBoxes; ++i) {
        const auto k = static_cast<size_t>(i);
        BoxParams& b = p.boxes[k];
        b.neutral_m = neutral[k];
        b.below_m = neutral[k] - bounds[k];
        b.above_m = bounds[k + 1] - neutral[k];
        b.half_depth_m = kHalfDepth[k] * s;
        b.half_width_m = kHalfWidth[k] * s;
        b.highest_m = neutral[k] + kRise[k] * s;
        b.bend_lowest_m = neutral[k] - kSink[k] * s;
        b.crawl_m = neutral[k] * kCrawlFraction[k];
        b.lowest_m = std::min(b.bend_lowest_m, b.crawl_m);
    }
    for (int i = 0; i < kNumBoxes - 1; ++i) {
        const auto k = static_cast<size_t>(i);
        p.links[k].compress_from_below_m = kCompressBelow[k] * s;
        p.links[k].compress_from_above_m = kCompressAbove[k] * s;
        p.links[k].stretch_m = 0.03 * s;
    }
    p.Validate();
    return p;
}

BoxHeights BoxModelParams::Neutral() const {
    BoxHeights h;
    for (int i = 0; i < kNumBoxes; ++i)
        h[static_cast<size_t>(i)] = boxes[static_cast<size_t>(i)].neutral_m;
    return h;
}

BoxHeights BoxModelParams::CrawlPosture() const {
    BoxHeights h;
    for (int i = 0; i < kNumBoxes; ++i)
        h[static_cast<size_t>(i)] = boxes[static_cast<size_t>(i)].crawl_m;
    return h;
}

double BoxModelParams::MostCompression(int link) const {
    const LinkParams& l = links[static_cast<size_t>(link)];
    const BoxParams &a = boxes[static_cast<size_t>(link)],
                    &b = boxes[static_cast<size_t>(link + 1)];
    return std::max({l.compress_from_below_m, l.compress_from_above_m,
                     (b.neutral_m - a.neutral_m) - (b.crawl_m - a.crawl_m)});
}

void BoxModelParams::Validate() const {
    auto fail = [](const std::string& what) { throw core::InputError("box model: " + what); };
    if (!(stature_m > 0.5 && stature_m < 3.0))
        fail(fmt::format("stature_m {} is not between 0.5 and 3 m", stature_m));
    for (int i = 0; i < kNumBoxes; ++i) {
        const BoxParams& b = boxes[static_cast<size_t>(i)];
        if (b.below_m < 0 || b.above_m <= 0)
            fail(fmt::format("boxes[{}] has a negative extent", i));
        if (b.half_depth_m <= 0 || b.half_width_m <= 0)
            fail(fmt::format("boxes[{}] has an empty footprint", i));
        if (!(b.lowest_m <= b.neutral_m && b.neutral_m <= b.highest_m)) {
            fail(fmt::format("boxes[{}].neutral_m {} is outside [lowest_m {}, highest_m {}]", i,
                             b.neutral_m, b.lowest_m, b.highest_m));
        }
        if (!(b.lowest_m <= b.bend_lowest_m && b.bend_lowest_m <= b.neutral_m))
            fail(fmt::format("boxes[{}].bend_lowest_m {} is outside [lowest_m {}, neutral_m {}]", i,
                             b.bend_lowest_m, b.lowest_m, b.neutral_m));
        if (!(b.lowest_m <= b.crawl_m && b.crawl_m <= b.neutral_m))
            fail(fmt::format("boxes[{}].crawl_m {} is outside [lowest_m {}, neutral_m {}]", i,
                             b.crawl_m, b.lowest_m, b.neutral_m));
        if (i > 0 && b.neutral_m <= boxes[static_cast<size_t>(i - 1)].neutral_m) {
            fail(fmt::format("boxes[{}] is not above boxes[{}]", i, i - 1));
        }
    }
    for (int i = 0; i < kNumBoxes - 1; ++i) {
        const LinkParams& l = links[static_cast<size_t>(i)];
        if (l.compress_from_below_m < 0 || l.compress_from_above_m < 0 || l.stretch_m < 0) {
            fail(fmt::format("links[{}] has a negative limit", i));
        }
    }
    if (max_rise_mps <= 0 || max_sink_mps <= 0) fail("rise and sink rates must be positive");
}

std::string BoxModelParams::ToString() const {
    std::string s = fmt::format("BoxModelParams(stature {:.2f} m:", stature_m);
    for (const BoxParams& b : boxes) {
        s += fmt::format(
            " [{:.2f} in {:.2f}..{:.2f}, bend to {:.2f}, crawl {:.2f}, spans "
            "-{:.2f}/+{:.2f}]",
            b.neutral_m, b.lowest_m, b.highest_m, b.bend_lowest_m, b.crawl_m, b.below_m, b.above_m);
    }
    return s + ")";
}

}  // namespace mocapnav::planner
