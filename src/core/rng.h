#pragma once
// Reproducible random streams. Each stage draws from its own stream, seeded by a hash of the
// scenario seed and the stage's name, so results never depend on thread count or on the order
// in which other stages drew numbers.

#include <cstdint>
#include <string_view>

namespace mocapnav::core {

// 64-bit FNV-1a hash of a string.
std::uint64_t HashString(std::string_view s);
// Mixes two 64-bit values into one (SplitMix64 finaliser over a ^ rotated b).
std::uint64_t HashCombine(std::uint64_t a, std::uint64_t b);
// The seed of a named stream derived from a scenario seed.
std::uint64_t DeriveSeed(std::uint64_t seed, std::string_view stream);

// xoshiro256** generator seeded through SplitMix64. Same seed, same numbers, on any platform
// (no std:: distributions, whose output differs between standard libraries).
class RngStream {
  public:
    explicit RngStream(std::uint64_t seed);
    RngStream(std::uint64_t seed, std::string_view stream) : RngStream(DeriveSeed(seed, stream)) {}

    std::uint64_t NextU64();
    // Uniform in [0, 1), 53 random bits.
    double Uniform01();
    // Uniform in [lo, hi).
    double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }
    // Uniform integer in [0, n), n > 0.
    std::uint64_t Below(std::uint64_t n);

  private:
    std::uint64_t s_[4];
};

}  // namespace mocapnav::core
