#include "core/checked_number.h"

namespace mocapnav::core {

void FailInteger(const SourceLocation& where, std::string_view what, std::string_view shown,
                 const std::string& range) {
    const std::string prefix = what.empty() ? "" : fmt::format("{}: ", what);
    throw InputError(where, fmt::format("{}'{}' is not a whole number {}", prefix, shown, range));
}

}  // namespace mocapnav::core
