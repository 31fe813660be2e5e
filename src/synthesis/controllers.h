#pragma once
// The per-behaviour controllers of paper Sec. 6.3. Each produces the frames of one piece of
// path on the character; transitions and foot contacts are handled afterwards.

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "motiondb/motion_example.h"
#include "synthesis/gait_cycles.h"
#include "synthesis/path_frame.h"
#include "synthesis/rig.h"

namespace mocapnav::synthesis {

struct SynthFrame {
    Pose pose;
    std::array<double, 2> contact{};  // how planted each foot should be, 0..1
};

// What a controller used, for motion.json.
struct ControllerReport {
    std::map<std::string, double> clips;  // clip (":mirrored" when mirrored) -> mean weight
    std::vector<std::string> notes;
};

// A jump or bend example of the database whose clip can drive the character.
struct EventSource {
    std::string label;
    const SourceMotion* motion = nullptr;
    motiondb::ExampleWindow window;
    motiondb::ExampleParams params;
};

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

// A jump example prepared for one obstacle: trimmed to its flight and the steps around it,
// and how far along the path it reaches before and after its peak.
struct JumpPlan {
    const EventSource* source = nullptr;
    double first = 0, peak = 0, last = 0;  // clip frames
    double before_m = 0, after_m = 0;      // arc length covered before and after the peak
};

struct JumpRequest {
    double obstacle_s_m = 0;  // where the flight must be
    double speed_mps = 0;
    double clearance_m = 0;  // the obstacle's top: the feet must pass above it
    // How far along the path from the obstacle point a foot counts as over it: the obstacle's
    // half depth along the path where the feet cross it (a wall at an angle is deeper there).
    double reach_m = 0.15;
    // Seconds of the clip's run-up kept before its usual steps, for a transition into the
    // jump to settle in before the take-off (a walk's foot blended into the take-off step
    // planted it in the obstacle's face).
    double lead_in_s = 0;
};

// Chooses the example closest in speed and in how high it lifts the feet, trimmed to 0.45 s
// around its flight; its stride is kept, the flight covering at least `min_flight_m` so that it
// spans the obstacle.
JumpPlan PlanJump(const CharacterRig& rig, const std::vector<EventSource>& jumps,
                  const JumpRequest& req, double min_flight_m);
// The jump from arc length `s_from` to `s_to` with the flight's peak over the obstacle: the
// root advances with the clip's own steps and makes up distance in the air, and the flight is
// lifted when the feet over the obstacle would not clear it (the paper's first limitation).
void RunJump(const CharacterRig& rig, const JumpPlan& plan, const FilePath& path,
             const JumpRequest& req, double s_from, double s_to, double fps,
             std::vector<SynthFrame>& out, ControllerReport& report);

struct BendRequest {
    double s_from = 0, s_to = 0;
    // How far the planner lowered the head box, by arc length (sampled along the path).
    std::vector<std::pair<double, double>> head_drop_m;
    double head_limit_m = 0;  // the head top must stay below this where it is lowest
    double speed_mps = 1.2;
    bool crawl = false;
};
// The bend: root and legs from locomotion, spine, neck, head and arms from the bend example's
// deepest pose, blended per joint by how far the planner lowered the head; the bend's depth is
// found by bisection so the head clears, and the pelvis is lowered (a crouch) when even the full
// bend does not.
void RunBend(const CharacterRig& rig, const LocomotionBlender& blender,
             const std::vector<EventSource>& bends, const FilePath& path, const BendRequest& req,
             double fps, double& phase, std::vector<SynthFrame>& out, ControllerReport& report);

// The height of the top of the head for a pose (file units): head End Site plus the head radius.
double HeadTopHeight(const CharacterRig& rig, const Pose& pose);

}  // namespace mocapnav::synthesis
