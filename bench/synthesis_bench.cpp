// Whole-body synthesis speed per output frame on the four paper scenes, one core
// (target: under 1 ms per frame), with and without the foot IK pass.
//   build/release/bench/synthesis_bench

#include <benchmark/benchmark.h>

#include <filesystem>

#include <fmt/format.h>

#include "core/build_info.h"
#include "mocap/bvh.h"
#include "mocap/clip_library.h"
#include "mocap/manifest.h"
#include "mocap/structural_mapping.h"
#include "motiondb/behaviour_classifier.h"
#include "planner/planner.h"
#include "retarget/retargeter.h"
#include "scene/scene.h"
#include "synthesis/motion_synthesizer.h"

namespace fs = std::filesystem;
using namespace mocapnav;

namespace {

const char* kScenes[] = {"walk-around", "walk-jump-walk", "walk-bend-walk", "composite"};

struct Prepared {
    motiondb::MotionDatabase db;
    std::unique_ptr<synthesis::MotionLibrary> library;
    planner::BoxModelParams box;
    std::vector<std::vector<planner::PathSample>> paths;
    std::vector<std::vector<segment::ClassifiedSegment>> segments;
};

const Prepared& Data() {
    static const Prepared p = [] {
        Prepared x;
        const char* env = std::getenv("MOCAPNAV_MOCAP");
        const fs::path dir = env && *env ? fs::path(env) : core::DefaultDataDir() / "cmu";
        const motiondb::DatabaseConfig config;
        const auto clips = mocap::LoadCollection(dir, "cmu");
        x.db = motiondb::MotionDatabase::Build(
            motiondb::MakeExamples(motiondb::PrepareSourceClips(clips, config), config), config,
            "bench");
        const auto character = std::find_if(clips.begin(), clips.end(),
                                            [](const auto& c) { return c.clip.name == "02_01"; });
        x.library = std::make_unique<synthesis::MotionLibrary>(
            synthesis::BuildMotionLibrary(character->clip, "02_01", clips, x.db));
        x.box = planner::BoxModelParams::FromPointHeights({0.12, 0.48, 0.97, 1.21, 1.38}, 1.57);
        const motiondb::BehaviourClassifier classifier(x.db);
        for (const char* name : kScenes) {
            const scene::Scene s =
                scene::LoadScene(core::SourceDir() / "scenes" / (std::string(name) + ".yaml"));
            planner::PlannerSettings ps;
            ps.seed = s.seed;
            planner::Planner planner(s, x.box, ps);
            auto plan = planner.Plan({s.start.x, s.start.y, s.start.heading_rad},
                                     {s.goal.x, s.goal.y, s.goal.heading_rad});
            x.segments.push_back(segment::ClassifySegments(
                plan.samples, segment::SegmentPath(plan.samples, x.box.Neutral(), 30, {}),
                classifier, x.box.Neutral(), x.db.config().vector, x.db.config().cutting.window_s));
            x.paths.push_back(std::move(plan.samples));
        }
        return x;
    }();
    return p;
}

void BM_Synthesize(benchmark::State& state, bool ik) {
    const Prepared& d = Data();
    const size_t i = static_cast<size_t>(state.range(0));
    synthesis::SynthesisParams params;
    params.foot_ik = ik;
    size_t frames = 0;
    for (auto _ : state) {
        const auto r = synthesis::Synthesize(*d.library, d.paths[i], d.segments[i], d.box, params);
        frames = r.frames.size();
        benchmark::DoNotOptimize(r.frames.data());
    }
    state.SetItemsProcessed(
        static_cast<int64_t>(state.iterations() * frames));  // items = output frames
    state.counters["frames"] = static_cast<double>(frames);
    state.counters["us_per_frame"] = benchmark::Counter(
        static_cast<double>(frames),
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert,
        benchmark::Counter::kIs1000);
    state.SetLabel(kScenes[i]);
}
BENCHMARK_CAPTURE(BM_Synthesize, with_ik, true)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Synthesize, without_ik, false)
    ->DenseRange(0, 3)
    ->Unit(benchmark::kMillisecond);

// Body-part mapping of a skeleton by its structure (issue 13's goal: under 1 ms), on the
// skeletons of the shared data, one per clip, mapped in turn.
void BM_MapByStructure(benchmark::State& state) {
    static const std::vector<mocap::Skeleton> skeletons = [] {
        const char* env = std::getenv("MOCAPNAV_MOCAP");
        const fs::path dir = env && *env ? fs::path(env) : core::DefaultDataDir() / "cmu";
        std::vector<mocap::Skeleton> out;
        for (const auto& e : mocap::ReadManifest(dir / "MANIFEST.tsv").entries)
            out.push_back(mocap::Skeleton::FromRaw(mocap::ReadBvhFile(dir / e.file).root));
        return out;
    }();
    size_t i = 0;
    std::string why;
    for (auto _ : state) {
        auto m = mocap::MapByStructure(skeletons[i++ % skeletons.size()], &why);
        benchmark::DoNotOptimize(m);
    }
    state.SetLabel(std::to_string(skeletons.size()) + " skeletons");
}
BENCHMARK(BM_MapByStructure)->Unit(benchmark::kMicrosecond);

// Retargeting (issue 13's goal: under 20 us an output frame): the CMU walk 02_01 onto the
// ACCAD skeleton (another rig, unit and rest pose), rotations, root and leg IK, one frame
// per iteration (Euler channels included).
void BM_RetargetFrame(benchmark::State& state) {
    const char* env = std::getenv("MOCAPNAV_MOCAP");
    const fs::path dir = env && *env ? fs::path(env) : core::DefaultDataDir() / "cmu";
    const mocap::Clip walk = mocap::LoadClipAnywhere(dir / "02_01.bvh", 0);
    const retarget::HumanoidSkeleton source = retarget::SkeletonOfClip(walk, "02_01");
    const retarget::HumanoidSkeleton target =
        retarget::LoadHumanoidSkeleton(dir.parent_path() / "accad" / "accad_female1_b03_walk1.bvh");
    const retarget::Retargeter r(source, target);
    std::vector<double> row(static_cast<size_t>(target.skeleton->num_channels()));
    anim::Pose pose;
    int f = 0;
    for (auto _ : state) {
        r.RetargetPose(anim::PoseFromChannels(*walk.skeleton, walk.row(f)), pose);
        anim::PoseToChannels(*target.skeleton, pose, nullptr, row.data());
        benchmark::DoNotOptimize(row.data());
        f = (f + 1) % walk.num_frames();
    }
    state.SetItemsProcessed(state.iterations());
    state.SetLabel(
        fmt::format("{} -> {} joints", walk.skeleton->num_joints(), target.skeleton->num_joints()));
}
BENCHMARK(BM_RetargetFrame)->Unit(benchmark::kMicrosecond);

}  // namespace
