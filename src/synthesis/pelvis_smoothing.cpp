#include "synthesis/pelvis_smoothing.h"

#include <algorithm>
#include <cmath>

#include "synthesis/quality_metrics.h"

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
        std::vector<Eigen::Vector3d> smoothed(frames.size());
        for (int f = 0; f < n; ++f) {
            if (weight[static_cast<size_t>(f)] == 0) continue;
            Eigen::Vector3d sum = Eigen::Vector3d::Zero();
            double w_sum = 0;
            for (int g = std::max(0, f - 3); g <= std::min(n - 1, f + 3); ++g) {
                const double w = std::exp(-0.5 * (g - f) * (g - f));
                sum += w * frames[static_cast<size_t>(g)].pose.root_position;
                w_sum += w;
            }
            smoothed[static_cast<size_t>(f)] = sum / w_sum;
        }
        for (int f = 0; f < n; ++f) {
            const double w = weight[static_cast<size_t>(f)];
            if (w == 0) continue;
            Eigen::Vector3d& p = frames[static_cast<size_t>(f)].pose.root_position;
            p += w * (smoothed[static_cast<size_t>(f)] - p);
            changed[static_cast<size_t>(f)] = true;
        }
    }
    return static_cast<int>(std::count(changed.begin(), changed.end(), true));
}

}  // namespace mocapnav::synthesis
