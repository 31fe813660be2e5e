#include "planner/box_model_checker.h"

#include <algorithm>
#include <cmath>

#include "planner/chainmail.h"

namespace mocapnav::planner {

Footprint BoxModelChecker::BoxFootprint(int box, const Eigen::Vector2d& position,
                                        const Eigen::Vector2d& forward) const {
    const BoxParams& b = params_.boxes[static_cast<size_t>(box)];
    return {position, forward, b.half_depth_m, b.half_width_m};
}

void BoxModelChecker::Query(const Eigen::Vector2d& position, const Eigen::Vector2d& forward,
                            PoseIntervals& out) const {
    // One disc around the whole body picks the obstacles worth testing box by box.
    double radius = 0;
    for (const BoxParams& b : params_.boxes)
        radius = std::max(radius, std::hypot(b.half_depth_m, b.half_width_m));
    thread_local CollisionWorld::Candidates near;
    world_.Near(position, radius, near);
    out.inside_floor = true;
    for (int i = 0; i < kNumBoxes; ++i) {
        auto& v = out.boxes[static_cast<size_t>(i)];
        v.clear();
        const Footprint f = BoxFootprint(i, position, forward);
        out.inside_floor = out.inside_floor && world_.InsideFloor(f);
        if (!near.boxes.empty() || !near.meshes.empty()) world_.Intervals(f, near, v);
    }
}

bool BoxModelChecker::IsFree(const PoseIntervals& q, const BoxHeights& h) const {
    if (!q.inside_floor) return false;
    for (int i = 0; i < kNumBoxes; ++i) {
        const BoxParams& b = params_.boxes[static_cast<size_t>(i)];
        if (Overlaps(q.boxes[static_cast<size_t>(i)], h[static_cast<size_t>(i)], b.below_m,
                     b.above_m))
            return false;
    }
    return true;
}

bool BoxModelChecker::IsFree(const Eigen::Vector2d& position, const Eigen::Vector2d& forward,
                             const BoxHeights& h) const {
    thread_local PoseIntervals q;
    Query(position, forward, q);
    return IsFree(q, h);
}

RepairResult BoxModelChecker::RepairOneWay(const PoseIntervals& q, bool up) const {
    RepairResult r;
    r.heights = params_.Neutral();
    // Each round frees the lowest (up) or highest (down) colliding box; its move propagates
    // through the chain and may make other boxes collide, so repeat, at most once per box
    // and interval.
    for (int round = 0; round < 4 * kNumBoxes; ++round) {
        int culprit = -1;
        for (int k = 0; k < kNumBoxes; ++k) {
            const int i = up ? k : kNumBoxes - 1 - k;
            const BoxParams& b = params_.boxes[static_cast<size_t>(i)];
            if (Overlaps(q.boxes[static_cast<size_t>(i)], r.heights[static_cast<size_t>(i)],
                         b.below_m, b.above_m)) {
                culprit = i;
                break;
            }
        }
        if (culprit < 0) {
            r.freed = true;
            return r;
        }
        const BoxParams& b = params_.boxes[static_cast<size_t>(culprit)];
        const auto& iv = q.boxes[static_cast<size_t>(culprit)];
        const double h = r.heights[static_cast<size_t>(culprit)];
        const double target = up ? FreeHeightAbove(iv, h, b.below_m, b.above_m)
                                 : FreeHeightBelow(iv, h, b.below_m, b.above_m);
        const ChainmailMove m = DisplaceBox(params_, r.heights, culprit, target - h);
        if (!m.ok) {
            r.why = up ? "cannot rise high enough (joint limits)"
                       : "cannot sink low enough (joint limits)";
            return r;
        }
        r.heights = m.heights;
    }
    r.why = "no free configuration found";
    return r;
}

RepairResult BoxModelChecker::Repair(const PoseIntervals& q, RepairMode mode) const {
    RepairResult r;
    r.heights = params_.Neutral();
    if (!q.inside_floor) {
        r.why = "outside the floor";
        return r;
    }
    if (IsFree(q, r.heights)) {
        r.freed = true;
        return r;
    }
    if (mode == RepairMode::kNone) {
        r.why = "collides (no Chainmail repair)";
        return r;
    }
    const RepairResult up = RepairOneWay(q, true);
    RepairResult down = RepairOneWay(q, false);
    if (!down.freed) {
        // Too low to bend under: lie down into the crawl posture when that fits.
        const BoxHeights crawl = params_.CrawlPosture();
        if (IsFree(q, crawl)) {
            down.freed = true;
            down.heights = crawl;
        } else {
            down.why += "; too low to crawl under";
        }
    }
    auto moved = [&](const RepairResult& x) {
        double s = 0;
        for (int i = 0; i < kNumBoxes; ++i)
            s += std::abs(x.heights[static_cast<size_t>(i)] -
                          params_.boxes[static_cast<size_t>(i)].neutral_m);
        return s;
    };
    if (up.freed && (!down.freed || moved(up) <= moved(down))) {
        r = up;
    } else if (down.freed) {
        r = down;
    } else {
        r.why = up.why + "; " + down.why;
        return r;
    }
    r.moved = true;
    return r;
}

RepairResult BoxModelChecker::Repair(const Eigen::Vector2d& position,
                                     const Eigen::Vector2d& forward, RepairMode mode) const {
    thread_local PoseIntervals q;
    Query(position, forward, q);
    return Repair(q, mode);
}

}  // namespace mocapnav::planner
