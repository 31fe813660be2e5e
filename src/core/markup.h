#pragma once
// Text placed inside HTML or XML (the report, junit.xml): the characters markup gives meaning.

#include <string>
#include <string_view>

namespace mocapnav::core {

// `s` with &, <, > and " written as entities, safe in element text and quoted attributes.
std::string EscapeMarkup(std::string_view s);

}  // namespace mocapnav::core
