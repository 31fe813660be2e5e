// Renderer speed against the physical limit, on a 1280x720 frame of the walk-jump-walk scene
// with the CMU walker (02_01) as the mannequin: 1 primary, 1 shadow and 4 sky (AO) rays a
// pixel, both cores, under every Embree ISA this CPU runs.
//   build/release/bench/render_bench
// Prints, beside Google Benchmark's table, per ISA the renderer's rays/s as a fraction of a
// bare Embree loop casting the same rays with no shading under the same ISA (target >= 70%),
// the per-frame character update time, and H.264 encoding frames/s through libavcodec beside
// the ffmpeg program.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/build_info.h"
#include "core/stage.h"
#include "mocap/body_parts.h"
#include "mocap/clip_library.h"
#include "mocap/forward_kinematics.h"
#include "render/mannequin.h"
#include "render/renderer.h"
#include "render/scene_world.h"
#include "render/video.h"
#include "scene/scene.h"

namespace fs = std::filesystem;
using namespace mocapnav;

namespace {

constexpr int kWidth = 1280, kHeight = 720;

struct Setup {
    scene::Scene scene;
    mocap::Clip clip;
    std::unique_ptr<render::Mannequin> mannequin;
    mocap::JointPositions joints;
    std::unique_ptr<render::RenderWorld> world;
    render::Camera camera;
    render::RenderSettings settings;
};

// One world per ISA (each on its own device), built when first asked for.
Setup& Data(render::EmbreeIsa isa = render::ResolveIsa("auto")) {
    static std::map<render::EmbreeIsa, Setup> worlds;
    auto it = worlds.find(isa);
    if (it != worlds.end()) return it->second;
    Setup& s = worlds[isa] = [isa] {
        Setup x;
        x.scene = scene::LoadScene(core::SourceDir() / "scenes" / "walk-jump-walk.yaml");
        const char* env = std::getenv("MOCAPNAV_MOCAP");
        const fs::path dir = env && *env ? fs::path(env) : core::DefaultDataDir() / "cmu";
        x.clip = mocap::LoadClipAnywhere(dir / "02_01.bvh", 0);
        x.mannequin = std::make_unique<render::Mannequin>(
            *x.clip.skeleton, mocap::MapBodyParts(*x.clip.skeleton, x.clip.name), x.clip.unit_to_m);
        x.joints = mocap::ComputeJointPositions(x.clip);
        render::PathOverlay path;
        for (int f = 0; f < x.joints.num_frames(); f += 4)
            path.points.push_back(x.joints.At(f, 0).head<2>().cast<float>());
        x.world = std::make_unique<render::RenderWorld>(
            std::make_shared<render::EmbreeDevice>(isa),
            render::BuildStaticWorld(x.scene, &path, nullptr));
        render::DynamicShapes shapes;
        x.mannequin->Pose(x.joints.Frame(x.joints.num_frames() / 2), std::nullopt, shapes);
        x.world->SetDynamic(shapes);
        render::Framing framing;
        framing.bounds = render::FramingBounds(x.scene, &path, 1.8f);
        x.camera = render::FrameCamera(render::CameraKind::kSide, framing, 16.0f / 9, 0);
        x.settings.width = kWidth;
        x.settings.height = kHeight;
        x.settings.mode = render::RenderMode::kFull;  // rays/s against the bare loop: every ray
        x.settings.spp = 1;
        x.settings.ao_per_sample = 4;
        return x;
    }();
    return s;
}

struct IsaRates {
    double renderer = 0, bare = 0;  // rays a second
};
std::map<render::EmbreeIsa, IsaRates> g_rates;
double g_update_ms = 0, g_frame_ms = 0;

void BM_Renderer(benchmark::State& state, render::EmbreeIsa isa) {
    Setup& d = Data(isa);
    std::uint64_t rays = 0;
    double seconds = 0;
    int frame = 0;
    for (auto _ : state) {
        render::RenderStats stats;
        const render::Image img =
            render::RenderFrame(*d.world, d.camera, d.settings, frame++, &stats);
        benchmark::DoNotOptimize(img.rgb.data());
        rays += stats.rays();
        seconds += stats.seconds;
    }
    g_rates[isa].renderer = static_cast<double>(rays) / seconds;
    if (isa == render::ResolveIsa("auto"))
        g_frame_ms = 1e3 * seconds / static_cast<double>(state.iterations());
    state.counters["Mrays_per_s"] = 1e-6 * g_rates[isa].renderer;
    state.counters["rays_per_frame"] =
        static_cast<double>(rays) / static_cast<double>(state.iterations());
}

// The same rays, straight through Embree: the same camera and 4x4 packets over 16x16 tiles,
// then from every hit one shadow ray to the sun and 4 cosine-distributed sky rays, with a
// minimal random number generator and no shading, albedo or image. Like the renderer, it
// value-initialises its packets: AVX2 kernels check the lanes that carry no ray.
void BM_BareEmbree(benchmark::State& state, render::EmbreeIsa isa) {
    Setup& d = Data(isa);
    RTCScene scene = d.world->scene();
    const render::Camera cam = d.camera;
    const Eigen::Vector3f sun = d.settings.lighting.to_sun.normalized();
    std::uint64_t total = 0;
    double seconds = 0;
    for (auto _ : state) {
        const core::Stopwatch watch;
        std::atomic<std::uint64_t> rays{0};
        const int tiles_x = kWidth / 16, tiles_y = kHeight / 16;
        tbb::parallel_for(
            tbb::blocked_range<int>(0, tiles_x * tiles_y), [&](const tbb::blocked_range<int>& r) {
                std::uint64_t local = 0;
                std::uint32_t seed = static_cast<std::uint32_t>(r.begin()) * 9781u + 1u;
                auto rnd = [&] {
                    seed = seed * 1664525u + 1013904223u;
                    return static_cast<float>(seed >> 8) * (1.0f / 16777216.0f);
                };
                RTCIntersectContext ctx;
                alignas(64) RTCRayHit16 rh{};
                alignas(64) RTCRay16 sh{};
                alignas(64) int valid[16] = {}, hit[16] = {};
                for (int t = r.begin(); t != r.end(); ++t) {
                    const int x0 = (t % tiles_x) * 16, y0 = (t / tiles_x) * 16;
                    for (int by = y0; by < y0 + 16; by += 4) {
                        for (int bx = x0; bx < x0 + 16; bx += 4) {
                            for (int l = 0; l < 16; ++l) {
                                const Eigen::Vector3f dir = cam.Direction(
                                    (static_cast<float>(bx + (l & 3)) + 0.5f) / kWidth,
                                    (static_cast<float>(by + (l >> 2)) + 0.5f) / kHeight);
                                valid[l] = -1;
                                rh.ray.org_x[l] = cam.eye.x(), rh.ray.org_y[l] = cam.eye.y(),
                                rh.ray.org_z[l] = cam.eye.z();
                                rh.ray.dir_x[l] = dir.x(), rh.ray.dir_y[l] = dir.y(),
                                rh.ray.dir_z[l] = dir.z();
                                rh.ray.tnear[l] = 0, rh.ray.tfar[l] = 1e30f, rh.ray.time[l] = 0;
                                rh.ray.mask[l] = ~0u, rh.ray.id[l] = 0, rh.ray.flags[l] = 0;
                                rh.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID;
                            }
                            rtcInitIntersectContext(&ctx);
                            rtcIntersect16(valid, scene, &ctx, &rh);
                            local += 16;
                            int hits = 0;
                            for (int l = 0; l < 16; ++l) {
                                hit[l] = rh.hit.geomID[l] != RTC_INVALID_GEOMETRY_ID ? -1 : 0;
                                hits += hit[l] ? 1 : 0;
                            }
                            if (!hits) continue;
                            for (int k = 0; k < 5; ++k) {
                                for (int l = 0; l < 16; ++l) {
                                    if (!hit[l]) continue;
                                    const float tt = rh.ray.tfar[l] * 0.9999f;
                                    sh.org_x[l] = rh.ray.org_x[l] + tt * rh.ray.dir_x[l];
                                    sh.org_y[l] = rh.ray.org_y[l] + tt * rh.ray.dir_y[l];
                                    sh.org_z[l] = rh.ray.org_z[l] + tt * rh.ray.dir_z[l];
                                    Eigen::Vector3f dir = sun;
                                    if (k > 0) {  // about the geometric normal, cosine-weighted
                                        Eigen::Vector3f n(rh.hit.Ng_x[l], rh.hit.Ng_y[l],
                                                          rh.hit.Ng_z[l]);
                                        n.normalize();
                                        const float u1 = rnd(), u2 = 6.2831853f * rnd(),
                                                    s = std::sqrt(u1);
                                        const Eigen::Vector3f a = std::abs(n.x()) > 0.9f
                                                                      ? Eigen::Vector3f::UnitY()
                                                                      : Eigen::Vector3f::UnitX();
                                        const Eigen::Vector3f tx = n.cross(a).normalized(),
                                                              ty = n.cross(tx);
                                        dir = s * std::cos(u2) * tx + s * std::sin(u2) * ty +
                                              std::sqrt(1 - u1) * n;
                                    }
                                    sh.dir_x[l] = dir.x(), sh.dir_y[l] = dir.y(),
                                    sh.dir_z[l] = dir.z();
                                    sh.tnear[l] = 0, sh.tfar[l] = k == 0 ? 1e30f : 2.0f,
                                    sh.time[l] = 0;
                                    sh.mask[l] = ~0u, sh.id[l] = 0, sh.flags[l] = 0;
                                }
                                rtcInitIntersectContext(&ctx);
                                rtcOccluded16(hit, scene, &ctx, &sh);
                                local += static_cast<std::uint64_t>(hits);
                            }
                        }
                    }
                }
                rays += local;
            });
        seconds += watch.Elapsed();
        total += rays;
    }
    g_rates[isa].bare = static_cast<double>(total) / seconds;
    state.counters["Mrays_per_s"] = 1e-6 * g_rates[isa].bare;
    state.counters["rays_per_frame"] =
        static_cast<double>(total) / static_cast<double>(state.iterations());
}

// Moving the mannequin to the next pose and recommitting the scene.
void BM_CharacterUpdate(benchmark::State& state) {
    Setup& d = Data();
    int f = 0;
    render::DynamicShapes shapes;
    double seconds = 0;
    for (auto _ : state) {
        shapes.capsules.clear();
        shapes.spheres.clear();
        d.mannequin->Pose(d.joints.Frame(f), std::nullopt, shapes);
        seconds += d.world->SetDynamic(shapes);
        f = (f + 1) % d.joints.num_frames();
    }
    g_update_ms = 1e3 * seconds / static_cast<double>(state.iterations());
    state.counters["capsules"] = static_cast<double>(shapes.capsules.size());
}
BENCHMARK(BM_CharacterUpdate)->Unit(benchmark::kMicrosecond);

}  // namespace

// Encoding: 90 rendered frames of the walk, through libavcodec, then the same raw frames
// through the ffmpeg program with the same settings.
void CompareEncoders() {
    Setup& d = Data();
    const fs::path dir = fs::temp_directory_path() / "mocapnav_render_bench";
    fs::create_directories(dir);
    std::vector<std::vector<std::uint8_t>> frames;
    render::DynamicShapes shapes;
    render::RenderSettings s = d.settings;
    s.ao_per_sample = 1;
    for (int f = 0; f < 90; ++f) {
        shapes.capsules.clear();
        shapes.spheres.clear();
        d.mannequin->Pose(d.joints.Frame(f * 2), std::nullopt, shapes);
        d.world->SetDynamic(shapes);
        frames.push_back(render::ToSrgb8(render::RenderFrame(*d.world, d.camera, s, f)));
    }
    const render::VideoSettings vs;  // veryfast, crf 20, 30 fps
    const core::Stopwatch lib;
    {
        render::VideoEncoder enc(dir / "libav.mp4", kWidth, kHeight, vs);
        for (const auto& f : frames) enc.AddFrame(f.data());
        enc.Finish();
    }
    const double lib_s = lib.Elapsed();
    {
        std::ofstream raw(dir / "frames.rgb", std::ios::binary);
        for (const auto& f : frames)
            raw.write(reinterpret_cast<const char*>(f.data()), static_cast<long>(f.size()));
    }
    const std::string cmd =
        "ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgb24 -s 1280x720 -r 30 -i " +
        (dir / "frames.rgb").string() + " -c:v libx264 -preset veryfast -crf 20 -pix_fmt yuv420p " +
        (dir / "cli.mp4").string();
    const core::Stopwatch cli;
    const int rc = std::system(cmd.c_str());
    const double cli_s = cli.Elapsed();
    std::printf("\nencoding 90 frames 1280x720 (x264 veryfast, crf 20, yuv420p):\n");
    std::printf("  libavcodec (mocapnav::render::VideoEncoder): %.1f frames/s, %.2f MB\n",
                90 / lib_s, static_cast<double>(fs::file_size(dir / "libav.mp4")) / 1e6);
    if (rc == 0) {
        std::printf("  ffmpeg program, raw frames from a file:      %.1f frames/s, %.2f MB\n",
                    90 / cli_s, static_cast<double>(fs::file_size(dir / "cli.mp4")) / 1e6);
    } else {
        std::printf("  ffmpeg program: not available (exit %d)\n", rc);
    }
    fs::remove_all(dir);
}

int RunSideBySide(int argc, char** argv);  // render_side_by_side.cpp
void PrintBodyRatio();                     // body_bench.cpp

int main(int argc, char** argv) {
    if (argc > 1 && std::string(argv[1]) == "--side-by-side") return RunSideBySide(argc, argv);
    // The renderer and the bare loop side by side, under each ISA in turn.
    for (render::EmbreeIsa isa : render::SupportedIsas()) {
        const std::string name = render::IsaName(isa);
        benchmark::RegisterBenchmark(("BM_Renderer/" + name).c_str(), BM_Renderer, isa)
            ->Unit(benchmark::kMillisecond)
            ->MinTime(3)
            ->UseRealTime();
        benchmark::RegisterBenchmark(("BM_BareEmbree/" + name).c_str(), BM_BareEmbree, isa)
            ->Unit(benchmark::kMillisecond)
            ->MinTime(3)
            ->UseRealTime();
    }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    if (!g_rates.empty())
        std::printf("\nrenderer against a bare Embree loop, per ISA (target >= 70%%):\n");
    for (const auto& [isa, r] : g_rates) {
        if (r.renderer <= 0 || r.bare <= 0) continue;
        std::printf("  %-7s renderer %5.1f Mrays/s, bare loop %5.1f Mrays/s: %3.0f%%\n",
                    render::IsaName(isa), 1e-6 * r.renderer, 1e-6 * r.bare,
                    100 * r.renderer / r.bare);
    }
    if (g_update_ms > 0 && g_frame_ms > 0) {
        std::printf("character update %.3f ms a frame = %.2f%% of the frame's %.0f ms of rays\n",
                    g_update_ms, 100 * g_update_ms / g_frame_ms, g_frame_ms);
    }
    PrintBodyRatio();
    if (g_update_ms > 0) CompareEncoders();
    benchmark::Shutdown();
    return 0;
}
