#pragma once
// Whole numbers from JSON input (a database header, a scenario's motion.json), checked as
// core/checked_number.h checks every number from outside: nlohmann's get<int>() casts a
// float such as 1e300 unchecked, which is undefined behaviour.

#include <cstdint>

#include <nlohmann/json.hpp>

#include "core/checked_number.h"

namespace mocapnav::core {

// `value` as an Int, when it is a whole number in `range`; else an InputError at `where`.
template <typename Int>
Int JsonInteger(const nlohmann::json& value, IntRange<Int> range, const SourceLocation& where,
                std::string_view what) {
    long double v = 0;
    if (value.is_number_unsigned()) {
        v = static_cast<long double>(value.get<std::uint64_t>());
    } else if (value.is_number_integer()) {
        v = static_cast<long double>(value.get<std::int64_t>());
    } else if (value.is_number_float()) {
        return ToInteger<Int>(value.get<double>(), range, where, what);
    } else {
        FailInteger(where, what, value.dump(), range.ToString());
    }
    if (!range.Contains(v)) FailInteger(where, what, value.dump(), range.ToString());
    return static_cast<Int>(v);
}

}  // namespace mocapnav::core
