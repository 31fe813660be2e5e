#pragma once
// The crawl's bridges (beyond the paper): where the crawl chain has a step no clip has, from
// the crouch onto all fours and back for a crawl on hands and knees (ACCAD's transition clips
// go between the squat and lying prone), the pose is carried from the one clip's frame to the
// next's: the hands go forward onto the floor, then the knees come down, the toes and wrists
// carried between the two poses' spots by IK. Inertialization alone cannot switch between
// poses this far apart without the feet passing under the floor.

#include <vector>

#include "synthesis/crawl/crawl_controller.h"
#include "synthesis/frames/path_frame.h"

namespace mocapnav::synthesis {

// The bridge from `from`'s last frame to `to`'s first (PlacedStretch::bridge), placed at 0,
// 1 s long: the root travels what keeps the toes where they were (the feet stay put and the
// body goes over them), at most 0.6 m either way. `arms_first` going down, not coming up.
PlacedStretch Bridge(const CharacterRig& rig, const ClipStretch& from, double from_yaw,
                     const ClipStretch& to, double to_yaw, bool arms_first);

// Writes a bridge's frames, neither end included. Each joint turns from the one pose to the
// other over 70% of the time, the leading part first (the upper body going down, the legs
// coming up); the pelvis tilts and travels with the upper body (going down, the hips go
// forward over the hands before the knees come down, so that a knee does not land early and
// slide into the crawl), and sinks with the legs. The toes and wrists go straight from the one
// end's spot to the other's by IK, the foot rolling about its toes and a hand lifted over the
// floor on the way: a leg folding to a kneel joint by joint sweeps the toes under the floor.
// The hips are raised where a knee would go under the height it kneels at.
void RunBridge(const CharacterRig& rig, const PlacedStretch& p, const FilePath& path, double fps,
               std::vector<SynthFrame>& out);

}  // namespace mocapnav::synthesis
