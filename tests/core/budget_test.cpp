// The planning budget: what runs out, and that nothing does outside the budget's scope.

#include "core/budget.h"

#include <chrono>
#include <cstring>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace mocapnav::core {
namespace {

TEST(Budget, TimeRunsOutAfterItsSeconds) {
    {
        const BudgetScope budget(0.05, 0);
        EXPECT_EQ(BudgetSpent(), Budget::kLeft);
        std::this_thread::sleep_for(std::chrono::milliseconds(80));
        EXPECT_EQ(BudgetSpent(), Budget::kTime);
        EXPECT_TRUE(StopRequested());
    }
    EXPECT_EQ(BudgetSpent(), Budget::kLeft) << "no budget outside its scope";
    EXPECT_FALSE(StopRequested());
}

TEST(Budget, MemoryRunsOutWhenTheResidentSetGrowsPastIt) {
    ASSERT_GT(ResidentMegabytes(), 0) << "/proc/self/statm is readable on Linux";
    const BudgetScope budget(0, 32);
    std::vector<char> small(8u << 20);
    std::memset(small.data(), 1, small.size());  // touched: resident
    std::this_thread::sleep_for(std::chrono::milliseconds(15));
    EXPECT_EQ(BudgetSpent(), Budget::kLeft) << "8 MB of 32";
    std::vector<char> large(64u << 20);
    std::memset(large.data(), 1, large.size());
    std::this_thread::sleep_for(std::chrono::milliseconds(15));  // past the 10 ms between reads
    EXPECT_EQ(BudgetSpent(), Budget::kMemory);
    large.clear();
    large.shrink_to_fit();
    EXPECT_EQ(BudgetSpent(), Budget::kMemory) << "once run out, it stays run out";
}

TEST(Budget, NoLimitsNeverRunOut) {
    const BudgetScope budget(0, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(15));
    EXPECT_EQ(BudgetSpent(), Budget::kLeft);
}

}  // namespace
}  // namespace mocapnav::core
