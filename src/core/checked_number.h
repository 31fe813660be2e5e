#pragma once
// Numbers from outside input (YAML, BVH, manifests, JSON, binary files) become integers,
// sizes and indices here and nowhere else. Casting a double that does not fit to an integer
// is undefined behaviour, and a silently truncated 640.7 or a wrapped -1 is a wrong answer:
// every conversion checks that the value is a whole number inside the range its use allows,
// and otherwise throws an InputError naming the file, the line, what the number is for and
// that range.

#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>

#include <fmt/format.h>

#include "core/error.h"

namespace mocapnav::core {

// The range an integer read from input may take, both ends included.
template <typename Int>
struct IntRange {
    Int lo = std::numeric_limits<Int>::min();
    Int hi = std::numeric_limits<Int>::max();

    bool Contains(long double v) const {
        return v >= static_cast<long double>(lo) && v <= static_cast<long double>(hi);
    }
    std::string ToString() const {
        if (hi == std::numeric_limits<Int>::max()) return fmt::format("of {} or more", lo);
        return fmt::format("from {} to {}", lo, hi);
    }
};

// Throws "where: what: 'shown' is not a whole number from lo to hi".
[[noreturn]] void FailInteger(const SourceLocation& where, std::string_view what,
                              std::string_view shown, const std::string& range);

// `value` as an Int, when it is a whole number in `range`.
template <typename Int>
Int ToInteger(double value, IntRange<Int> range, const SourceLocation& where,
              std::string_view what) {
    static_assert(std::is_integral_v<Int>);
    // long double holds every int64 exactly on x86-64, so both ends compare without rounding.
    if (!std::isfinite(value) || value != std::floor(value) ||
        !range.Contains(static_cast<long double>(value)))
        FailInteger(where, what, fmt::format("{:g}", value), range.ToString());
    return static_cast<Int>(value);
}

// The whole text as an Int in `range`: digits with an optional sign, or a number written with
// a fraction or exponent that is whole ("64.0", "1e3"). Anything else is an error.
template <typename Int>
Int ParseInteger(std::string_view text, IntRange<Int> range, const SourceLocation& where,
                 std::string_view what) {
    static_assert(std::is_integral_v<Int>);
    const char* first = text.data();
    const char* last = text.data() + text.size();
    if (first != last && *first == '+') ++first;
    long long exact = 0;
    const auto r = std::from_chars(first, last, exact);
    if (first != last && r.ec == std::errc() && r.ptr == last) {
        if (!range.Contains(static_cast<long double>(exact)))
            FailInteger(where, what, text, range.ToString());
        return static_cast<Int>(exact);
    }
    double v = 0;
    const auto d = std::from_chars(first, last, v);
    if (first == last || d.ec != std::errc() || d.ptr != last || !std::isfinite(v) ||
        v != std::floor(v) || !range.Contains(static_cast<long double>(v)))
        FailInteger(where, what, text, range.ToString());  // as written, not as a double
    return static_cast<Int>(v);
}

}  // namespace mocapnav::core
