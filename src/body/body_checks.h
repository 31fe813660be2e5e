#pragma once
// Checks of a body and its motion: the mesh closed and 2-manifold; in every frame, its volume
// against the bind pose's (joints do not collapse), its lowest point against the floor, and
// how deep any limb goes into another part of the body.

#include <string>
#include <vector>

#include "body/skinned_body.h"
#include "mocap/clip.h"

namespace mocapnav::body {

struct MeshTopology {
    int boundary_edges = 0;      // edges of one triangle only
    int non_manifold_edges = 0;  // edges of three or more
    int misoriented_edges = 0;   // edges two triangles run the same way
    bool closed_manifold() const {
        return boundary_edges == 0 && non_manifold_edges == 0 && misoriented_edges == 0;
    }
};
MeshTopology CheckTopology(const std::vector<Eigen::Vector3i>& triangles);

// Enclosed volume (m^3) of a closed, outward-wound surface.
double MeshVolume(const std::vector<Eigen::Vector3f>& vertices,
                  const std::vector<Eigen::Vector3i>& triangles);

// The deepest a limb piece goes into a piece it does not join (m, 0 when none does): pieces
// whose joints are within two bones of each other, or that share a joint, are joined. Where
// a limb's root piece (a thigh, an upper arm) meets the trunk within its own radius of its
// joint, the overlap is the fold of a hip or a shoulder (a belly folded onto a thigh bent up
// to it), kept apart as `fold_m`: skin pressed on skin at the joint, not a limb through a part.
struct Interpenetration {
    double depth_m = 0;
    int piece_a = -1, piece_b = -1;
    double fold_m = 0;
    int fold_a = -1, fold_b = -1;
    void Keep(bool fold, double depth, int a, int b) {
        double& deepest = fold ? fold_m : depth_m;
        if (depth <= deepest) return;
        deepest = depth;
        (fold ? fold_a : piece_a) = a;
        (fold ? fold_b : piece_b) = b;
    }
};
Interpenetration DeepestInterpenetration(const std::vector<BodyPiece>& posed,
                                         const std::vector<int>& parents);
// Whether two pieces join (share a joint, are within two bones, or are the next part down one
// limb): their overlap is the body's own shape, not one part in another.
bool PiecesJoin(const BodyPiece& a, const BodyPiece& b, const std::vector<int>& parents);
// How deep two pieces overlap (m, negative: the gap between them), and where: the parameters
// along each piece's axis of the closest points.
double PieceOverlap(const BodyPiece& a, const BodyPiece& b, double* s = nullptr,
                    double* t = nullptr);

// A motion's body measures, over every frame.
struct BodyMotionCheck {
    int frames = 0;
    double interpenetration_max_m = 0;
    int interpenetration_frame = -1;
    std::string interpenetration_parts;  // "hand_left in thigh_right"
    double fold_max_m = 0;               // the deepest fold at a hip or a shoulder
    int fold_frame = -1;
    std::string fold_parts;
    double volume_deviation_max = 0;  // |volume / bind volume - 1|
    double lowest_point_m = 0;        // the lowest vertex of any frame (floor at 0)
    int lowest_frame = -1;
    std::string lowest_part;  // the part it belongs to ("foot_left")
};
BodyMotionCheck CheckBodyMotion(const SkinnedBody& body, const mocap::Clip& clip);

}  // namespace mocapnav::body
