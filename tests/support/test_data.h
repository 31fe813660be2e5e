#pragma once
// Helpers shared by the test executables: where the shared data is, scratch folders.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace mocapnav::testing {

// The shared CMU folder ($MOCAPNAV_MOCAP, else the project's data/cmu), or empty when absent.
std::filesystem::path SharedCmuDir();
// The shared extra folder ($MOCAPNAV_EXTRA, else beside the CMU folder), or empty.
std::filesystem::path SharedExtraDir();
// True when MOCAPNAV_REQUIRE_DATA=1 (ci/test sets it): missing data is then a failure.
bool DataRequired();
// A fresh empty scratch folder for one test.
std::filesystem::path ScratchDir(const std::string& name);

}  // namespace mocapnav::testing

// Skips the test when the shared clips are absent, unless ci/test requires them.
#define MOCAPNAV_NEED_SHARED_DATA()                                                         \
    do {                                                                                    \
        if (::mocapnav::testing::SharedCmuDir().empty()) {                                  \
            if (::mocapnav::testing::DataRequired()) FAIL() << "shared mocap data missing"; \
            GTEST_SKIP() << "shared mocap data not found (set MOCAPNAV_MOCAP)";             \
        }                                                                                   \
    } while (false)
