#pragma once
// Chainmail (Gibson 1997) on the five-box chain (paper Sec. 4.2, Eq. 2): a displacement
// imposed on one box is absorbed by its links while they stay within their limits; past a
// limit the neighbour moves too, and so on along the chain. Small moves stay local, large
// ones move the whole chain.

#include <string>

#include "planner/box_model.h"

namespace mocapnav::planner {

// Moves box `box` to height `h[box]` (already set by the caller) and propagates to its
// neighbours; returns false when a box would leave its joint limits (h is then undefined).
bool PropagateChainmail(const BoxModelParams& params, int box, BoxHeights& h);

// Imposes a displacement on one box, starting from `heights`, and propagates (Eq. 2).
struct ChainmailMove {
    bool ok = false;
    BoxHeights heights{};
};
ChainmailMove DisplaceBox(const BoxModelParams& params, const BoxHeights& heights, int box,
                          double displacement_m);

}  // namespace mocapnav::planner
