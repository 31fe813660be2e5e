#include "crowd/timed_path.h"

#include <algorithm>

namespace mocapnav::crowd {

Eigen::Vector2d TimedPath::At(double t_s) const {
    const double s = (t_s - depart_s) * speed_mps;
    if (s <= 0 || points.size() == 1) return points.front();
    if (s >= length_m()) return points.back();
    const size_t i = static_cast<size_t>(std::upper_bound(s_m.begin(), s_m.end(), s) - s_m.begin());
    const double w = (s - s_m[i - 1]) / (s_m[i] - s_m[i - 1]);
    return (1 - w) * points[i - 1] + w * points[i];
}

TimedPath StandingAt(const Eigen::Vector2d& p) {
    TimedPath t;
    t.points = {p};
    t.s_m = {0};
    return t;
}

}  // namespace mocapnav::crowd
