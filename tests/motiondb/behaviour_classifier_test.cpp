// The k-nearest-neighbour votes on made-up coordinates: one vote in all components against the
// two-stage vote (behaviour in the first components, then walk against run in all).

#include "motiondb/behaviour_classifier.h"

#include <gtest/gtest.h>

namespace mocapnav::motiondb {
namespace {

// Three walks, three runs and three bends in three coordinates. The first two place the bends
// apart from the gait; the third, of the largest spread, tells walk from run and puts the bends
// where the runs are, as the database's third component did with CMU 02_06's ducks.
struct Points {
    Eigen::MatrixXd xyz{9, 3};
    std::vector<std::string> labels{"walk", "walk", "walk", "run", "run",
                                    "run",  "bend", "bend", "bend"};
    Points() {
        xyz << 0.0, 0.0, -2.0,  //
            0.1, 0.0, -2.1,     //
            0.0, 0.1, -1.9,     //
            0.0, 0.0, 2.0,      //
            0.1, 0.1, 2.1,      //
            -0.1, 0.0, 1.9,     //
            1.0, 1.0, 3.5,      //
            1.1, 0.9, 3.6,      //
            0.9, 1.1, 3.4;
    }
};

TEST(TwoStageVote, TheBehaviourComesFromTheFirstComponentsAndTheGaitFromAll) {
    const Points p;
    // A held-out bend: near the bends in the first two coordinates, near the runs in the third.
    const Eigen::Vector3d bend(0.8, 0.8, 2.0);
    EXPECT_EQ(KnnVote(p.xyz, p.labels, bend, 3, 0).label, "run");
    EXPECT_EQ(TwoStageVote(p.xyz, p.labels, bend, 3, 0, 2).label, "bend");
    // Walk against run is voted in all three, among the gait examples only.
    EXPECT_EQ(TwoStageVote(p.xyz, p.labels, Eigen::Vector3d(0.05, 0.05, -1.8), 3, 0, 2).label,
              "walk");
    EXPECT_EQ(TwoStageVote(p.xyz, p.labels, Eigen::Vector3d(0.05, 0.05, 1.8), 3, 0, 2).label,
              "run");
    // The final vote gives the distance and the rejection, in all three coordinates.
    const Classification c = TwoStageVote(p.xyz, p.labels, bend, 3, 0, 2);
    EXPECT_NEAR(c.distance, (p.xyz.row(8).transpose() - bend).norm(), 1e-12);
    EXPECT_EQ(TwoStageVote(p.xyz, p.labels, bend, 3, 0.5, 2).label, "unknown");
    for (int n : c.neighbours) EXPECT_EQ(p.labels[static_cast<size_t>(n)], "bend");
}

TEST(TwoStageVote, NoFirstStageIsTheOneVoteAndAllowedLabelsAreKept) {
    const Points p;
    const Eigen::Vector3d bend(0.8, 0.8, 2.0);
    for (int first : {0, 3, 5})  // 0: off; all components or more: nothing to split
        EXPECT_EQ(TwoStageVote(p.xyz, p.labels, bend, 3, 0, first).label, "run") << first;
    EXPECT_EQ(TwoStageVote(p.xyz, p.labels, bend, 3, 0, 2, {"walk", "run"}).label, "run");
    EXPECT_EQ(TwoStageVote(p.xyz, p.labels, bend, 3, 0, 2, {"walk"}).label, "walk");
}

}  // namespace
}  // namespace mocapnav::motiondb
