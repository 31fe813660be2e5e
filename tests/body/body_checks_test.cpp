// The interpenetration measure on hand-placed pieces: a thigh through a belly is a limb in a
// part, a thigh's root pressed on the belly at its own hip is a fold, and joined pieces count
// as neither.

#include <vector>

#include <gtest/gtest.h>

#include "body/body_checks.h"
#include "body/body_pieces.h"

namespace mocapnav::body {
namespace {

// Joints: 0 pelvis, 1 spine, 2 chest, 3 neck (the belly's piece, far up the chain), 4 hip,
// 5 knee, 6 ankle. The belly piece hangs off joint 3 so that it does not join the thigh.
const std::vector<int> kParents = {-1, 0, 1, 2, 0, 4, 5};

BodyPiece Piece(Region region, int joint, int from, int to, Eigen::Vector3d a, Eigen::Vector3d b,
                double ra, double rb) {
    BodyPiece p;
    p.region = region;
    p.joint = joint, p.from = from, p.to = to;
    p.a = a, p.b = b;
    p.radius_a = ra, p.radius_b = rb;
    return p;
}

const BodyPiece kBelly =
    Piece(Region::kTorso, 3, 3, 3, {0, 0.12, 0}, {0, 0.12, 0.3}, 0.1, 0.1);  // a column

TEST(Interpenetration, AThighThroughTheBellyIsALimbInAPart) {
    // The thigh runs from its hip at x = 0.3 through the column's axis.
    const BodyPiece thigh =
        Piece(Region::kThigh, 4, 4, 5, {0.3, 0.12, 0.1}, {-0.3, 0.12, 0.1}, 0.07, 0.05);
    const Interpenetration i = DeepestInterpenetration({kBelly, thigh}, kParents);
    EXPECT_GT(i.depth_m, 0.1);
    EXPECT_EQ(i.piece_a, 1);
    EXPECT_EQ(i.fold_m, 0);
}

TEST(Interpenetration, AThighsRootPressedOnTheBellyIsAFold) {
    // The thigh leaves its hip 0.15 m from the column's axis, away from it: only its root
    // sphere reaches into the column, by 0.1 + 0.07 - 0.15 = 2 cm.
    const BodyPiece thigh =
        Piece(Region::kThigh, 4, 4, 5, {0.15, 0.12, 0.1}, {0.55, 0.12, 0.1}, 0.07, 0.05);
    const Interpenetration i = DeepestInterpenetration({kBelly, thigh}, kParents);
    EXPECT_NEAR(i.fold_m, 0.02, 1e-9);
    EXPECT_EQ(i.depth_m, 0);
    // The same depth mid-shin is a limb in a part: a shin has no root at the trunk.
    BodyPiece shin = thigh;
    shin.region = Region::kShin;
    shin.joint = shin.from = 5, shin.to = 6;
    const Interpenetration s = DeepestInterpenetration({kBelly, shin}, kParents);
    EXPECT_NEAR(s.depth_m, 0.02, 1e-9);
    EXPECT_EQ(s.fold_m, 0);
}

TEST(Interpenetration, JoinedPiecesCountAsNeither) {
    // The same thigh against a trunk piece of its own pelvis: joined.
    BodyPiece pelvis = kBelly;
    pelvis.joint = pelvis.from = pelvis.to = 0;
    const BodyPiece thigh =
        Piece(Region::kThigh, 4, 4, 5, {0.3, 0.12, 0.1}, {-0.3, 0.12, 0.1}, 0.07, 0.05);
    const Interpenetration i = DeepestInterpenetration({pelvis, thigh}, kParents);
    EXPECT_EQ(i.depth_m, 0);
    EXPECT_EQ(i.fold_m, 0);
}

}  // namespace
}  // namespace mocapnav::body
