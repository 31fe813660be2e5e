// The k-nearest-neighbour votes on made-up coordinates: one vote in all components against the
// two-stage vote (behaviour in the first components, then walk against run in all).

#include "motiondb/behaviour_classifier.h"

#include <gtest/gtest.h>

#include <cmath>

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

// A height vector of m = 100 whose pelvis row bobs by `bob` m about 0.95 m, the others flat.
Eigen::VectorXd Bobbing(double bob, int cycles) {
    const int m = 100;
    Eigen::VectorXd v = Eigen::VectorXd::Constant(kNumPoints * m, 0.5);
    for (int t = 0; t < m; ++t)
        v(static_cast<int>(ObservedPoint::kPelvis) * m + t) =
            0.95 + 0.5 * bob * std::sin(2 * M_PI * cycles * t / m);
    return v;
}

TEST(PelvisExcursion, IsThePelvisRowsRange) {
    EXPECT_NEAR(PelvisExcursion(Bobbing(0.12, 3)), 0.12, 2e-3);
    EXPECT_NEAR(PelvisExcursion(Bobbing(0.0, 3)), 0.0, 1e-12);
    EXPECT_EQ(PelvisExcursion(Eigen::VectorXd()), 0.0);
}

// Walks bob 2-7 cm, runs 9-18 cm: the query goes with its nearest in excursion.
TEST(GaitByExcursion, AWideBobIsARunAndANarrowOneAWalk) {
    const std::vector<double> bob = {0.02, 0.04, 0.05, 0.07, 0.09, 0.12, 0.15, 0.18};
    const std::vector<std::string> labels = {"walk", "walk", "walk", "walk",
                                             "run",  "run",  "run",  "run"};
    EXPECT_EQ(GaitByExcursion(bob, labels, 0.03, 3), "walk");
    EXPECT_EQ(GaitByExcursion(bob, labels, 0.14, 3), "run");
    EXPECT_EQ(GaitByExcursion(bob, labels, 0.0, 3), "walk");  // a planned path's flat pelvis
}

// Applied only to a gait, and only where both walk and run are allowed.
TEST(WithGaitByExcursion, ChangesOnlyAGaitAndKeepsWhatIsNotAllowed) {
    std::vector<MotionExample> examples;
    for (const auto& [label, bob] : std::vector<std::pair<std::string, double>>{
             {"walk", 0.03}, {"walk", 0.05}, {"run", 0.12}, {"run", 0.15}, {"jump", 0.4}}) {
        MotionExample e;
        e.label = label;
        e.height_vector = Bobbing(bob, 3);
        examples.push_back(e);
    }
    const GaitExcursions gait = GaitExcursions::Of(examples);
    ASSERT_EQ(gait.labels.size(), 4u);  // the jump is no gait example
    Classification walk;
    walk.label = "walk";
    EXPECT_EQ(WithGaitByExcursion(walk, Bobbing(0.14, 3), gait, 1).label, "run");
    EXPECT_EQ(WithGaitByExcursion(walk, Bobbing(0.14, 3), gait, 1, {"walk"}).label, "walk");
    Classification jump;
    jump.label = "jump";
    EXPECT_EQ(WithGaitByExcursion(jump, Bobbing(0.14, 3), gait, 1).label, "jump");
    // Without a run to compare with, the vote stands.
    examples.erase(examples.begin() + 2, examples.begin() + 4);
    EXPECT_EQ(WithGaitByExcursion(walk, Bobbing(0.14, 3), GaitExcursions::Of(examples), 1).label,
              "walk");
}

}  // namespace
}  // namespace mocapnav::motiondb
