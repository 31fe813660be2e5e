// Numbers from outside input become integers only when they are whole and in range, and
// every refusal names the file, the line and the range (core/checked_number.h).

#include "core/checked_number.h"

#include <cstdint>
#include <limits>

#include <gtest/gtest.h>

#include "core/json_number.h"
#include "core/strict_yaml.h"

namespace mocapnav::core {
namespace {

// The message of the InputError that `f` throws ("" when it throws none).
template <typename F>
std::string Refusal(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(CheckedNumber, ValuesThatDoNotFitAreRefusedWithTheirRange) {
    const SourceLocation at{"masks.yaml", 3, 9};
    const IntRange<int> pixels{0, 65536};
    // The fuzzer's 1.2e122: a cast to int would be undefined behaviour.
    EXPECT_EQ(Refusal([&] { ToInteger<int>(1.22222e122, pixels, at, "mask width"); }),
              "masks.yaml:3:9: mask width: '1.22222e+122' is not a whole number from 0 to 65536");
    EXPECT_NE(Refusal([&] { ToInteger<int>(-1, pixels, at, "x"); }), "");
    EXPECT_NE(Refusal([&] { ToInteger<int>(640.5, pixels, at, "x"); }).find("'640.5'"),
              std::string::npos);
    EXPECT_NE(Refusal([&] { ToInteger<int>(std::nan(""), pixels, at, "x"); }), "");
    EXPECT_NE(Refusal([&] { ToInteger<int>(HUGE_VAL, pixels, at, "x"); }), "");
    // Just past each end of a 64-bit range, where a double rounds.
    EXPECT_NE(Refusal([&] { ToInteger<std::int64_t>(9.3e18, {}, at, "seed"); }), "");
    EXPECT_NE(Refusal([&] { ToInteger<std::uint64_t>(-1.0, {}, at, "size"); }), "");
    EXPECT_EQ(Refusal([&] { ToInteger<int>(65536.0, pixels, at, "x"); }), "");
}

TEST(CheckedNumber, WholeNumbersInRangeComeThroughExactly) {
    const SourceLocation at{"f"};
    EXPECT_EQ(ToInteger<int>(640.0, {0, 8192}, at, "w"), 640);
    EXPECT_EQ(ToInteger<int>(-3.0, {}, at, "w"), -3);
    EXPECT_EQ(ParseInteger<int>("64", {}, at, "w"), 64);
    EXPECT_EQ(ParseInteger<int>("+64", {}, at, "w"), 64);
    EXPECT_EQ(ParseInteger<int>("64.0", {}, at, "w"), 64);
    EXPECT_EQ(ParseInteger<int>("1e3", {}, at, "w"), 1000);
    // Integers beyond a double's 53 bits are read from their digits, not through a double.
    EXPECT_EQ(ParseInteger<std::int64_t>("9007199254740993", {}, at, "seed"), 9007199254740993);
    EXPECT_EQ(ParseInteger<std::int64_t>("9223372036854775807", {}, at, "seed"),
              std::numeric_limits<std::int64_t>::max());
    EXPECT_NE(Refusal([&] { ParseInteger<std::int64_t>("9223372036854775808", {}, at, "s"); }), "");
    for (const char* bad : {"", "+", "12abc", "0x10", "1.5", "nan", "inf", " 3"})
        EXPECT_NE(Refusal([&] { ParseInteger<int>(bad, {}, at, "n"); }), "") << bad;
    EXPECT_NE(Refusal([&] { ParseInteger<int>("2147483648", {}, at, "n"); }), "");
    EXPECT_NE(Refusal([&] { ParseInteger<unsigned>("-1", {}, at, "n"); }).find("of 0 or more"),
              std::string::npos);
}

TEST(CheckedNumber, YamlListsAndKeysNameTheirPath) {
    const YamlValue v =
        YamlValue::LoadString("masks: [[0, 0, 64, 1.22222e122]]\nspp: 4.0\n", "tol.yaml");
    const std::string e = Refusal([&] { v["masks"].Items()[0].AsInts(4, {0, 65536}); });
    EXPECT_NE(e.find("tol.yaml:1:20: masks[0][3]: '1.22222e122' is not a whole number from 0 to "
                     "65536"),
              std::string::npos)
        << e;
    EXPECT_EQ(v["spp"].AsInt({1, 256}), 4);
    int spp = 0;
    EXPECT_NE(Refusal([&] {
                  v.Read("spp", spp, {8, 256});
              }).find("from 8 to 256"),
              std::string::npos);
}

TEST(CheckedNumber, JsonFloatsIntegersAndOthers) {
    const SourceLocation at{"db.bin: byte 20"};
    using nlohmann::json;
    EXPECT_EQ(JsonInteger<int>(json(12), {0}, at, "first"), 12);
    EXPECT_EQ(JsonInteger<int>(json(12.0), {0}, at, "first"), 12);
    EXPECT_EQ(JsonInteger<size_t>(json(std::uint64_t{1} << 40), {0}, at, "n"), size_t{1} << 40);
    EXPECT_NE(Refusal([&] {
                  JsonInteger<int>(json(1e300), {0}, at, "first");
              }).find("db.bin: byte 20: first: '1e+300' is not a whole number"),
              std::string::npos);
    EXPECT_NE(Refusal([&] { JsonInteger<size_t>(json(-4), {0}, at, "dimension"); }), "");
    EXPECT_NE(Refusal([&] { JsonInteger<int>(json(std::uint64_t{1} << 63), {}, at, "n"); }), "");
    EXPECT_NE(Refusal([&] { JsonInteger<int>(json("12"), {}, at, "n"); }), "");
    EXPECT_NE(Refusal([&] { JsonInteger<int>(json(nullptr), {}, at, "n"); }), "");
}

}  // namespace
}  // namespace mocapnav::core
