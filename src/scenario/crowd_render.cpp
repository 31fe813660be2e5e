#include "scenario/crowd_render.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/error.h"
#include "mocap/body_parts.h"
#include "mocap/forward_kinematics.h"
#include "render/mannequin.h"
#include "render/scene_world.h"

namespace mocapnav::scenario {
namespace {

// One character on the crowd's timeline.
struct CrowdBody {
    std::string name;
    const mocap::JointPositions* joints;
    int first = 0;
    bool leaves = false;
    render::Rgb color;
    int Local(int f) const { return crowd::LocalFrame(f, first, joints->num_frames(), leaves); }
};

// Colours apart from one another and from the grey floor and obstacles (each character's own
// `color` first).
render::Rgb Palette(size_t i) {
    static const render::Rgb kColors[] = {
        {0.80f, 0.25f, 0.20f}, {0.20f, 0.45f, 0.85f}, {0.95f, 0.70f, 0.15f}, {0.25f, 0.70f, 0.35f},
        {0.65f, 0.30f, 0.75f}, {0.10f, 0.70f, 0.75f}, {0.90f, 0.45f, 0.60f}, {0.55f, 0.40f, 0.25f}};
    return kColors[i % std::size(kColors)];
}

std::vector<CrowdBody> BodiesOf(const scene::Scene& scene, const CrowdResult& crowd) {
    std::vector<CrowdBody> bodies;
    for (size_t i = 0; i < crowd.joints.size(); ++i) {
        if (crowd.joints[i].num_frames() == 0) continue;
        const auto& spec = scene.characters[i];
        bodies.push_back({spec.name, &crowd.joints[i], crowd.FirstFrame(i), scene.arrivals_leave,
                          spec.color ? spec.color->cast<float>() : Palette(i)});
    }
    if (bodies.empty()) throw core::InputError({scene.file.string()}, "no character to render");
    return bodies;
}

// The centroid of the characters on the floor at every frame (the root joint of each): what
// the follow and demo cameras frame.
mocap::JointPositions Centroids(const std::vector<CrowdBody>& bodies, int frames) {
    mocap::JointPositions c(frames, 1);
    Eigen::Vector3d last = bodies.front().joints->At(0, 0);
    for (int f = 0; f < frames; ++f) {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        int n = 0;
        for (const CrowdBody& b : bodies)
            if (const int k = b.Local(f); k >= 0) {
                sum += b.joints->At(k, 0);
                ++n;
            }
        if (n > 0) last = sum / n;
        c.Frame(f) = last;
    }
    return c;
}

render::Framing CrowdFraming(const scene::Scene& scene, const std::vector<CrowdBody>& bodies) {
    render::Framing f;
    float top = 0;
    for (const CrowdBody& b : bodies)
        for (int k = 0; k < b.joints->num_frames(); ++k)
            for (int j = 0; j < b.joints->num_joints(); ++j)
                top = std::max(top, static_cast<float>(b.joints->Height(k, j)));
    f.bounds = render::FramingBounds(scene, nullptr, top + 0.15f);
    for (const scene::Obstacle& ob : scene.obstacles)
        f.obstacles.emplace_back(ob.mesh.Min().cast<float>(), ob.mesh.Max().cast<float>());
    Eigen::Vector2f travel = Eigen::Vector2f::Zero();
    for (const scene::CharacterSpec& c : scene.characters)
        travel += Eigen::Vector2f(static_cast<float>(c.goal.x - c.start.x),
                                  static_cast<float>(c.goal.y - c.start.y));
    f.travel = travel.norm() > 1e-3f ? travel : Eigen::Vector2f(1, 0);
    return f;
}

}  // namespace

render::SequenceReport RenderCrowd(const SharedResources& shared, const scene::Scene& scene,
                                   const CrowdResult& crowd, const RenderOptions& options,
                                   const std::filesystem::path& dir,
                                   const render::ProgressFn& progress) {
    render::SequenceSettings s = SequenceSettingsFor(scene, options);
    const double fps = crowd.fps;
    const std::vector<CrowdBody> bodies = BodiesOf(scene, crowd);
    const mocap::JointPositions centroids = Centroids(bodies, std::max(1, crowd.frames));
    const mocap::Skeleton& skeleton = *shared.library->rig.skeleton;
    const render::Mannequin mannequin(skeleton, shared.library->rig.parts,
                                      shared.library->rig.unit_to_m);
    const render::EmbreeIsa isa = render::ResolveIsa(options.embree_isa);
    render::RenderWorld world(SharedDevice(isa), render::BuildStaticWorld(scene, nullptr, nullptr));
    s.framing = CrowdFraming(scene, bodies);
    s.video_settings.fps = fps / s.step;
    render::CharacterMotion motion;
    motion.joints = &centroids;
    motion.fps = fps;
    motion.pose = [&](int frame, const std::optional<render::Rgb>&, render::DynamicShapes& out) {
        for (const CrowdBody& b : bodies)
            if (const int k = b.Local(frame); k >= 0)
                mannequin.Pose(b.joints->Frame(k), b.color, out);
    };
    const int head = shared.library->rig.parts[mocap::BodyPart::kHead];
    motion.tags = [&bodies, head](int frame) {
        std::vector<render::NameTag> tags;
        for (const CrowdBody& b : bodies)
            if (const int k = b.Local(frame); k >= 0)
                tags.push_back({b.joints->At(k, head).cast<float>() + Eigen::Vector3f(0, 0, 0.3f),
                                b.name,
                                {0.95f, 0.95f, 0.95f}});
        return tags;
    };
    render::SequenceReport report = render::RenderSequence(world, motion, s, dir, progress);
    report.embree_isa = render::IsaName(isa);
    report.body = {{"kind", "capsules"}, {"characters", bodies.size()}};
    if (options.contact_sheets) {
        const int centre = crowd.separation.frame >= 0 ? crowd.separation.frame : crowd.frames / 2;
        render::RenderContactSheet(world, motion, s, centre, dir / "closest.png");
        report.contact_sheets.push_back("closest.png");
    }
    return report;
}

}  // namespace mocapnav::scenario
