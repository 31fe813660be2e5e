#pragma once
// The crawl's supports kept on the floor after the clip is placed on the path: the knees and the
// wrists each stay where they rest while they are down (the placement bends the clip's straight
// crawl onto the path, which slides them). A knee is turned onto its spot by the hip, the shin
// then turned back to where the ankle was; a wrist is put on its spot by two-bone IK on the arm,
// and onto the floor where the performer's arm, longer on the character, reached under it.
// Neither goes under the floor: where a resting knee would (this character's thighs are longer
// for the height of the performer's hips), the hips are raised, the hands and feet staying put.
// Nor do the fingers (the hand turned up about the wrist, held so through a rest) or the elbow
// (the arm swung about the line from the shoulder to the wrist). A resting elbow is held too;
// between rests a hand steps over the floor from one spot to the next (arm_planting.h). Run
// after the boundary smoothing: it eases its own corrections in and out.

#include <array>

#include <vector>

#include "synthesis/frames/synth_frame.h"

namespace mocapnav::synthesis {

// A limb that rests on the floor: {hip, knee, ankle} resting on the knee, or {shoulder, elbow,
// wrist} resting on the wrist. Its last joint keeps its world orientation.
struct SupportChain {
    std::array<int, 3> joints{};
    bool arm = false;
    int support() const { return arm ? joints[2] : joints[1]; }
};

// The rig's knee chains and arm chains (the arms found as the upper body's limbs of arm radius).
std::vector<SupportChain> CrawlSupportChains(const CharacterRig& rig);

// Plants the supports over frames [first, last] where the pelvis is below `crawl_pelvis_m`
// (crawling, not crouching): a support is down while its capsule's surface is within 3 cm of
// its resting height (and, a knee, moving under 0.5 m/s), and stays at the mean of where it was
// over that time; a knee sweeping faster keeps up to 2.5 cm above the floor. Corrections carry
// across its lifts between two rests (up to 1 s) and fade out over 0.2 s otherwise.
void PlantCrawlSupports(const CharacterRig& rig, std::vector<SynthFrame>& frames, int first,
                        int last, double fps, double crawl_pelvis_m = kCrawlingPelvisM);

}  // namespace mocapnav::synthesis
