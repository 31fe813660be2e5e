#pragma once
// Locomotion along the path (paper Sec. 6.3): the gait cycles nearest in speed and turn rate,
// blended, their phase carried across the pieces of path between events.

#include <optional>
#include <vector>

#include "synthesis/frames/path_frame.h"
#include "synthesis/frames/synth_frame.h"
#include "synthesis/locomotion/gait_cycles.h"

namespace mocapnav::synthesis {

// Cycles the blend starts with, and eases onto over its last second, instead of what the
// path asks (the crawl's: the cycles that go on from the clip's frames before and into those
// after).
struct BlendEnds {
    std::optional<int> first_cycle, last_cycle;
};

// Locomotion from arc length `s_from` to `s_to` at `speed_mps`; `phase` carries the gait phase
// across pieces. Returns the number of frames written.
int RunLocomotion(const LocomotionBlender& blender, const FilePath& path, double s_from,
                  double s_to, double speed_mps, double fps, double& phase,
                  std::vector<SynthFrame>& out, ControllerReport& report,
                  const BlendEnds& ends = {});

}  // namespace mocapnav::synthesis
