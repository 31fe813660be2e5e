#pragma once
// Skin weights: each vertex follows the joints whose pieces it lies on, fading by distance,
// at most four of them and only joints near each other in the skeleton, so the inner thighs
// never follow the other leg. Each triangle takes the colour of its nearest piece.

#include "body/body_mesh.h"
#include "body/body_pieces.h"

namespace mocapnav::body {

// Fills mesh.weights and mesh.piece; `falloff_m`: a joint's weight falls by e over this
// distance beyond the nearest piece.
void AssignSkinWeights(const BodyPlan& plan, double falloff_m, BodyMesh& mesh);

}  // namespace mocapnav::body
