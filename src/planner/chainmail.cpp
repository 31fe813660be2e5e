#include "planner/chainmail.h"

namespace mocapnav::planner {

bool PropagateChainmail(const BoxModelParams& p, int box, BoxHeights& h) {
    const auto neutral_gap = [&](int i) {  // gap between point i + 1 and point i at rest
        return p.boxes[static_cast<size_t>(i + 1)].neutral_m -
               p.boxes[static_cast<size_t>(i)].neutral_m;
    };
    // Upwards: each box responds to the one below it (a push from below uses the stiff limit).
    for (int j = box + 1; j < kNumBoxes; ++j) {
        const LinkParams& l = p.links[static_cast<size_t>(j - 1)];
        const double gap = h[static_cast<size_t>(j)] - h[static_cast<size_t>(j - 1)];
        const double lo = neutral_gap(j - 1) - l.compress_from_below_m,
                     hi = neutral_gap(j - 1) + l.stretch_m;
        if (gap < lo) {
            h[static_cast<size_t>(j)] = h[static_cast<size_t>(j - 1)] + lo;
        } else if (gap > hi) {
            h[static_cast<size_t>(j)] = h[static_cast<size_t>(j - 1)] + hi;
        } else {
            break;  // the link absorbed the move: propagation stops here
        }
    }
    // Downwards: each box responds to the one above it (a push from above uses the soft limit).
    for (int j = box - 1; j >= 0; --j) {
        const LinkParams& l = p.links[static_cast<size_t>(j)];
        const double gap = h[static_cast<size_t>(j + 1)] - h[static_cast<size_t>(j)];
        const double lo = neutral_gap(j) - l.compress_from_above_m,
                     hi = neutral_gap(j) + l.stretch_m;
        if (gap < lo) {
            h[static_cast<size_t>(j)] = h[static_cast<size_t>(j + 1)] - lo;
        } else if (gap > hi) {
            h[static_cast<size_t>(j)] = h[static_cast<size_t>(j + 1)] - hi;
        } else {
            break;
        }
    }
    constexpr double kSlack = 1e-9;
    for (int j = 0; j < kNumBoxes; ++j) {
        const BoxParams& b = p.boxes[static_cast<size_t>(j)];
        if (h[static_cast<size_t>(j)] < b.bend_lowest_m - kSlack ||
            h[static_cast<size_t>(j)] > b.highest_m + kSlack) {
            return false;
        }
    }
    return true;
}

ChainmailMove DisplaceBox(const BoxModelParams& params, const BoxHeights& heights, int box,
                          double displacement_m) {
    ChainmailMove m;
    m.heights = heights;
    m.heights[static_cast<size_t>(box)] += displacement_m;
    m.ok = PropagateChainmail(params, box, m.heights);
    return m;
}

}  // namespace mocapnav::planner
