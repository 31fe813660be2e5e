// The batch's progress on a terminal: every scenario of a small batch, and for a large one
// how many have finished and the running ones, so 10,000 scenarios do not flood the screen.

#include <gtest/gtest.h>

#include <fmt/format.h>

#include "batch/progress.h"

namespace mocapnav::batch {
namespace {

std::vector<std::string> Names(size_t n) {
    std::vector<std::string> names;
    for (size_t i = 0; i < n; ++i) names.push_back(fmt::format("walls-{:04d}", i));
    return names;
}

TEST(BatchProgress, ASmallBatchShowsEveryScenario) {
    BatchProgress p(Names(3), false);
    p.Started(0);
    p.Finished(0, "ok", 0.1);
    p.Started(1);
    const auto lines = p.Lines(0);
    ASSERT_EQ(lines.size(), 3u);
    EXPECT_NE(lines[0].find("walls-0000"), std::string::npos);
    EXPECT_NE(lines[0].find("ok"), std::string::npos);
    EXPECT_NE(lines[2].find("waiting"), std::string::npos);
}

TEST(BatchProgress, ALargeBatchShowsHowFarItIsAndTheRunningOnes) {
    const size_t n = BatchProgress::kRowsShown * 500;
    BatchProgress p(Names(n), false);
    for (int i = 0; i < 7; ++i) {
        p.Started(i);
        p.Finished(i, "ok", 0.1);
    }
    p.Started(7);
    p.Started(8);
    const auto lines = p.Lines(0);
    ASSERT_EQ(lines.size(), 3u);
    EXPECT_NE(lines[0].find(fmt::format("7 of {} scenarios finished", n)), std::string::npos)
        << lines[0];
    EXPECT_NE(lines[1].find("walls-0007"), std::string::npos);
    EXPECT_NE(lines[2].find("walls-0008"), std::string::npos);
}

}  // namespace
}  // namespace mocapnav::batch
