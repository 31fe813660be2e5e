#pragma once
// A character's planned path in time, by path-velocity decomposition (Kant and Zucker 1986):
// it stands at its start until it departs, walks the path at one speed, and stands at its
// goal once it arrives.

#include <vector>

#include <Eigen/Core>

namespace mocapnav::crowd {

struct TimedPath {
    std::vector<Eigen::Vector2d> points;
    std::vector<double> s_m;  // each point's arc length from the start, increasing from 0
    double depart_s = 0, speed_mps = 1.2;
    bool leaves = false;  // gone once it arrives, instead of standing at its goal

    double length_m() const { return s_m.empty() ? 0 : s_m.back(); }
    double arrive_s() const { return depart_s + length_m() / speed_mps; }
    // Where the character is at time `t_s` (linear between points).
    Eigen::Vector2d At(double t_s) const;
};

// A character that stays where it is: at `p` all the time.
TimedPath StandingAt(const Eigen::Vector2d& p);

}  // namespace mocapnav::crowd
