#pragma once
// The reduced model for planning (paper Sec. 4.2, Fig. 2c and 3): five boxes stacked
// vertically, one per observed point of the analysis model (feet, knees, pelvis, spine,
// head), joined by limited vertical translation joints. A box's height is the height of its
// observed point, so planned heights compare directly with the mocap height vectors.

#include <array>
#include <string>

namespace mocapnav::planner {

inline constexpr int kNumBoxes = 5;
// The five boxes, lowest first, by the observed point each carries. A jump lifts kFeet off the
// floor; a bend or a crawl lowers kHead.
enum Box : int { kFeet = 0, kKnees = 1, kPelvis = 2, kSpine = 3, kHead = 4 };
// Observed-point heights h1..h5 in metres, lowest box first.
using BoxHeights = std::array<double, kNumBoxes>;

struct BoxParams {
    double neutral_m = 0;  // point height while standing or walking (default joint value)
    double below_m = 0;    // the box spans [h - below, h + above]
    double above_m = 0;
    double half_depth_m = 0.15;  // footprint half extents along and across the heading
    double half_width_m = 0.15;
    double lowest_m = 0;       // joint limits of the point height: crawl (the lowest of all) ...
    double highest_m = 0;      // ... and jump
    double bend_lowest_m = 0;  // how low Chainmail may push the point (a bend)
    double crawl_m = 0;        // the point's height in the crawl posture
};

// The link between box i and box i + 1 (Eq. 2): how far the gap between their points may
// shrink before a push moves the neighbour. Chainmail links here are stiffer when the push
// comes from below (a jump lifts the whole body: the shared jump clips raise every point to
// within 0.03-0.11 m of the feet) than from above (a bend folds the body: in 02_06 the head
// drops 0.63 m, the spine 0.53, the pelvis 0.36, the knees 0.08, the feet 0).
struct LinkParams {
    double compress_from_below_m = 0.05;
    double compress_from_above_m = 0.15;
    double stretch_m = 0.03;  // how far the gap may grow
};

struct BoxModelParams {
    std::array<BoxParams, kNumBoxes> boxes;
    std::array<LinkParams, kNumBoxes - 1> links;
    double stature_m = 1.57;
    // How fast the boxes may rise and sink (m/s): the heights along a path are limited to these.
    double max_rise_mps = 1.5;
    double max_sink_mps = 1.2;

    // Proportions measured on the CMU clips (subject 02: walking point heights 0.07, 0.47,
    // 0.97, 1.20 and 1.38 m for a 1.57 m head top; jump and bend ranges as above), scaled to
    // the stature.
    static BoxModelParams FromStature(double stature_m);
    // Boxes that tile [0, stature] around the given neutral point heights, with the measured
    // limits scaled to the stature.
    static BoxModelParams FromPointHeights(const BoxHeights& neutral, double stature_m);

    BoxHeights Neutral() const;
    // The heights of the crawl posture, measured on the crawl clips: where even the deepest
    // bend cannot pass, the model lies down into it (see BoxModelChecker::Repair).
    BoxHeights CrawlPosture() const;
    // How far link `link`'s gap may shrink in any behaviour: the Chainmail limits, or the
    // crawl posture's, which folds the chain further than any push does.
    double MostCompression(int link) const;
    double Bottom(int box, double h) const { return h - boxes[static_cast<size_t>(box)].below_m; }
    double Top(int box, double h) const { return h + boxes[static_cast<size_t>(box)].above_m; }
    // Throws core::InputError naming the first bad field.
    void Validate() const;
    std::string ToString() const;
};

}  // namespace mocapnav::planner
