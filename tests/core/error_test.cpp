#include "core/error.h"

#include <gtest/gtest.h>

namespace mocapnav::core {
namespace {

TEST(InputError, FormatsFileLineColumn) {
    const InputError e({"scene.yaml", 12, 5}, "unknown key");
    EXPECT_STREQ(e.what(), "scene.yaml:12:5: unknown key");
    EXPECT_EQ(e.where().line, 12);
    EXPECT_EQ(InputError({"a.bvh", 3}, "x").what(), std::string("a.bvh:3: x"));
}

TEST(Check, ThrowsInternalErrorWithCodeLocation) {
    try {
        MOCAPNAV_CHECK(1 + 1 == 3, "arithmetic");
        FAIL();
    } catch (const InternalError& e) {
        EXPECT_NE(std::string(e.what()).find("error_test.cpp"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("arithmetic"), std::string::npos);
    }
}

}  // namespace
}  // namespace mocapnav::core
