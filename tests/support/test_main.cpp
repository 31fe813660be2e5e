// The tests' main(). As gtest_main, plus one rule: a test suite whose SetUpTestSuite failed
// stops the run with exit status 1 before its first test starts. gtest would report those
// tests as "[  SKIPPED ]", which ctest's gtest_discover_tests counts as skipped, so a broken
// fixture would pass CI unseen.

#include <cstdio>
#include <cstdlib>

#include <gtest/gtest.h>

namespace {

class FailedSuiteSetUpStops : public ::testing::EmptyTestEventListener {
    void OnTestStart(const ::testing::TestInfo& test) override {
        const ::testing::TestSuite* suite =
            ::testing::UnitTest::GetInstance()->current_test_suite();
        if (!suite || !suite->ad_hoc_test_result().Failed()) return;
        std::fprintf(stderr, "error: %s's SetUpTestSuite failed (see above), so %s.%s cannot run\n",
                     suite->name(), test.test_suite_name(), test.name());
        std::fflush(stdout);
        std::fflush(stderr);
        std::_Exit(1);
    }
};

}  // namespace

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    ::testing::UnitTest::GetInstance()->listeners().Append(new FailedSuiteSetUpStops);
    return RUN_ALL_TESTS();
}
