#pragma once
// The crawl (beyond the paper): under an obstacle too low to bend under, the character goes
// walk -> crouch -> lie -> crawl -> lie -> crouch -> walk, each step a stretch of a real clip
// (by default the ACCAD chain: walk to crouch, crouch to lie, the prone crawl on forearms and
// knees, lie to crouch, crouch to walk) played along the path; on hands and knees (the SFU
// crawl, with the extra clips) it goes walk -> crouch -> all fours -> crouch -> walk, the
// steps onto all fours and back bridged (crawl_bridge.h). Between the crawl clip's first and
// last frames of crawling, its cycles (and its mirror image's) are blended for the path's
// speed and turning as the locomotion's are (crawl_cycles.h), as many cycles as the crawl's
// length needs (crawl_length.h), and the chain is placed so that no part of the body above
// the clearance is ever under the obstacle.

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "synthesis/crawl/crawl_cycles.h"
#include "synthesis/frames/path_frame.h"
#include "synthesis/frames/synth_frame.h"

namespace mocapnav::synthesis {

// The clips of the crawl chain, by name.
struct CrawlChainClips {
    std::string walk_to_crouch = "accad_female1_b24_walk_to_crouch";
    std::string crouch_to_lie = "accad_female1_a08_crouch_to_lie";
    std::string crawl = "accad_female1_a11_crawl_forward";
    std::string lie_to_crouch = "accad_female1_a10_lie_to_crouch";
    std::string crouch_to_walk = "accad_female1_b25_crouch_to_walk";
    // In chain order.
    std::array<std::string, 5> Names() const {
        return {walk_to_crouch, crouch_to_lie, crawl, lie_to_crouch, crouch_to_walk};
    }
    // Whether the chain lies down before crawling and after (the prone crawl does; a crawl on
    // hands and knees goes from the crouch onto all fours and back, with no lying steps).
    bool lies() const { return !crouch_to_lie.empty(); }
    // The SFU crawl on hands and knees (research use only: the extra clips), between the ACCAD
    // walk into the crouch and out of it.
    static CrawlChainClips HandsAndKnees() {
        CrawlChainClips c;
        c.crouch_to_lie = c.lie_to_crouch = "";
        c.crawl = "sfu_Crawling001";
        return c;
    }
};

// Frames [first, last] of a clip on the character.
struct ClipStretch {
    const SourceMotion* motion = nullptr;
    int first = 0, last = 0;
};

// The chain's stretches, cut where the clips' pelvis heights say the crouch, the lying and the
// crawl begin and end.
struct CrawlSources {
    ClipStretch walk_to_crouch, crouch_to_lie, crawl, lie_to_crouch, crouch_to_walk;
    int crawl_from = 0, crawl_to = 0;  // the crawl clip's crawling frames (pelvis off the floor)
    // The crawl's cycles, from 0.5 s after crawl_from (the ends of a chain with no lying
    // steps: from crawl_from) to as late as a whole cycle ends before crawl_to.
    CrawlCycles cycles;
    // Without cycles to blend, the pose distances (rad) between the crawl frames a loop's cut
    // may join, match_count x match_count: frame MatchFrame(i) against MatchFrame(j).
    int match_from = 0, match_count = 0;
    std::vector<double> match;
    int MatchFrame(size_t i) const { return match_from + 2 * static_cast<int>(i); }
    bool lies = true;  // the chain has its lying steps (CrawlChainClips::lies)
    bool complete() const;
    std::string missing;  // what is missing when not complete
    // The highest the crawl stretch reaches (m): the head's top, or any joint.
    double crawl_top_m = 0;
};
// `motions[i]` is the clip of the i-th chain step or null when it is not in the data; a chain
// that does not `lie` has no clips for its lying steps (1 and 3): its crawl begins and ends
// at the frames, 0.5-1.5 s inside the clip's longest run on all fours, with the knees and
// hands lowest, bridged from the crouch and back (crawl_bridge.h).
CrawlSources MakeCrawlSources(const CharacterRig& rig,
                              const std::array<const SourceMotion*, 5>& motions, bool lie = true);

struct CrawlRequest {
    double under_from_m = 0, under_to_m = 0;  // arc length where the planner lay down
    double clearance_m = 0;  // above the floor: nothing higher may be under the obstacle
};

// The crawl clip's sideways sway about its own smoothed track, per clip frame (file units,
// across `yaw`), and how much of it replaces the stretch's own sideways drift: all of it
// from 1 s inside the crawl, none at its lying ends (`in`, `out`).
struct CrawlSway {
    std::vector<double> offset;
    int in = 0, out = 0, ramp = 1;
    double Weight(double c) const;
};

// A stretch placed on the path: its root starts at arc length `s_m`, its travel along `yaw`
// in the clip's frame maps onto the path's heading.
struct PlacedStretch {
    ClipStretch stretch;
    double yaw = 0;
    double s_m = 0;
    double length_m = 0;  // how far its root travels along `yaw`
    double rate = 1;      // played this many times faster than captured
    // A crawl stretch: its root keeps to the path but for its sway (a performer drifts
    // sideways within a stretch).
    std::shared_ptr<const CrawlSway> sway;
    // A bridge, where no clip has the step (from the crouch onto all fours and back;
    // crawl_bridge.h): not played, the pose goes from `stretch`'s one frame to `bridge_to`'s
    // (mapped along `bridge_yaw`) over `bridge_s` seconds while the root travels `length_m`.
    ClipStretch bridge_to;
    double bridge_yaw = 0, bridge_s = 0;
    bool arms_first = true;
    bool bridge() const { return bridge_to.motion != nullptr; }
    // The crawl's cycles blended (crawl_cycles.h): not played either, `cycles`' blend at
    // `speed_mps` and the path's turning over `length_m` (whole cycles of the straight blend);
    // `stretch` is the clip's frames they were cut from, for where the body reaches.
    std::shared_ptr<const LocomotionBlender> cycles;
    double speed_mps = 0;
    bool blended() const { return cycles != nullptr; }
};

struct CrawlPlan {
    std::vector<PlacedStretch> stretches;
    double s_from = 0, s_to = 0;
    double crawl_m = 0;  // arc length covered crawling
    std::vector<std::string> notes;
};

CrawlPlan PlanCrawl(const CharacterRig& rig, const CrawlSources& sources, const CrawlRequest& req);
// Makes the plan start at `s_m` or later: the walk into the crouch starts later in its clip
// (its first steps are walking, which the piece before already does); only what that cannot
// absorb moves the whole chain on, with a note.
void StartNoEarlierThan(const CharacterRig& rig, double s_m, CrawlPlan& plan);
// The smallest arc length any part of the body reaches while the chain goes down (its first
// two stretches): lying prone, the legs stretch out far behind the hips.
double RearmostReach(const CharacterRig& rig, const CrawlPlan& plan);
// The largest arc length any part of the body lower than `below_m` reaches while the chain
// gets up from the floor (the stretch before its walk out of the crouch): pushing up, the
// hands reach ahead of the hips. The walk out is the next piece's run-up, and its own.
double FrontmostReach(const CharacterRig& rig, const CrawlPlan& plan, double below_m);
// Makes the plan end at `s_m` or earlier, for a piece after it that needs the room: the walk
// out of the crouch ends earlier in its clip (the piece after walks or runs up on its own).
// False when even the stretch's rise, which stays, ends after `s_m`.
bool EndNoLaterThan(const CharacterRig& rig, double s_m, CrawlPlan& plan);
// The gait phase (GaitPhaseAt) of the walk into the crouch at the chain's first frame: a walk
// before it that ends at this phase steps into it with the same foot. Nothing when its clip's
// contacts name no step there.
std::optional<double> CrawlEntryPhase(const CrawlPlan& plan);
// Writes the frames; `cuts` receives the indices in `out` where a new stretch starts after
// the first (for the transitions). `phase` becomes the gait phase the walk out of the crouch
// reached, for the walk after to go on from (0, a left heel strike, when its contacts name
// no step).
void RunCrawl(const CharacterRig& rig, const CrawlPlan& plan, const FilePath& path, double fps,
              std::vector<SynthFrame>& out, std::vector<int>& cuts, ControllerReport& report,
              double& phase);

}  // namespace mocapnav::synthesis
