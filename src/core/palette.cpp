#include "core/palette.h"

#include <cmath>
#include <utility>

namespace mocapnav::core {
namespace {

constexpr std::pair<std::string_view, std::string_view> kColors[] = {
    {"walk", "#1f77b4"},  {"run", "#17becf"},   {"jump", "#d62728"},    {"bend", "#2ca02c"},
    {"crawl", "#8c564b"}, {"other", "#7f7f7f"}, {"unknown", "#000000"}, {"query", "#ff7f0e"}};
constexpr std::string_view kDefault = "#9467bd";

float SrgbToLinear(float c) {
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

int HexDigit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

}  // namespace

std::string_view LabelColorHex(std::string_view label) {
    for (const auto& [name, hex] : kColors) {
        if (name == label) return hex;
    }
    return kDefault;
}

bool ParseHexColor(std::string_view hex, std::array<float, 3>& linear) {
    if (hex.size() != 7 || hex[0] != '#') return false;
    for (int c = 0; c < 3; ++c) {
        const int hi = HexDigit(hex[static_cast<size_t>(1 + 2 * c)]);
        const int lo = HexDigit(hex[static_cast<size_t>(2 + 2 * c)]);
        if (hi < 0 || lo < 0) return false;
        linear[static_cast<size_t>(c)] = SrgbToLinear(static_cast<float>(16 * hi + lo) / 255.0f);
    }
    return true;
}

std::array<float, 3> LabelColorLinear(std::string_view label) {
    std::array<float, 3> out{};
    ParseHexColor(LabelColorHex(label), out);
    return out;
}

}  // namespace mocapnav::core
