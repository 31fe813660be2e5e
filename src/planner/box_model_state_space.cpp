#include "planner/box_model_state_space.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "planner/curve_checker.h"

namespace mocapnav::planner {
namespace ob = ompl::base;
namespace {

constexpr double kHeadingWeight = 0.5;  // metres per unit of |sin| between heading line and chord
constexpr double kHeightWeight = 0.5;   // per metre of height change
constexpr double kPi = 3.14159265358979323846;

const ob::SE2StateSpace::StateType* Se2(const ob::State* s) {
    return s->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(0);
}
ob::SE2StateSpace::StateType* Se2(ob::State* s) {
    return s->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(0);
}
const double* HeightValues(const ob::State* s) {
    return s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(1)->values;
}
double* HeightValues(ob::State* s) {
    return s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(1)->values;
}

// The unit vector of a heading. distance() needs two a call, and the nearest-neighbour scans
// call it over and over for the same headings (the milestones and the query), so a cache
// per thread keeps them (room for a roadmap of tens of thousands of milestones), keyed by the
// heading's bits: a hit returns exactly what std::cos and std::sin would.
Eigen::Vector2d HeadingVector(double heading) {
    struct Entry {
        std::uint64_t bits = ~std::uint64_t{0};  // a NaN: no heading matches it
        Eigen::Vector2d unit;
    };
    thread_local std::array<Entry, 1 << 15> cache;
    std::uint64_t bits;
    std::memcpy(&bits, &heading, sizeof(bits));
    Entry& e = cache[(bits * 0x9E3779B97F4A7C15ull) >> 49];  // Fibonacci hashing, 15 bits
    if (e.bits != bits) e = {bits, Eigen::Vector2d(std::cos(heading), std::sin(heading))};
    return e.unit;
}

// How far a heading line is from a direction: |sin| of the angle between them, in [0, 1]
// (monotonic in the angle, and without acos in the nearest-neighbour scans).
double LineOffset(double heading, const Eigen::Vector2d& dir) {
    const Eigen::Vector2d h = HeadingVector(heading);
    return std::abs(h.x() * dir.y() - h.y() * dir.x());
}

}  // namespace

BoxModelStateSpace::BoxModelStateSpace(const Eigen::Vector2d& floor_min,
                                       const Eigen::Vector2d& floor_max,
                                       const BoxModelParams& params, const LocalPathLimits& limits)
    : limits_(limits) {
    setName("BoxModel" + getName());
    auto se2 = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds floor(2);
    floor.setLow(0, floor_min.x());
    floor.setLow(1, floor_min.y());
    floor.setHigh(0, floor_max.x());
    floor.setHigh(1, floor_max.y());
    se2->setBounds(floor);
    auto heights = std::make_shared<ob::RealVectorStateSpace>(kNumBoxes);
    ob::RealVectorBounds hb(kNumBoxes);
    double range = 0;
    for (int i = 0; i < kNumBoxes; ++i) {
        const BoxParams& b = params.boxes[static_cast<size_t>(i)];
        hb.setLow(static_cast<unsigned>(i), b.lowest_m);
        hb.setHigh(static_cast<unsigned>(i), b.highest_m);
        range += b.highest_m - b.lowest_m;
    }
    heights->setBounds(hb);
    addSubspace(se2, 1.0);
    addSubspace(heights, 1.0);
    lock();
    extent_ = (floor_max - floor_min).norm() + 2 * kHeadingWeight + kHeightWeight * range;
}

Eigen::Vector2d BoxModelStateSpace::Position(const ob::State* s) {
    return {Se2(s)->getX(), Se2(s)->getY()};
}
double BoxModelStateSpace::Heading(const ob::State* s) { return Se2(s)->getYaw(); }

BoxHeights BoxModelStateSpace::Heights(const ob::State* s) {
    BoxHeights h;
    for (int i = 0; i < kNumBoxes; ++i) h[static_cast<size_t>(i)] = HeightValues(s)[i];
    return h;
}

void BoxModelStateSpace::Set(ob::State* s, const Eigen::Vector2d& p, double heading,
                             const BoxHeights& h) {
    Se2(s)->setXY(p.x(), p.y());
    Se2(s)->setYaw(std::remainder(heading, 2 * kPi));
    for (int i = 0; i < kNumBoxes; ++i) HeightValues(s)[i] = h[static_cast<size_t>(i)];
}

BezierCurve BoxModelStateSpace::Curve(const ob::State* a, const ob::State* b) const {
    return LocalPath(Position(a), Heading(a), Position(b), Heading(b), limits_);
}

double BoxModelStateSpace::distance(const ob::State* a, const ob::State* b) const {
    const Eigen::Vector2d d = Position(b) - Position(a);
    const double chord = d.norm();
    double turn = 0;
    if (chord > 1e-9) {
        turn = LineOffset(Heading(a), d / chord) + LineOffset(Heading(b), d / chord);
    } else {
        turn = LineOffset(Heading(a), HeadingVector(Heading(b)));
    }
    double dh = 0;
    for (int i = 0; i < kNumBoxes; ++i) dh += std::abs(HeightValues(a)[i] - HeightValues(b)[i]);
    return chord + kHeadingWeight * turn + kHeightWeight * dh;
}

void BoxModelStateSpace::interpolate(const ob::State* from, const ob::State* to, double t,
                                     ob::State* state) const {
    if (t <= 0) {
        copyState(state, from);
        return;
    }
    if (t >= 1) {
        copyState(state, to);
        return;
    }
    const BezierCurve c = Curve(from, to);
    const Eigen::Vector2d dir = c.Direction(t);
    BoxHeights h;
    for (int i = 0; i < kNumBoxes; ++i) {
        h[static_cast<size_t>(i)] = (1 - t) * HeightValues(from)[i] + t * HeightValues(to)[i];
    }
    Set(state, c.Point(t), std::atan2(dir.y(), dir.x()), h);
}

double BoxModelStateSpace::getMaximumExtent() const { return extent_; }

bool BoxModelValidityChecker::isValid(const ob::State* state) const {
    const double heading = BoxModelStateSpace::Heading(state);
    const BoxHeights h = BoxModelStateSpace::Heights(state);
    if (!ChainConsistent(checker_.params(), h)) return false;
    return checker_.IsFree(BoxModelStateSpace::Position(state),
                           Eigen::Vector2d(std::cos(heading), std::sin(heading)), h);
}

}  // namespace mocapnav::planner
