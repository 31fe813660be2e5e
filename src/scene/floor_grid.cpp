#include "scene/floor_grid.h"

#include <algorithm>
#include <cmath>

namespace mocapnav::scene {
namespace {

std::int64_t Key(std::int64_t x, std::int64_t y) { return (x << 32) ^ (y & 0xffffffff); }

}  // namespace

std::int64_t FloorGrid::Cell(double v) const {
    return static_cast<std::int64_t>(std::floor(v / cell_m_));
}

void FloorGrid::Insert(int id, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
    ++count_;
    const std::int64_t x0 = Cell(lo.x()), x1 = Cell(hi.x()), y0 = Cell(lo.y()), y1 = Cell(hi.y());
    if ((x1 - x0 + 1) * (y1 - y0 + 1) > kMostCells) {
        large_.push_back(id);
        return;
    }
    for (std::int64_t x = x0; x <= x1; ++x)
        for (std::int64_t y = y0; y <= y1; ++y) cells_[Key(x, y)].push_back(id);
}

void FloorGrid::Query(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                      std::vector<int>& out) const {
    out = large_;
    const std::int64_t x0 = Cell(lo.x()), x1 = Cell(hi.x()), y0 = Cell(lo.y()), y1 = Cell(hi.y());
    if ((x1 - x0 + 1) * (y1 - y0 + 1) > static_cast<std::int64_t>(cells_.size())) {
        // Wider than the grid holds: every item (fewer to sort than cells to look up).
        out.resize(static_cast<size_t>(count_));
        for (int i = 0; i < count_; ++i) out[static_cast<size_t>(i)] = i;
        return;
    }
    for (std::int64_t x = x0; x <= x1; ++x) {
        for (std::int64_t y = y0; y <= y1; ++y) {
            const auto it = cells_.find(Key(x, y));
            if (it != cells_.end()) out.insert(out.end(), it->second.begin(), it->second.end());
        }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace mocapnav::scene
