#include "synthesis/passes/pelvis_smoothing.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "anim/sequence_smoothing.h"

namespace mocapnav::synthesis {

int SmoothPelvisJolts(std::vector<SynthFrame>& frames, double unit_to_m, double max_step_m,
                      int max_passes) {
    const int n = static_cast<int>(frames.size());
    std::vector<bool> changed(frames.size(), false);
    for (int pass = 0; pass < max_passes; ++pass) {
        const std::vector<double> steps = PelvisSteps(frames, unit_to_m);
        // The step at t+1 is made of the roots at t-1 .. t+2: those four are averaged, the
        // middle two fully, the outer two half, so the smoothing fades into the motion.
        std::vector<double> weight(frames.size(), 0.0);
        for (int f = 2; f + 1 < n; ++f) {
            if (steps[static_cast<size_t>(f)] <= max_step_m) continue;
            for (int g = f - 2; g <= f + 1; ++g) {
                const double w = g == f - 2 || g == f + 1 ? 0.5 : 1.0;
                weight[static_cast<size_t>(g)] = std::max(weight[static_cast<size_t>(g)], w);
            }
        }
        if (std::none_of(weight.begin(), weight.end(), [](double w) { return w > 0; })) break;
        // The root averaged over a Gaussian of one frame (3 either side), axis by axis.
        std::array<std::vector<double>, 3> smoothed;
        for (int axis = 0; axis < 3; ++axis) {
            std::vector<double> x(frames.size());
            for (size_t f = 0; f < frames.size(); ++f) x[f] = frames[f].pose.root_position[axis];
            smoothed[static_cast<size_t>(axis)] = GaussianSmooth(x, 3, 1.0);
        }
        for (int f = 0; f < n; ++f) {
            const double w = weight[static_cast<size_t>(f)];
            if (w == 0) continue;
            Eigen::Vector3d& p = frames[static_cast<size_t>(f)].pose.root_position;
            const auto i = static_cast<size_t>(f);
            p += w * (Eigen::Vector3d(smoothed[0][i], smoothed[1][i], smoothed[2][i]) - p);
            changed[static_cast<size_t>(f)] = true;
        }
    }
    return static_cast<int>(std::count(changed.begin(), changed.end(), true));
}

std::vector<double> PelvisSteps(const std::vector<SynthFrame>& frames, double unit_to_m) {
    std::vector<double> steps(frames.size(), 0.0);
    auto root = [&](size_t f) { return frames[f].pose.root_position * unit_to_m; };
    // Take-off and landing are left out: their impacts are in the captured jumps too.
    std::vector<bool> near_flight(frames.size(), false);
    for (size_t f = 0; f < frames.size(); ++f) {
        if (frames[f].contact[0] > 0.5 || frames[f].contact[1] > 0.5) continue;
        for (size_t g = f > 2 ? f - 2 : 0; g <= std::min(frames.size() - 1, f + 2); ++g)
            near_flight[g] = true;
    }
    for (size_t t = 1; t + 2 < frames.size(); ++t) {
        if (near_flight[t - 1] || near_flight[t] || near_flight[t + 1] || near_flight[t + 2])
            continue;
        const Eigen::Vector3d before = root(t) - root(t - 1), now = root(t + 1) - root(t),
                              after = root(t + 2) - root(t + 1);
        steps[t + 1] = (now - 0.5 * (before + after)).norm();
    }
    return steps;
}

PelvisStepResult PelvisStep(const CharacterRig& rig, const std::vector<SynthFrame>& frames) {
    PelvisStepResult out;
    const std::vector<double> steps = PelvisSteps(frames, rig.unit_to_m);
    for (size_t f = 0; f < steps.size(); ++f) {
        if (steps[f] > out.max_m) {
            out.max_m = steps[f];
            out.frame = static_cast<int>(f);
        }
    }
    return out;
}

}  // namespace mocapnav::synthesis
