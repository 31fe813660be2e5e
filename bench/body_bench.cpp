// The skinned body's costs, beside the capsule mannequin's, in one run:
//   build/release/bench/render_bench --benchmark_filter='Body|DemoFrame'
// BM_BodySkinAndRefit: one frame of the CMU walker's body (20k triangles) skinned by dual
// quaternions, its normals and colours, and the Embree mesh refitted, on one core (target
// <= 3 ms). BM_DemoFrame/<body>: a demo-camera frame at the demo settings (960x540, 4 spp,
// cached) with the skinned body and with the capsules (target: skinned <= 1.25x capsules).

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include <tbb/global_control.h>

#include "core/build_info.h"
#include "mocap/body_parts.h"
#include "mocap/clip_library.h"
#include "mocap/forward_kinematics.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "render/scene_world.h"
#include "scenario/character_model.h"
#include "scene/scene.h"

namespace fs = std::filesystem;
using namespace mocapnav;

namespace {

struct BodySetup {
    scene::Scene scene;
    mocap::Clip clip;
    mocap::BodyPartMap parts;
    mocap::JointPositions joints;
    std::unique_ptr<scenario::CharacterModel> skinned, capsules;
    std::unique_ptr<render::RenderWorld> world;
    render::Framing framing;
};

BodySetup& Body() {
    static BodySetup s = [] {
        BodySetup x;
        x.scene = scene::LoadScene(core::SourceDir() / "scenes" / "walk-jump-walk.yaml");
        const char* env = std::getenv("MOCAPNAV_MOCAP");
        const fs::path dir = env && *env ? fs::path(env) : core::DefaultDataDir() / "cmu";
        x.clip = mocap::LoadClipAnywhere(dir / "02_01.bvh", 0);
        x.parts = mocap::MapBodyParts(*x.clip.skeleton, x.clip.name);
        x.joints = mocap::ComputeJointPositions(x.clip);
        x.skinned = std::make_unique<scenario::CharacterModel>(x.clip, x.parts, x.joints,
                                                               scenario::BodyKind::kSkinned);
        x.capsules = std::make_unique<scenario::CharacterModel>(x.clip, x.parts, x.joints,
                                                                scenario::BodyKind::kCapsules);
        x.world = std::make_unique<render::RenderWorld>(
            std::make_shared<render::EmbreeDevice>(render::ResolveIsa("auto")),
            render::BuildStaticWorld(x.scene, nullptr, nullptr));
        for (int f = 0; f < x.joints.num_frames(); ++f)
            x.framing.trajectory.push_back(x.joints.At(f, 0).cast<float>());
        x.framing.fps = static_cast<float>(x.clip.fps());
        x.framing.bounds = render::FramingBounds(x.scene, nullptr, 1.8f);
        return x;
    }();
    return s;
}

double g_frame_ms[2] = {0, 0};  // capsules, skinned

void BM_BodySkinAndRefit(benchmark::State& state) {
    BodySetup& d = Body();
    const tbb::global_control one_core(tbb::global_control::max_allowed_parallelism, 1);
    const render::CharacterPoseFn pose = d.skinned->PoseFn();
    int f = 0;
    size_t triangles = 0;
    for (auto _ : state) {
        render::DynamicShapes shapes;
        pose(f, std::nullopt, shapes);
        d.world->SetDynamic(shapes);
        triangles = shapes.meshes[0].triangles.size();
        f = (f + 1) % d.joints.num_frames();
    }
    state.counters["triangles"] = static_cast<double>(triangles);
}
BENCHMARK(BM_BodySkinAndRefit)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_DemoFrame(benchmark::State& state, bool skinned) {
    BodySetup& d = Body();
    const int f = d.joints.num_frames() / 2;
    render::DynamicShapes shapes;
    (skinned ? d.skinned : d.capsules)->PoseFn()(f, std::nullopt, shapes);
    d.world->SetDynamic(shapes);
    render::RenderSettings s;
    s.width = 960, s.height = 540, s.spp = 4;
    const render::Camera camera =
        render::FrameCamera(render::CameraKind::kDemo, d.framing, 16.0f / 9.0f, f);
    render::RenderFrame(*d.world, camera, s, 0);  // the lighting cache, built once
    double seconds = 0;
    int frame = 1;
    for (auto _ : state) {
        render::RenderStats stats;
        benchmark::DoNotOptimize(render::RenderFrame(*d.world, camera, s, frame++, &stats));
        seconds += stats.seconds;
    }
    g_frame_ms[skinned ? 1 : 0] = 1e3 * seconds / static_cast<double>(state.iterations());
}
BENCHMARK_CAPTURE(BM_DemoFrame, capsules, false)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_DemoFrame, skinned, true)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2)
    ->UseRealTime();

}  // namespace

// Called from render_bench's main after the benchmarks ran.
void PrintBodyRatio() {
    if (g_frame_ms[0] > 0 && g_frame_ms[1] > 0)
        std::printf("demo frame: skinned body %.1f ms, capsules %.1f ms: %.2fx (target <= 1.25x)\n",
                    g_frame_ms[1], g_frame_ms[0], g_frame_ms[1] / g_frame_ms[0]);
}
