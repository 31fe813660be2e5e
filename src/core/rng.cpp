#include "core/rng.h"

namespace mocapnav::core {
namespace {

std::uint64_t SplitMix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

std::uint64_t Rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

__extension__ typedef unsigned __int128 U128;

}  // namespace

std::uint64_t HashString(std::string_view s) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (unsigned char c : s) {
        h ^= c;
        h *= 0x100000001b3ULL;
    }
    return h;
}

std::uint64_t HashCombine(std::uint64_t a, std::uint64_t b) {
    std::uint64_t x = a ^ Rotl(b, 23) ^ 0x5851f42d4c957f2dULL;
    return SplitMix64(x);
}

std::uint64_t DeriveSeed(std::uint64_t seed, std::string_view stream) {
    return HashCombine(seed, HashString(stream));
}

RngStream::RngStream(std::uint64_t seed) {
    std::uint64_t x = seed;
    for (auto& s : s_) s = SplitMix64(x);
}

std::uint64_t RngStream::NextU64() {
    const std::uint64_t result = Rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
}

double RngStream::Uniform01() { return static_cast<double>(NextU64() >> 11) * 0x1.0p-53; }

std::uint64_t RngStream::Below(std::uint64_t n) {
    // Lemire's multiply-shift; the tiny bias is irrelevant for sampling.
    return static_cast<std::uint64_t>((static_cast<U128>(NextU64()) * n) >> 64);
}

}  // namespace mocapnav::core
