#include "render/scene_world.h"

#include "core/palette.h"

namespace mocapnav::render {
namespace {

// A painted solid: a grain of +-8% and worn creases 20% lighter.
Material ObstacleMaterial() {
    Material m;
    m.grain = 0.08f;
    m.edge_wear = 0.2f;
    return m;
}

}  // namespace

StaticWorld BuildStaticWorld(const scene::Scene& scene, const PathOverlay* path,
                             const std::vector<FloorPolyline>* roadmap) {
    StaticWorld w;
    w.floor_min = scene.floor_min.cast<float>();
    w.floor_max = scene.floor_max.cast<float>();
    for (const scene::Obstacle& o : scene.obstacles) {
        Mesh m;
        for (const auto& v : o.mesh.vertices) m.vertices.push_back(v.cast<float>());
        for (const auto& t : o.mesh.triangles) m.triangles.emplace_back(t[0], t[1], t[2]);
        m.color = o.color                                 ? Rgb(o.color->cast<float>())
                  : o.kind == scene::Obstacle::Kind::kBox ? Rgb(0.70f, 0.50f, 0.30f)
                                                          : Rgb(0.55f, 0.48f, 0.40f);
        m.material = ObstacleMaterial();
        m.cutaway = true;
        w.meshes.push_back(std::move(m));
    }
    if (roadmap) {
        Mesh edges;
        edges.color = {0.30f, 0.36f, 0.50f};
        for (const FloorPolyline& line : *roadmap) {
            const Mesh strip = FloorStrip(line, 0.015f, 0.002f, {}, edges.color);
            const int base = static_cast<int>(edges.vertices.size());
            edges.vertices.insert(edges.vertices.end(), strip.vertices.begin(),
                                  strip.vertices.end());
            for (const auto& t : strip.triangles) edges.triangles.push_back(t.array() + base);
        }
        w.meshes.push_back(std::move(edges));
    }
    if (path && path->points.size() >= 2) {
        std::vector<Rgb> colors;
        for (size_t i = 0; i + 1 < path->points.size() && !path->labels.empty(); ++i) {
            colors.push_back(
                ToRgb(core::LabelColorLinear(path->labels[std::min(i, path->labels.size() - 1)])));
        }
        w.meshes.push_back(FloorStrip(path->points, 0.05f, 0.004f, colors, {0.9f, 0.45f, 0.05f}));
    }
    return w;
}

Eigen::AlignedBox3f FramingBounds(const scene::Scene& scene, const PathOverlay* path,
                                  float character_height_m) {
    Eigen::AlignedBox3f box;
    if (path && !path->points.empty()) {
        for (const auto& p : path->points) box.extend(Eigen::Vector3f(p.x(), p.y(), 0));
    } else {
        box.extend(Eigen::Vector3d(scene.floor_min.x(), scene.floor_min.y(), 0).cast<float>());
        box.extend(Eigen::Vector3d(scene.floor_max.x(), scene.floor_max.y(), 0).cast<float>());
    }
    const Eigen::Vector3f margin(0.5f, 0.5f, 0);
    box.extend(box.min() - margin);
    box.extend(box.max() + margin);
    box.extend(Eigen::Vector3f(box.max().x(), box.max().y(), character_height_m));
    Eigen::AlignedBox3f near = box;
    near.extend(box.min() - Eigen::Vector3f(1, 1, 0));
    near.extend(box.max() + Eigen::Vector3f(1, 1, 1));
    for (const scene::Obstacle& o : scene.obstacles) {
        const Eigen::AlignedBox3f ob(o.mesh.Min().cast<float>(), o.mesh.Max().cast<float>());
        if (ob.intersects(near)) box.extend(ob.intersection(near));
    }
    return box;
}

}  // namespace mocapnav::render
