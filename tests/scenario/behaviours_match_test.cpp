#include "scenario/scenario_metrics.h"

#include <gtest/gtest.h>

namespace mocapnav::scenario {
namespace {

using Labels = std::vector<std::string>;

TEST(BehavioursMatch, TheSameSequenceMatchesAndAnotherDoesNot) {
    EXPECT_TRUE(BehavioursMatch({"walk", "jump", "walk"}, {"walk", "jump", "walk"}));
    EXPECT_FALSE(BehavioursMatch({"walk", "bend", "walk"}, {"walk", "jump", "walk"}));
    EXPECT_FALSE(BehavioursMatch({"walk", "run", "walk"}, {"walk", "jump", "walk"}));
    EXPECT_FALSE(BehavioursMatch({}, {}));  // nothing expected: nothing to match
}

// Standing up from a crawl into a jump's run-up: the walk between them may be missing.
TEST(BehavioursMatch, AWalkBetweenTwoEventsMayBeMissing) {
    const Labels expected = {"walk", "crawl", "walk", "jump", "walk"};
    EXPECT_TRUE(BehavioursMatch({"walk", "crawl", "jump", "walk"}, expected));
    EXPECT_TRUE(BehavioursMatch({"walk", "crawl", "walk", "jump", "walk"}, expected));
}

// An event is never dropped, and the walks at the ends stay.
TEST(BehavioursMatch, AnEventOrAnEndWalkMayNotBeMissing) {
    EXPECT_FALSE(
        BehavioursMatch({"walk", "crawl", "walk"}, {"walk", "crawl", "walk", "jump", "walk"}));
    EXPECT_FALSE(BehavioursMatch({"walk", "jump"}, {"walk", "jump", "walk"}));
    EXPECT_FALSE(BehavioursMatch({"jump", "walk"}, {"walk", "jump", "walk"}));
    EXPECT_FALSE(
        BehavioursMatch({"walk", "jump", "walk"}, {"walk", "jump", "walk", "jump", "walk"}));
}

// Lowerings close together are one: a crawl under both when either is a crawl.
TEST(BehavioursMatch, LoweringsInARowMayBeOne) {
    EXPECT_TRUE(BehavioursMatch({"walk", "crawl", "walk"},
                                {"walk", "crawl", "walk", "crawl", "walk", "crawl", "walk"}));
    EXPECT_TRUE(
        BehavioursMatch({"walk", "crawl", "walk"}, {"walk", "bend", "walk", "crawl", "walk"}));
    EXPECT_TRUE(
        BehavioursMatch({"walk", "bend", "walk"}, {"walk", "bend", "walk", "bend", "walk"}));
    // A bend cannot stand for a crawl, nor one lowering for a rise among them.
    EXPECT_FALSE(
        BehavioursMatch({"walk", "bend", "walk"}, {"walk", "crawl", "walk", "crawl", "walk"}));
    EXPECT_FALSE(BehavioursMatch({"walk", "crawl", "walk"},
                                 {"walk", "crawl", "walk", "jump", "walk", "crawl", "walk"}));
    EXPECT_TRUE(BehavioursMatch({"walk", "crawl", "walk", "jump", "walk"},
                                {"walk", "crawl", "walk", "bend", "walk", "jump", "walk"}));
}

}  // namespace
}  // namespace mocapnav::scenario
