#pragma once
// Obstacle materials: the albedo of a painted solid at a hit point. Two cues make a box read
// as a solid block rather than a flat cut-out: a fine grain fixed in space (value-noise fBm,
// so it does not swim as the camera moves), and lighter worn bands along its creases, where
// two faces meet at an angle (not along the diagonal that splits a face into triangles).
// Both are filtered over the pixel's footprint, so they fade to the mean colour rather than
// alias far away.

#include <vector>

#include <Eigen/Geometry>

#include "render/shapes.h"

namespace mocapnav::render {

// The creases of a mesh: per triangle, its edges whose neighbour across them turns by more
// than about 18 degrees (or that have none).
class MeshCreases {
  public:
    MeshCreases() = default;
    explicit MeshCreases(const Mesh& mesh);
    // Distance from p (on triangle `t`) to the nearest crease of that triangle; a large
    // value when it has none.
    float Distance(unsigned t, const Eigen::Vector3f& p) const;
    bool IsCrease(unsigned t, int edge) const { return t < mask_.size() && (mask_[t] >> edge) & 1; }

  private:
    struct Edge {
        Eigen::Vector3f a, d;  // start, and the vector to the end
    };
    std::vector<unsigned char> mask_;  // bit e: edge e (vertices e, e+1) is a crease
    std::vector<std::vector<Edge>> edges_;
};

// The albedo of `base` under `material` at p on triangle `t`; `footprint_m` is the width one
// pixel covers there (0: point sampled).
Rgb MaterialAlbedo(const Rgb& base, const Material& material, const MeshCreases& creases,
                   unsigned t, const Eigen::Vector3f& p, float footprint_m);

// Value-noise fBm in [-1, 1] with `octaves` octaves from feature size `scale_m`, each octave
// faded out as it falls under two footprints (exposed for its tests).
float GrainNoise(const Eigen::Vector3f& p, float scale_m, float footprint_m, int octaves = 3);

}  // namespace mocapnav::render
