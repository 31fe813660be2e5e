// The cached renderer against the full one, side by side in one run (issue 16): the paper
// batch's four scenes at the demo settings (demo camera, 960x540, 4 samples a pixel), K
// frames evenly spread over each motion, rendered
//   - by the full renderer at 256 samples a pixel: the reference;
//   - by the full renderer and by the cached one at the demo settings;
//   - by the cached renderer with as many samples as fit in the full renderer's time;
//   - by the cached renderer with its edge-aware denoiser, at 1 and 2 samples a pixel.
// Each is compared with the reference by SSIM (FFmpeg's, as `mocapnav compare` reports it),
// and timed with the per-frame split: primary, shadow, sky, character-only rays, cache build
// (built once a scene, so shared by all the frames of its video, as when the video renders)
// and denoise.
//   build/release/bench/render_bench --side-by-side MOTIONS [--frames K] [--camera C]
//       [--spp N] [--size WxH] [--reference-spp N] [--cached-spp 1,2,4]
//       [--denoised-spp 1,2] [-o OUT]
// MOTIONS is a paper batch's output (`mocapnav batch scenes/paper.yaml -o MOTIONS
// --no-render`); OUT (default /tmp/mocapnav_side_by_side) gets the frames and summary.json.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "compare/frame_metrics.h"
#include "core/atomic_file.h"
#include "core/build_info.h"
#include "core/error.h"
#include "scenario/render_scenario.h"
#include "scene/scene.h"

namespace fs = std::filesystem;
using namespace mocapnav;

namespace {

const char* const kScenes[] = {"walk-around", "walk-jump-walk", "walk-bend-walk", "composite"};

struct Args {
    fs::path motions, out = fs::temp_directory_path() / "mocapnav_side_by_side";
    int frames = 4, spp = 4, reference_spp = 256;
    std::vector<int> cached_spp = {1, 2, 4};  // the cached renderer's sample counts to try
    std::vector<int> denoised_spp = {1, 2};   // and with the denoiser
    std::string camera = "demo", size = "960x540";
};

struct Run {
    Run(std::string n, std::string m, int s, bool d = false)
        : name(std::move(n)), mode(std::move(m)), spp(s), denoise(d) {}
    std::string name, mode;
    int spp = 0;
    bool denoise = false;
    int frames = 0;
    double render_s = 0;
    render::RenderStats split;
    std::vector<double> ssim;
    double MeanSsim() const {
        double s = 0;
        for (double v : ssim) s += v;
        return ssim.empty() ? 0 : s / static_cast<double>(ssim.size());
    }
    int video_frames = 0;  // frames of the scenes' whole videos, over which a cache is built once
    // A video frame's time: the rays of one frame, and the cache build shared by the video.
    double MsPerFrame() const {
        if (!frames) return 0;
        const double build = split.cache_build_s;
        return 1e3 * ((render_s - build) / frames + build / std::max(1, video_frames));
    }
};

std::vector<int> ParseList(const std::string& list) {
    std::vector<int> out;
    for (size_t at = 0; at < list.size();) {
        const size_t comma = std::min(list.find(',', at), list.size());
        out.push_back(std::stoi(list.substr(at, comma - at)));
        at = comma + 1;
    }
    return out;
}

Args Parse(int argc, char** argv) {
    Args a;
    for (int i = 2; i < argc; ++i) {
        const std::string k = argv[i];
        const auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw core::InputError(k + ": expected a value");
            return argv[++i];
        };
        if (k == "--frames")
            a.frames = std::stoi(value());
        else if (k == "--spp")
            a.spp = std::stoi(value());
        else if (k == "--reference-spp")
            a.reference_spp = std::stoi(value());
        else if (k == "--camera")
            a.camera = value();
        else if (k == "--size")
            a.size = value();
        else if (k == "--cached-spp")
            a.cached_spp = ParseList(value());
        else if (k == "--denoised-spp")
            a.denoised_spp = ParseList(value());
        else if (k == "-o")
            a.out = value();
        else if (a.motions.empty())
            a.motions = k;
        else
            throw core::InputError("unexpected argument " + k);
    }
    if (a.motions.empty())
        throw core::InputError(
            "side by side: give a paper batch's output folder (mocapnav batch scenes/paper.yaml "
            "-o DIR --no-render)");
    return a;
}

// Renders K frames of every scene with one configuration into OUT/name/SCENE/frames.
void Render(const Args& a, Run& run) {
    for (const char* name : kScenes) {
        const scene::Scene scene =
            scene::LoadScene(core::SourceDir() / "scenes" / (std::string(name) + ".yaml"));
        const fs::path bvh = a.motions / name / "motion.bvh";
        if (!fs::exists(bvh))
            throw core::InputError(
                fmt::format("{}: missing (run the paper batch first)", bvh.string()));
        const scenario::RenderInputs inputs = scenario::LoadRenderInputs(bvh);
        const int n = inputs.motion.num_frames();
        const int step = std::max(1, n / a.frames);
        scenario::RenderOptions o;
        o.camera = a.camera;
        o.size = scenario::ParseImageSize(a.size);
        o.spp = run.spp;
        o.first = step / 2;
        o.last = std::min(n - 1, o.first + step * (a.frames - 1));
        o.frame_step = step;
        o.video = false;
        o.strobe = 0;
        o.contact_sheets = false;
        o.render_mode = run.mode;
        o.denoise = run.denoise;
        const render::SequenceReport r =
            scenario::RenderScenario(scene, inputs, o, a.out / run.name / name);
        run.frames += r.frames;
        run.video_frames += n;
        run.render_s += r.render_s;
        run.split.Add(r.rays);
    }
}

void Score(const Args& a, const Run& reference, Run& run) {
    for (const char* name : kScenes) {
        const fs::path ref_dir = a.out / reference.name / name / "frames";
        for (const auto& e : fs::directory_iterator(ref_dir)) {
            if (e.path().extension() != ".png") continue;
            const fs::path other = a.out / run.name / name / "frames" / e.path().filename();
            run.ssim.push_back(compare::CompareFrames(compare::ReadFrame(e.path()),
                                                      compare::ReadFrame(other), 0.02)
                                   .ssim);
        }
    }
}

nlohmann::json ToJson(const Run& r) {
    const double n = std::max(1, r.frames);
    return {{"name", r.name},
            {"mode", r.mode},
            {"spp", r.spp},
            {"denoise", r.denoise},
            {"frames", r.frames},
            {"ms_per_frame", r.MsPerFrame()},
            {"ssim", r.MeanSsim()},
            {"split_ms_per_frame",
             {{"primary", 1e3 * r.split.primary_s / n},
              {"shadow", 1e3 * r.split.shadow_s / n},
              {"sky", 1e3 * r.split.sky_s / n},
              {"character", 1e3 * r.split.character_s / n},
              {"cache_build", 1e3 * r.split.cache_build_s / std::max(1, r.video_frames)},
              {"denoise", 1e3 * r.split.denoise_s / n}}},
            {"rays_per_frame",
             {{"primary", static_cast<double>(r.split.primary_rays) / n},
              {"shadow", static_cast<double>(r.split.shadow_rays) / n},
              {"sky", static_cast<double>(r.split.ao_rays) / n},
              {"character", static_cast<double>(r.split.character_rays) / n},
              {"cache", static_cast<double>(r.split.cache_rays) / n}}}};
}

}  // namespace

int RunSideBySide(int argc, char** argv) {
    try {
        const Args a = Parse(argc, argv);
        Run reference("reference", "full", a.reference_spp), full("full", "full", a.spp);
        std::printf("side by side: %s camera, %s, %d frames a scene, reference %d spp\n",
                    a.camera.c_str(), a.size.c_str(), a.frames, a.reference_spp);
        Render(a, full);
        std::vector<Run> cached;
        for (int spp : a.cached_spp) {
            cached.emplace_back(fmt::format("cached-{}spp", spp), "cached", spp);
            Render(a, cached.back());
        }
        // The cached renderer with as many samples as fit in the full renderer's time, scaled
        // from its run at the full renderer's sample count (or its last).
        const Run& same = [&]() -> const Run& {
            for (const Run& r : cached)
                if (r.spp == a.spp) return r;
            return cached.back();
        }();
        const int equal_spp =
            std::clamp(static_cast<int>(std::floor(same.spp * full.MsPerFrame() /
                                                   std::max(1e-9, same.MsPerFrame()))),
                       1, 256);
        cached.emplace_back(fmt::format("cached-equal-time-{}spp", equal_spp), "cached", equal_spp);
        Render(a, cached.back());
        const size_t equal_time = cached.size() - 1;
        for (int spp : a.denoised_spp) {
            cached.emplace_back(fmt::format("cached-denoised-{}spp", spp), "cached", spp, true);
            Render(a, cached.back());
        }
        Render(a, reference);
        nlohmann::json runs = nlohmann::json::array();
        std::printf("\n%-24s %-6s %4s %9s %7s %8s %8s %8s %8s %9s %7s %7s\n", "run", "mode", "spp",
                    "ms/frame", "speedup", "SSIM", "primary", "shadow", "sky", "character", "cache",
                    "denoise");
        std::vector<Run*> all = {&full};
        for (Run& r : cached) all.push_back(&r);
        for (Run* r : all) {
            Score(a, reference, *r);
            const double n = std::max(1, r->frames);
            std::printf("%-24s %-6s %4d %9.1f %6.2fx %8.4f %8.1f %8.1f %8.1f %9.1f %7.1f %7.1f\n",
                        r->name.c_str(), r->mode.c_str(), r->spp, r->MsPerFrame(),
                        r->MsPerFrame() > 0 ? full.MsPerFrame() / r->MsPerFrame() : 0.0,
                        r->MeanSsim(), 1e3 * r->split.primary_s / n, 1e3 * r->split.shadow_s / n,
                        1e3 * r->split.sky_s / n, 1e3 * r->split.character_s / n,
                        1e3 * r->split.cache_build_s / std::max(1, r->video_frames),
                        1e3 * r->split.denoise_s / n);
            runs.push_back(ToJson(*r));
        }
        runs.push_back(ToJson(reference));
        // Equal quality: the fastest cached run whose SSIM is at least the full renderer's.
        const Run* best = nullptr;
        for (const Run& r : cached)
            if (r.MeanSsim() >= full.MeanSsim() && (!best || r.MsPerFrame() < best->MsPerFrame()))
                best = &r;
        const double speedup =
            best && best->MsPerFrame() > 0 ? full.MsPerFrame() / best->MsPerFrame() : 0;
        if (best)
            std::printf("\nequal quality: %s, SSIM %.4f >= full's %.4f, %.2fx faster\n",
                        best->name.c_str(), best->MeanSsim(), full.MeanSsim(), speedup);
        else
            std::printf("\nequal quality: no cached run reached the full renderer's SSIM %.4f\n",
                        full.MeanSsim());
        std::printf("equal time: %s SSIM %.4f against full's %.4f\n",
                    cached[equal_time].name.c_str(), cached[equal_time].MeanSsim(),
                    full.MeanSsim());
        const nlohmann::json summary = {{"camera", a.camera},
                                        {"size", a.size},
                                        {"frames_a_scene", a.frames},
                                        {"speedup", speedup},
                                        {"runs", runs}};
        core::WriteFileAtomic(a.out / "summary.json", summary.dump(2) + "\n");
        std::printf("frames and summary.json in %s\n", a.out.c_str());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 2;
    }
}
