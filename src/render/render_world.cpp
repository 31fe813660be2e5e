#include "render/render_world.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/stage.h"

namespace mocapnav::render {
namespace {

constexpr unsigned kFloorGeometry = 0;  // static scene: 0 floor, 1.. meshes
// The dynamic scene's geometries.
constexpr unsigned kCapsuleGeometry = 0, kSphereGeometry = 1, kMeshGeometry = 2;

void AddTriangles(RTCDevice device, RTCScene scene, const std::vector<Eigen::Vector3f>& vertices,
                  const std::vector<Eigen::Vector3i>& triangles, unsigned id) {
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), vertices.size()));
    auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), triangles.size()));
    if (!v || !t) {
        rtcReleaseGeometry(g);
        return;  // the device recorded why; the caller checks
    }
    for (size_t i = 0; i < vertices.size(); ++i) {
        for (int k = 0; k < 3; ++k) v[3 * i + static_cast<size_t>(k)] = vertices[i][k];
    }
    for (size_t i = 0; i < triangles.size(); ++i) {
        for (int k = 0; k < 3; ++k)
            t[3 * i + static_cast<size_t>(k)] = static_cast<unsigned>(triangles[i][k]);
    }
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(scene, g, id);
    rtcReleaseGeometry(g);
}

void SetIdentityTransform(RTCGeometry instance) {
    const float identity[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
    rtcSetGeometryTransform(instance, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, identity);
}

}  // namespace

RenderWorld::RenderWorld(std::shared_ptr<const EmbreeDevice> device, const StaticWorld& world)
    : device_(std::move(device)), world_(world) {
    const core::Stopwatch watch;
    RTCDevice d = device_->get();
    static_ = SceneHandle(rtcNewScene(d));
    rtcSetSceneBuildQuality(static_.get(), RTC_BUILD_QUALITY_HIGH);
    // The floor: one quad spanning the walkable floor plus a plain margin around it.
    const float m = world.ground_margin_m;
    const Eigen::Vector2f lo = world.floor_min.array() - m, hi = world.floor_max.array() + m;
    AddTriangles(
        d, static_.get(),
        {{lo.x(), lo.y(), 0}, {hi.x(), lo.y(), 0}, {hi.x(), hi.y(), 0}, {lo.x(), hi.y(), 0}},
        {{0, 1, 2}, {0, 2, 3}}, kFloorGeometry);
    static_bounds_.extend(Eigen::Vector3f(world.floor_min.x(), world.floor_min.y(), 0));
    static_bounds_.extend(Eigen::Vector3f(world.floor_max.x(), world.floor_max.y(), 0));
    for (size_t i = 0; i < world.meshes.size(); ++i) {
        const Mesh& mesh = world.meshes[i];
        if (mesh.triangles.empty()) continue;
        if (!mesh.triangle_colors.empty() && mesh.triangle_colors.size() != mesh.triangles.size())
            throw core::InternalError("render: a mesh's per-triangle colours do not match it");
        AddTriangles(d, static_.get(), mesh.vertices, mesh.triangles, static_cast<unsigned>(i + 1));
        if (mesh.material.edge_wear > 0) {
            creases_.resize(world.meshes.size());
            creases_[i] = MeshCreases(mesh);
        }
        for (const auto& v : mesh.vertices) static_bounds_.extend(v);
    }
    rtcCommitScene(static_.get());
    device_->Check("building the static scene");

    dynamic_ = SceneHandle(rtcNewScene(d));
    // Rebuilt every frame: a fast build beats a better tree for a few dozen primitives.
    rtcSetSceneBuildQuality(dynamic_.get(), RTC_BUILD_QUALITY_LOW);
    rtcSetSceneFlags(dynamic_.get(), RTC_SCENE_FLAG_DYNAMIC);
    rtcCommitScene(dynamic_.get());

    top_ = SceneHandle(rtcNewScene(d));
    RTCGeometry s = rtcNewGeometry(d, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(s, static_.get());
    SetIdentityTransform(s);
    rtcCommitGeometry(s);
    rtcAttachGeometryByID(top_.get(), s, kStaticInstance);
    rtcReleaseGeometry(s);
    dynamic_instance_ = GeometryHandle(rtcNewGeometry(d, RTC_GEOMETRY_TYPE_INSTANCE));
    rtcSetGeometryInstancedScene(dynamic_instance_.get(), dynamic_.get());
    SetIdentityTransform(dynamic_instance_.get());
    rtcCommitGeometry(dynamic_instance_.get());
    rtcAttachGeometryByID(top_.get(), dynamic_instance_.get(), kDynamicInstance);
    rtcCommitScene(top_.get());
    device_->Check("building the top-level scene");
    static_build_s_ = watch.Elapsed();
}

void RenderWorld::AttachOrUpdate(GeometryHandle& geometry, unsigned id, RTCGeometryType type,
                                 size_t count, size_t& capacity) {
    // A new geometry only when the primitive count changes; otherwise its buffers are
    // rewritten in place.
    if (geometry.get() && capacity == count) return;
    if (geometry.get()) rtcDetachGeometry(dynamic_.get(), id);
    geometry = GeometryHandle(rtcNewGeometry(device_->get(), type));
    const size_t vertices = type == RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE ? 2 * count : count;
    rtcSetNewGeometryBuffer(geometry.get(), RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                            4 * sizeof(float), vertices);
    if (type == RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE) {
        auto* index = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
            geometry.get(), RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT, sizeof(unsigned), count));
        for (size_t i = 0; i < count && index; ++i) index[i] = static_cast<unsigned>(2 * i);
    }
    rtcAttachGeometryByID(dynamic_.get(), geometry.get(), id);
    capacity = count;
}

namespace {

// A NaN or infinite primitive would reach Embree's BVH builder and every ray near it.
void CheckFinite(const DynamicShapes& shapes) {
    for (const auto& c : shapes.capsules) {
        if (!c.a.allFinite() || !c.b.allFinite() || !std::isfinite(c.radius_a) ||
            !std::isfinite(c.radius_b))
            throw core::InputError("the character's pose holds a NaN or infinite capsule");
    }
    for (const auto& s : shapes.spheres) {
        if (!s.center.allFinite() || !std::isfinite(s.radius))
            throw core::InputError("the character's pose holds a NaN or infinite sphere");
    }
    for (const auto& m : shapes.meshes) {
        for (const auto& v : m.vertices) {
            if (!v.allFinite())
                throw core::InputError("the character's pose holds a NaN or infinite vertex");
        }
        if (m.normals.size() != m.vertices.size() || m.triangle_colors.size() != m.triangles.size())
            throw core::InternalError("render: a moving mesh's normals or colours do not match it");
    }
}

Eigen::AlignedBox3f Bounds(const DynamicShapes& shapes) {
    Eigen::AlignedBox3f box;
    for (const auto& c : shapes.capsules) {
        const Eigen::Vector3f r = Eigen::Vector3f::Constant(std::max(c.radius_a, c.radius_b));
        box.extend(c.a - r).extend(c.a + r).extend(c.b - r).extend(c.b + r);
    }
    for (const auto& s : shapes.spheres) {
        const Eigen::Vector3f r = Eigen::Vector3f::Constant(s.radius);
        box.extend(s.center - r).extend(s.center + r);
    }
    for (const auto& m : shapes.meshes) {
        for (const auto& v : m.vertices) box.extend(v);
    }
    return box;
}

}  // namespace

void RenderWorld::Detach(GeometryHandle& geometry, unsigned id, size_t& capacity) {
    if (!geometry.get()) return;
    rtcDetachGeometry(dynamic_.get(), id);
    geometry.Reset();
    capacity = 0;
}

void RenderWorld::UpdateCapsules(const std::vector<Capsule>& capsules) {
    const size_t n = capsules.size();
    if (n == 0) return Detach(capsules_, kCapsuleGeometry, capsule_capacity_);
    AttachOrUpdate(capsules_, kCapsuleGeometry, RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE, n,
                   capsule_capacity_);
    auto* v =
        static_cast<float*>(rtcGetGeometryBufferData(capsules_.get(), RTC_BUFFER_TYPE_VERTEX, 0));
    capsule_colors_.resize(n);
    for (size_t i = 0; i < n && v; ++i) {
        const Capsule& c = capsules[i];
        float* a = v + 8 * i;
        a[0] = c.a.x(), a[1] = c.a.y(), a[2] = c.a.z(), a[3] = c.radius_a;
        a[4] = c.b.x(), a[5] = c.b.y(), a[6] = c.b.z(), a[7] = c.radius_b;
        capsule_colors_[i] = c.color;
    }
    rtcUpdateGeometryBuffer(capsules_.get(), RTC_BUFFER_TYPE_VERTEX, 0);
    rtcCommitGeometry(capsules_.get());
}

void RenderWorld::UpdateSpheres(const std::vector<Sphere>& spheres) {
    const size_t n = spheres.size();
    if (n == 0) return Detach(spheres_, kSphereGeometry, sphere_capacity_);
    AttachOrUpdate(spheres_, kSphereGeometry, RTC_GEOMETRY_TYPE_SPHERE_POINT, n, sphere_capacity_);
    auto* v =
        static_cast<float*>(rtcGetGeometryBufferData(spheres_.get(), RTC_BUFFER_TYPE_VERTEX, 0));
    sphere_colors_.resize(n);
    for (size_t i = 0; i < n && v; ++i) {
        const Sphere& s = spheres[i];
        float* a = v + 4 * i;
        a[0] = s.center.x(), a[1] = s.center.y(), a[2] = s.center.z(), a[3] = s.radius;
        sphere_colors_[i] = s.color;
    }
    rtcUpdateGeometryBuffer(spheres_.get(), RTC_BUFFER_TYPE_VERTEX, 0);
    rtcCommitGeometry(spheres_.get());
}

void RenderWorld::UpdateMeshes(const std::vector<DynamicMesh>& meshes) {
    // All moving meshes as one geometry. The same topology as last frame (the body posed
    // again) only moves the vertices, and Embree refits the mesh's tree instead of rebuilding.
    size_t nv = 0, nt = 0;
    for (const DynamicMesh& m : meshes) nv += m.vertices.size(), nt += m.triangles.size();
    if (nt == 0) return Detach(mesh_, kMeshGeometry, mesh_capacity_);
    const size_t previous_vertices = mesh_normals_.size();
    previous_triangles_.swap(mesh_triangles_);  // both keep their storage from frame to frame
    mesh_triangles_.clear();
    mesh_normals_.clear();
    mesh_colors_.clear();
    for (const DynamicMesh& m : meshes) {
        const int base = static_cast<int>(mesh_normals_.size());
        for (const Eigen::Vector3i& t : m.triangles)
            mesh_triangles_.push_back(t + Eigen::Vector3i::Constant(base));
        mesh_normals_.insert(mesh_normals_.end(), m.normals.begin(), m.normals.end());
        mesh_colors_.insert(mesh_colors_.end(), m.triangle_colors.begin(), m.triangle_colors.end());
    }
    const bool same =
        mesh_.get() && previous_vertices == nv && previous_triangles_ == mesh_triangles_;
    if (!same) {
        if (mesh_.get()) rtcDetachGeometry(dynamic_.get(), kMeshGeometry);
        mesh_ = GeometryHandle(rtcNewGeometry(device_->get(), RTC_GEOMETRY_TYPE_TRIANGLE));
        rtcSetGeometryBuildQuality(mesh_.get(), RTC_BUILD_QUALITY_REFIT);
        rtcSetNewGeometryBuffer(mesh_.get(), RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), nv);
        auto* index = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
            mesh_.get(), RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), nt));
        for (size_t i = 0; i < nt && index; ++i) {
            for (int k = 0; k < 3; ++k)
                index[3 * i + static_cast<size_t>(k)] =
                    static_cast<unsigned>(mesh_triangles_[i][k]);
        }
        rtcAttachGeometryByID(dynamic_.get(), mesh_.get(), kMeshGeometry);
        mesh_capacity_ = nt;
    }
    auto* v = static_cast<float*>(rtcGetGeometryBufferData(mesh_.get(), RTC_BUFFER_TYPE_VERTEX, 0));
    size_t i = 0;
    for (const DynamicMesh& m : meshes) {
        for (const Eigen::Vector3f& p : m.vertices) {
            if (v) v[3 * i] = p.x(), v[3 * i + 1] = p.y(), v[3 * i + 2] = p.z();
            ++i;
        }
    }
    rtcUpdateGeometryBuffer(mesh_.get(), RTC_BUFFER_TYPE_VERTEX, 0);
    rtcCommitGeometry(mesh_.get());
}

double RenderWorld::SetDynamic(const DynamicShapes& shapes) {
    const core::Stopwatch watch;
    CheckFinite(shapes);
    dynamic_bounds_ = Bounds(shapes);
    // Empty kinds are detached: Embree geometries may not have zero primitives.
    UpdateCapsules(shapes.capsules);
    UpdateSpheres(shapes.spheres);
    UpdateMeshes(shapes.meshes);
    rtcCommitScene(dynamic_.get());
    rtcCommitGeometry(dynamic_instance_.get());
    rtcCommitScene(top_.get());
    device_->Check("updating the moving shapes");
    return watch.Elapsed();
}

std::optional<Eigen::Vector3f> RenderWorld::ShadingNormal(unsigned instance, unsigned geometry,
                                                          unsigned primitive, float u,
                                                          float v) const {
    if (instance != kDynamicInstance || geometry != kMeshGeometry ||
        primitive >= mesh_triangles_.size())
        return std::nullopt;
    const Eigen::Vector3i& t = mesh_triangles_[primitive];
    const Eigen::Vector3f n = (1 - u - v) * mesh_normals_[static_cast<size_t>(t[0])] +
                              u * mesh_normals_[static_cast<size_t>(t[1])] +
                              v * mesh_normals_[static_cast<size_t>(t[2])];
    const float len = n.norm();
    if (!(len > 1e-12f) || !std::isfinite(len)) return std::nullopt;
    return Eigen::Vector3f(n / len);
}

namespace {

// The share of the dark colour in a checkerboard of unit cells box-filtered over a square of
// side w around (x, y): the integral of the square wave is a triangle wave (after I. Quilez,
// "filtering the checkerboard pattern").
float FilteredChecker(float x, float y, float w) {
    const auto tri = [](float v) { return std::abs(v * 0.5f - std::floor(v * 0.5f) - 0.5f); };
    const float ix = 2 * (tri(x - 0.5f * w) - tri(x + 0.5f * w)) / w;
    const float iy = 2 * (tri(y - 0.5f * w) - tri(y + 0.5f * w)) / w;
    return 0.5f - 0.5f * ix * iy;
}

}  // namespace

Rgb RenderWorld::Albedo(unsigned instance, unsigned geometry, unsigned primitive,
                        const Eigen::Vector3f& p, float footprint_m) const {
    if (instance == kDynamicInstance) {
        const auto& colors = geometry == kCapsuleGeometry  ? capsule_colors_
                             : geometry == kSphereGeometry ? sphere_colors_
                                                           : mesh_colors_;
        return primitive < colors.size() ? colors[primitive] : Rgb(1, 0, 1);
    }
    if (geometry == kFloorGeometry) {
        const bool inside = p.x() >= world_.floor_min.x() && p.x() <= world_.floor_max.x() &&
                            p.y() >= world_.floor_min.y() && p.y() <= world_.floor_max.y();
        if (!inside) return world_.ground;
        if (footprint_m > 1e-3f * world_.checker_m) {
            const float dark = FilteredChecker(p.x() / world_.checker_m, p.y() / world_.checker_m,
                                               footprint_m / world_.checker_m);
            return world_.checker_light + dark * (world_.checker_dark - world_.checker_light);
        }
        const auto cell = [&](float v) {
            return static_cast<long>(std::floor(v / world_.checker_m));
        };
        return ((cell(p.x()) + cell(p.y())) & 1) ? world_.checker_dark : world_.checker_light;
    }
    const Mesh& mesh = world_.meshes[geometry - 1];
    const Rgb& base =
        primitive < mesh.triangle_colors.size() ? mesh.triangle_colors[primitive] : mesh.color;
    const Material& m = mesh.material;
    if (m.grain <= 0 && m.edge_wear <= 0) return base;
    static const MeshCreases kNone;
    const MeshCreases& creases = geometry - 1 < creases_.size() ? creases_[geometry - 1] : kNone;
    return MaterialAlbedo(base, m, creases, primitive, p, footprint_m);
}

}  // namespace mocapnav::render
