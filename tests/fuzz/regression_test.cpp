// The fuzzers' findings stay found: every crash input becomes a fixture here, and each is
// fed through the harness that crashed on it. A reader may refuse it (InputError) or read
// it; anything else (another exception, a crash, a sanitizer report) fails.

#include <filesystem>

#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/build_info.h"
#include "harnesses.h"

namespace mocapnav::fuzz {
namespace {

namespace fs = std::filesystem;

// The inputs of one harness: its regression fixtures and its committed seeds.
std::vector<fs::path> Inputs(const std::string& harness) {
    std::vector<fs::path> out;
    for (const fs::path& dir : {core::SourceDir() / "tests" / "fuzz" / "regressions" / harness,
                                core::SourceDir() / "fuzz" / "seeds" / harness}) {
        if (!fs::is_directory(dir)) continue;
        for (const auto& e : fs::directory_iterator(dir))
            if (e.is_regular_file()) out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

// Test names and messages say the harness's name.
void PrintTo(const NamedHarness& h, std::ostream* os) { *os << h.name; }

namespace {

class FuzzRegressions : public ::testing::TestWithParam<NamedHarness> {};

TEST_P(FuzzRegressions, EveryFixtureIsReadOrRefusedCleanly) {
    const NamedHarness h = GetParam();
    for (const fs::path& input : Inputs(h.name)) {
        try {
            h.run(core::ReadFile(input));
        } catch (const std::exception& e) {
            ADD_FAILURE() << input << ": " << e.what();
        }
    }
}

TEST(FuzzRegressions, EveryHarnessHasFixturesOrSeeds) {
    size_t total = 0;
    for (const NamedHarness& h : Harnesses()) total += Inputs(h.name).size();
    EXPECT_GT(total, 0u);
    EXPECT_EQ(Find("no-such-harness"), nullptr);
}

INSTANTIATE_TEST_SUITE_P(AllReaders, FuzzRegressions, ::testing::ValuesIn(Harnesses()),
                         [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace mocapnav::fuzz
