#pragma once
// The locomotion controller of Pettre and Laumond (2006), as the paper uses it (Sec. 6.3):
// walking and running clips are annotated into gait cycles (left heel strike to the frame
// near the next that best matches it), each with its linear and angular velocity (v, w); for the
// (v, w) a path asks, the three cycles around it in a Delaunay triangulation of the cycles' points
// are blended with barycentric weights, phase-aligned, joint rotations as quaternions.

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "synthesis/frames/synth_frame.h"

namespace mocapnav::synthesis {

inline constexpr int kPhaseSamples = 64;

struct GaitCycle {
    std::string clip;
    bool mirrored = false;
    int first_frame = 0, last_frame = 0;  // in the source clip
    double speed_mps = 0;                 // ground speed of the root over the cycle
    double turn_rate_rps = 0;             // heading change per second, left positive
    double duration_s = 0;
    // Cycle-local poses at evenly spaced phases (kPhaseSamples of them in a gait cycle, more in
    // a longer crawl cycle), from phase 0: the root position is its offset from the
    // cycle's straight travel track in the heading frame (x lateral, z forward) with y the
    // height above the floor; the root rotation is relative to the heading at that phase.
    std::vector<Pose> poses;
    std::vector<std::array<double, 2>> contact;  // 1 where the left/right foot is planted
    // PoseDistance between phase 0 and the pose the cut ended on, before CloseLoop spread it.
    double loop_residual_rad = 0;
    std::string ToString() const;
};

// Cycles of a walking or running motion (durations 0.5-1.8 s), from a left heel strike to
// the frame within `match_reach_s` of the next one that best matches the start (0: the
// strike itself).
std::vector<GaitCycle> ExtractGaitCycles(const CharacterRig& rig, const SourceMotion& motion,
                                         double match_reach_s = 0.1);

// The cycle of `motion` from frame `a` to `b`, sampled at `samples` phases and closed into a
// loop; `warp` takes a phase in [0, 1] to the (fractional) frame in [a, b] it samples, so
// that cycles blended together reach the same events at the same phase. The cycle turns by
// `turn_rad`, by default the change in the root's facing (FacingYaw), which a body lying prone
// does not show.
GaitCycle CutCycle(const CharacterRig& rig, const SourceMotion& motion, int a, int b,
                   const std::function<double(double)>& warp,
                   std::optional<double> turn_rad = std::nullopt, int samples = kPhaseSamples);

// The pose at frame `f` with the root's heading taken out: its yaw by `yaw_of` (FacingYaw, or
// TwistYaw for a body that lies or crawls).
using YawOf = double (*)(const Eigen::Quaterniond&);
Pose HeadingFree(const SourceMotion& m, int f, YawOf yaw_of = FacingYaw);

// The frame of `m` in [from, to] whose pose and motion best match `ref`'s frame `a`: the
// motion-graph transition metric (Kovar et al. 2002), pose distances summed over three frames
// 1/30 s apart around each (so their velocities match too), headings taken out. -1 when there
// is nothing to compare.
int BestMatchingFrame(const SourceMotion& ref, int a, const SourceMotion& m, int from, int to,
                      double unit_to_m, YawOf yaw_of = FacingYaw);

// The gait phase of a walking clip at (fractional) `frame`, as the cycles count it: 0 at a left
// heel strike, 0.5 at the right one, linear between (after the clip's last step, at the pace
// of the step before). Nothing before the first step, once the steps have stopped (a step's
// time past the last), or where steps are not 0.2-1 s apart.
std::optional<double> GaitPhaseAt(const SourceMotion& motion, double frame);

class LocomotionBlender {
  public:
    // `turn_scale` weighs turning against speed in the triangulation (m/s per rad/s).
    explicit LocomotionBlender(std::vector<GaitCycle> cycles, double turn_scale = 1.0);

    // Cycles and their weights: the three corners of a triangle from Query, any number once
    // eased over time (EaseToward).
    struct Weights {
        std::vector<int> cycle = {0, 0, 0};
        std::vector<double> weight = {0, 0, 0};
        double speed_mps = 0, turn_rate_rps = 0;  // where the query was answered (after clamping)
        bool clamped = false;                     // the query was outside the data
    };
    Weights Query(double speed_mps, double turn_rate_rps) const;
    // Moves `state` a share `rate` (0-1) of the way to `target`, cycle by cycle. Barycentric
    // weights are continuous but change steeply across a thin triangle and switch slope at
    // its edges; a path that turns through them would make the pelvis lurch in one frame.
    static void EaseToward(Weights& state, const Weights& target, double rate);
    double Duration(const Weights& w) const;
    // The ground distance the blended cycle's feet cover in one cycle: sum of w_i v_i T_i.
    // Advancing the phase by speed / Stride keeps the feet from sliding at any weights.
    double Stride(const Weights& w) const;
    // The blended cycle-local pose at a phase in [0, 1) (wraps around).
    Pose Sample(const Weights& w, double phase) const;
    std::array<double, 2> Contact(const Weights& w, double phase) const;

    const std::vector<GaitCycle>& cycles() const { return cycles_; }
    size_t num_triangles() const { return triangles_.size(); }
    double min_speed() const { return min_speed_; }
    double max_speed() const { return max_speed_; }
    double max_turn_rate() const { return max_turn_; }

  private:
    std::vector<GaitCycle> cycles_;
    std::vector<Eigen::Vector2d> points_;
    std::vector<std::array<int, 3>> triangles_;
    double turn_scale_;
    double min_speed_ = 0, max_speed_ = 0, max_turn_ = 0;
};

}  // namespace mocapnav::synthesis
