#include <cmath>

#include <fmt/format.h>

#include "anim/sequence_smoothing.h"
#include "synthesis/frames/synth_frame.h"
#include "synthesis/locomotion/locomotion_controller.h"

namespace mocapnav::synthesis {
namespace {
constexpr double kWeightEaseS = 0.15;  // time constant of the blend weights' easing

LocomotionBlender::Weights Only(int cycle) {
    LocomotionBlender::Weights one;
    one.cycle = {cycle};
    one.weight = {1.0};
    return one;
}

// The blended pose placed on the path at `p`: the cycle's sway turned to the heading.
SynthFrame PlaceOnPath(const LocomotionBlender& blender, const LocomotionBlender::Weights& w,
                       double phase, const PathPoint& p) {
    const Pose local = blender.Sample(w, phase);
    SynthFrame frame;
    frame.pose = local;
    const Eigen::Quaterniond heading = YawRotation(p.yaw);
    const Eigen::Vector3d sway(local.root_position.x(), 0, local.root_position.z());
    frame.pose.root_position =
        p.position + heading * sway + Eigen::Vector3d(0, local.root_position.y(), 0);
    frame.pose.rotations[0] = heading * local.rotations[0];
    frame.contact = blender.Contact(w, phase);
    return frame;
}
}  // namespace

int RunLocomotion(const LocomotionBlender& blender, const FilePath& path, double s_from,
                  double s_to, double speed, double fps, double& phase,
                  std::vector<SynthFrame>& out, ControllerReport& report, const BlendEnds& ends) {
    const double dt = 1.0 / fps;
    const int frames = std::max(1, static_cast<int>(std::lround((s_to - s_from) / (speed * dt))));
    const double step = (s_to - s_from) / frames;
    int clamped = 0;
    double max_turn = 0;
    LocomotionBlender::Weights w;
    const double ease = 1 - std::exp(-dt / kWeightEaseS);
    const int last_second = static_cast<int>(std::lround(fps));
    for (int i = 0; i < frames; ++i) {
        const double s = s_from + i * step;
        const PathPoint p = path.At(s);
        const double turn = (path.At(s + 0.2).yaw - path.At(s - 0.2).yaw) / 0.4 * speed;
        max_turn = std::max(max_turn, std::abs(turn));
        // The blend eases toward the cycles the (v, w) query names, over about 0.15 s.
        LocomotionBlender::Weights target = blender.Query(speed, turn);
        // Onto the last cycle over the last second, smoothly: eased onto it at once, the blend's
        // feet would slide as its poses change.
        if (ends.last_cycle && frames - i <= last_second) {
            const double u = std::min(1.0, (last_second - (frames - i) + 1.0) / last_second);
            LocomotionBlender::EaseToward(target, Only(*ends.last_cycle), SmoothStep(u));
        }
        if (i == 0) {
            w = ends.first_cycle ? Only(*ends.first_cycle) : target;
        } else {
            LocomotionBlender::EaseToward(w, target, ease);
        }
        clamped += w.clamped ? 1 : 0;
        out.push_back(PlaceOnPath(blender, w, phase, p));
        for (size_t k = 0; k < w.cycle.size(); ++k) {
            const GaitCycle& c = blender.cycles()[static_cast<size_t>(w.cycle[k])];
            report.clips[c.clip + (c.mirrored ? ":mirrored" : "")] += w.weight[k] / frames;
        }
        phase += dt * speed / std::max(1e-6, blender.Stride(w));  // feet keep step with the path
    }
    if (clamped > 0) {
        report.notes.push_back(fmt::format(
            "{} of {} frames asked for speeds or turning rates beyond the gait cycles "
            "(up to {:.0f} deg/s; the data turns at most {:.0f} deg/s) and were clamped",
            clamped, frames, max_turn * 180 / M_PI, blender.max_turn_rate() * 180 / M_PI));
    }
    return frames;
}

}  // namespace mocapnav::synthesis
