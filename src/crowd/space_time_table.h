#pragma once
// The characters planned so far, reserved in space-time: each one's position at every time
// step, binned in floor cells, and where it parks once it arrives. A new character's timed
// path is clear when it keeps the spacing from all of them at every step, waiting at its
// start and parked at its goal included (two that both still wait at their starts, where the
// scene put them, are not held to it).

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "crowd/timed_path.h"

namespace mocapnav::crowd {

class SpaceTimeTable {
  public:
    // Centres kept `spacing_m` apart, checked every `time_step_s`; between two steps two
    // characters close in by at most their speeds times half a step each, and that is added.
    SpaceTimeTable(double spacing_m, double time_step_s);

    void Reserve(const TimedPath& path);
    bool Clear(const TimedPath& path) const { return !FirstConflict(path); }
    // Where the reserved character stands that `path` first comes too close to, if any.
    std::optional<Eigen::Vector2d> FirstConflict(const TimedPath& path) const;
    // The smallest distance between `path` and the reserved ones over every step, as far as
    // a cell reaches (spacing + 1 m; +inf when none comes that near).
    double Closest(const TimedPath& path) const;
    // The latest time a reserved character arrives (0 when none).
    double last_arrival_s() const { return last_arrival_s_; }
    double spacing_m() const { return spacing_; }
    double time_step_s() const { return dt_; }

  private:
    std::uint64_t Key(long step, const Eigen::Vector2d& p, int dx = 0, int dy = 0) const;
    // Calls `near(j, q)` for every reserved path j within a cell of `p` at step k, with its
    // position q; stops when it returns false.
    template <typename Near>
    bool ForEachNear(long k, const Eigen::Vector2d& p, Near&& near) const;
    double MarginOf(const TimedPath& a, const TimedPath& b) const;
    // The last step to check `path` at: its arrival, or, if it stays, the last one's.
    long LastStep(const TimedPath& path) const;

    double spacing_, dt_, cell_m_, last_arrival_s_ = 0;
    std::vector<TimedPath> paths_;
    // (step, cell) -> paths there at that step, until they arrive; cell -> paths parked there.
    std::unordered_map<std::uint64_t, std::vector<int>> moving_, parked_;
};

}  // namespace mocapnav::crowd
