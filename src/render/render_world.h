#pragma once
// The Embree scene of one scenario: a static part built once at high quality, and a dynamic
// part (the character, overlays that move) rebuilt cheaply every frame. Both are instanced
// into a two-entry top-level scene, so a frame's update touches only the few dozen moving
// primitives and never the static BVH.

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "render/embree_device.h"
#include "render/material.h"
#include "render/render_cache.h"
#include "render/shapes.h"

namespace mocapnav::render {

class RenderWorld {
  public:
    RenderWorld(std::shared_ptr<const EmbreeDevice> device, const StaticWorld& world);
    RenderWorld(const RenderWorld&) = delete;
    RenderWorld& operator=(const RenderWorld&) = delete;

    // Replaces the moving shapes and recommits (capsules become Embree round linear curves,
    // spheres sphere points, meshes one triangle mesh refitted while its topology stays).
    // Returns the seconds it took.
    double SetDynamic(const DynamicShapes& shapes);

    RTCScene scene() const { return top_.get(); }
    // The two parts alone: the cached renderer traces the character's rays against the
    // moving part only and checks the static part where both could occlude.
    RTCScene static_scene() const { return static_.get(); }
    RTCScene dynamic_scene() const { return dynamic_.get(); }
    // Bounds of everything that moves this frame (empty when nothing does).
    const Eigen::AlignedBox3f& dynamic_bounds() const { return dynamic_bounds_; }
    const StaticWorld& static_world() const { return world_; }
    // What the cached renderer keeps between frames of this world (its static lighting).
    RenderCache& cache() const { return cache_; }
    const EmbreeDevice& device() const { return *device_; }

    // Albedo at a hit: instance (0 static, 1 dynamic), geometry, primitive and hit point.
    // `footprint_m`: the width of floor one pixel covers there; the checkerboard is
    // box-filtered over it, so it stays readable far away without moire (0: point sampled).
    Rgb Albedo(unsigned instance, unsigned geometry, unsigned primitive, const Eigen::Vector3f& p,
               float footprint_m = 0) const;
    // The interpolated vertex normal at a hit (barycentrics u, v) of a moving mesh; none for
    // other surfaces, which shade with their geometric normal.
    std::optional<Eigen::Vector3f> ShadingNormal(unsigned instance, unsigned geometry,
                                                 unsigned primitive, float u, float v) const;

    // Whether a hit's surface may be cut away to show the character (the obstacles).
    bool Cuttable(unsigned instance, unsigned geometry) const {
        return instance == kStaticInstance && geometry >= 1 &&
               geometry - 1 < world_.meshes.size() && world_.meshes[geometry - 1].cutaway;
    }
    // Bounds of the obstacles and overlays (not the plain ground around the floor).
    const Eigen::AlignedBox3f& static_bounds() const { return static_bounds_; }
    double static_build_s() const { return static_build_s_; }

    static constexpr unsigned kStaticInstance = 0, kDynamicInstance = 1;

  private:
    void AttachOrUpdate(GeometryHandle& geometry, unsigned id, RTCGeometryType type, size_t count,
                        size_t& capacity);
    void Detach(GeometryHandle& geometry, unsigned id, size_t& capacity);
    void UpdateCapsules(const std::vector<Capsule>& capsules);
    void UpdateSpheres(const std::vector<Sphere>& spheres);
    void UpdateMeshes(const std::vector<DynamicMesh>& meshes);

    std::shared_ptr<const EmbreeDevice> device_;
    StaticWorld world_;
    SceneHandle static_, dynamic_, top_;
    GeometryHandle dynamic_instance_;
    GeometryHandle capsules_, spheres_, mesh_;
    size_t capsule_capacity_ = 0, sphere_capacity_ = 0, mesh_capacity_ = 0;
    std::vector<Rgb> capsule_colors_, sphere_colors_, mesh_colors_;
    std::vector<Eigen::Vector3i> mesh_triangles_, previous_triangles_;  // this frame's, the last
    std::vector<Eigen::Vector3f> mesh_normals_;
    std::vector<MeshCreases> creases_;  // per mesh (empty for those without edge wear)
    Eigen::AlignedBox3f static_bounds_, dynamic_bounds_;
    double static_build_s_ = 0;
    mutable RenderCache cache_;
};

}  // namespace mocapnav::render
