#pragma once
// Crawl cycles (beyond the paper): a crawl clip cut into cycles as the locomotion's gait cycles
// are (gait_cycles.h), so the crawl is blended for speed and turning by the same
// LocomotionBlender. A crawl has no heel strikes to cut at: its period is where the clip's
// poses best repeat, and every cycle starts and ends at the frames that best match one
// reference frame, in the clip and in its mirror image, so that all cycles are phase-aligned
// and blend left with left. (Registering them to each other by dynamic time warping moved
// no phase by more than 2% of a cycle in the ACCAD crawl: they keep time already.)

#include <memory>
#include <vector>

#include "synthesis/locomotion/gait_cycles.h"

namespace mocapnav::synthesis {

struct CrawlCycles {
    std::vector<GaitCycle> cycles;  // the clip's, then its mirror image's
    // The clip's frames where its first kept cycle starts and its last ends (both match the
    // reference frame); no cycles when first == last.
    int first = 0, last = 0;
    double period_s = 0;  // the lag at which the clip's poses best repeat
    // The cycles' blender; null with fewer than three cycles, nothing to blend between (the
    // SFU crawl on hands and knees has one that loops well).
    std::shared_ptr<const LocomotionBlender> blender;
    // The speed (m/s) the blend crawls at going straight: the middle of the speeds it blends
    // to unclamped.
    double straight_speed_mps = 0;
};

// The cycles of `motion`'s frames [from, to] and of its `mirrored` image's same frames: the
// reference frame is the one within a period of `from` where they loop best; a cycle is
// 0.8-1.2 periods long (periods of 0.6-3.5 s), and one that loops more than twice as badly
// as the clip's best is left out.
CrawlCycles ExtractCrawlCycles(const CharacterRig& rig, const SourceMotion& motion,
                               const SourceMotion& mirrored, int from, int to);

}  // namespace mocapnav::synthesis
