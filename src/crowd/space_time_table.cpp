#include "crowd/space_time_table.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mocapnav::crowd {

namespace {
constexpr long kParked = -1;  // the step key of the parked cells
long StepsTo(double t_s, double dt) { return static_cast<long>(std::ceil(t_s / dt)); }
}  // namespace

SpaceTimeTable::SpaceTimeTable(double spacing_m, double time_step_s)
    : spacing_(spacing_m), dt_(time_step_s), cell_m_(spacing_m + 1.0) {}

std::uint64_t SpaceTimeTable::Key(long step, const Eigen::Vector2d& p, int dx, int dy) const {
    const auto cell = [&](double v, int d) {
        return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / cell_m_)) + d +
                                          (1 << 20)) &
               0x1fffffu;
    };
    return (static_cast<std::uint64_t>(step + 1) << 42) | (cell(p.x(), dx) << 21) | cell(p.y(), dy);
}

void SpaceTimeTable::Reserve(const TimedPath& path) {
    const int j = static_cast<int>(paths_.size());
    paths_.push_back(path);
    last_arrival_s_ = std::max(last_arrival_s_, path.arrive_s());
    for (long k = 0, end = StepsTo(path.arrive_s(), dt_); k <= end; ++k)
        moving_[Key(k, path.At(static_cast<double>(k) * dt_))].push_back(j);
    if (!path.leaves) parked_[Key(kParked, path.points.back())].push_back(j);
}

long SpaceTimeTable::LastStep(const TimedPath& path) const {
    return StepsTo(path.leaves ? path.arrive_s() : std::max(path.arrive_s(), last_arrival_s_),
                   dt_) +
           1;
}

double SpaceTimeTable::MarginOf(const TimedPath& a, const TimedPath& b) const {
    return spacing_ + 0.5 * dt_ * (a.speed_mps + b.speed_mps);
}

template <typename Near>
bool SpaceTimeTable::ForEachNear(long k, const Eigen::Vector2d& p, Near&& near) const {
    const double t = static_cast<double>(k) * dt_;
    for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
            if (auto it = moving_.find(Key(k, p, dx, dy)); it != moving_.end())
                for (int j : it->second)
                    if (!near(j, paths_[static_cast<size_t>(j)].At(t))) return false;
            if (auto it = parked_.find(Key(kParked, p, dx, dy)); it != parked_.end())
                for (int j : it->second)
                    if (paths_[static_cast<size_t>(j)].arrive_s() < t &&
                        !near(j, paths_[static_cast<size_t>(j)].points.back()))
                        return false;
        }
    }
    return true;
}

std::optional<Eigen::Vector2d> SpaceTimeTable::FirstConflict(const TimedPath& path) const {
    std::optional<Eigen::Vector2d> hit;
    for (long k = 0, end = LastStep(path); k <= end && !hit; ++k) {
        const double t = static_cast<double>(k) * dt_;
        const Eigen::Vector2d p = path.At(t);
        ForEachNear(k, p, [&](int j, const Eigen::Vector2d& q) {
            const TimedPath& other = paths_[static_cast<size_t>(j)];
            // Two still waiting where the scene put them are not the planner's to part; two it
            // put closer than the spacing may not come any closer.
            if (t <= path.depart_s && t <= other.depart_s) return true;
            const double m = std::min(MarginOf(path, other),
                                      (path.points.front() - other.points.front()).norm());
            if ((p - q).squaredNorm() >= m * m) return true;
            hit = q;
            return false;
        });
    }
    return hit;
}

double SpaceTimeTable::Closest(const TimedPath& path) const {
    double best = std::numeric_limits<double>::infinity();
    for (long k = 0, end = LastStep(path); k <= end; ++k) {
        const Eigen::Vector2d p = path.At(static_cast<double>(k) * dt_);
        ForEachNear(k, p, [&](int, const Eigen::Vector2d& q) {
            best = std::min(best, (p - q).norm());
            return true;
        });
    }
    return best;
}

}  // namespace mocapnav::crowd
