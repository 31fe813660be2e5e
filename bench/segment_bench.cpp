// Segmentation and classification of planned paths on the four paper scenes.
// First a sweep of the segmentation margin n (the paper chose it "experimentally"): for each
// margin, the label sequences found against the paper's and the mean distance of the pieces
// to their nearest database example. Then the timings (paper: segmentation 0.0026 s on
// walk-around, 6.26 s on composite; classification 0.018 s per segment).
//   build/release/bench/segment_bench

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>

#include <fmt/format.h>
#include <tbb/global_control.h>

#include "core/build_info.h"
#include "mocap/clip_library.h"
#include "motiondb/behaviour_classifier.h"
#include "planner/planner.h"
#include "scene/scene.h"
#include "segment/path_segmenter.h"

namespace fs = std::filesystem;
using namespace mocapnav;

namespace {

const char* kScenes[] = {"walk-around", "walk-jump-walk", "walk-bend-walk", "composite"};
const planner::BoxHeights kNeutral = {0.12, 0.48, 0.97, 1.21, 1.38};

const motiondb::MotionDatabase& Db() {
    static const motiondb::MotionDatabase db = [] {
        const char* env = std::getenv("MOCAPNAV_MOCAP");
        const fs::path dir = env && *env ? fs::path(env) : core::DefaultDataDir() / "cmu";
        motiondb::DatabaseConfig c;
        const auto clips = mocap::LoadCollection(dir, "cmu", c.labels);
        return motiondb::MotionDatabase::Build(
            motiondb::MakeExamples(motiondb::PrepareSourceClips(clips, c), c), c, "bench");
    }();
    return db;
}

struct Planned {
    scene::Scene scene;
    planner::PlanResult plan;
};

const std::vector<Planned>& Paths() {
    static const std::vector<Planned> paths = [] {
        static const planner::BoxModelParams params =
            planner::BoxModelParams::FromPointHeights(kNeutral, 1.57);
        std::vector<Planned> v;
        for (const char* name : kScenes) {
            Planned p{
                scene::LoadScene(core::SourceDir() / "scenes" / (std::string(name) + ".yaml")), {}};
            planner::PlannerSettings settings;
            settings.seed = p.scene.seed;
            planner::Planner planner(p.scene, params, settings);
            p.plan = planner.Plan({p.scene.start.x, p.scene.start.y, p.scene.start.heading_rad},
                                  {p.scene.goal.x, p.scene.goal.y, p.scene.goal.heading_rad});
            v.push_back(std::move(p));
        }
        return v;
    }();
    return paths;
}

void PrintMarginSweep() {
    const motiondb::BehaviourClassifier classifier(Db());
    std::printf(
        "margin sweep (segmentation margin n -> labels found, * = beyond the reject distance %.2f; "
        "mean / max\n"
        "distance of the pieces to their nearest allowed example):\n",
        Db().reject_distance());
    for (double margin : {0.0, 0.17, 0.33, 0.5, 0.67, 0.83, 1.0}) {
        segment::SegmentationParams params;
        params.margin_s = margin;
        int matched = 0;
        double sum = 0, worst = 0;
        int count = 0;
        std::string detail;
        for (const Planned& p : Paths()) {
            const auto segs = segment::SegmentPath(p.plan.samples, kNeutral, 30, params);
            const auto classified =
                segment::ClassifySegments(p.plan.samples, segs, classifier, kNeutral,
                                          Db().config().vector, Db().config().cutting.window_s);
            std::vector<std::string> labels;
            for (const auto& c : classified) {
                labels.push_back(c.label + (c.beyond_reject ? "*" : ""));
                sum += c.classification.distance;
                worst = std::max(worst, c.classification.distance);
                ++count;
            }
            std::vector<std::string> plain;
            for (const auto& c : classified) plain.push_back(c.label);
            matched += plain == p.scene.expected_behaviours ? 1 : 0;
            detail += fmt::format(" {}", fmt::join(labels, "-"));
        }
        std::printf(
            "  n = %4.2f s (%2d frames): %d/4 scenes as in the paper, distance %.2f / %.2f;%s\n",
            margin, static_cast<int>(std::lround(margin * 30)), matched, sum / count, worst,
            detail.c_str());
    }
    std::printf("\n");
}

void BM_Segmentation(benchmark::State& state) {
    const Planned& p = Paths()[static_cast<size_t>(state.range(0))];
    size_t segments = 0;
    for (auto _ : state) {
        const auto s = segment::SegmentPath(p.plan.samples, kNeutral, 30, {});
        segments = s.size();
        benchmark::DoNotOptimize(s.data());
    }
    state.counters["segments"] = static_cast<double>(segments);
    state.counters["frames"] = static_cast<double>(p.plan.samples.size());
    state.SetLabel(p.scene.name);
}
BENCHMARK(BM_Segmentation)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

// Classification of every segment of a scene, per segment (height vector made from the
// segment's heights, projected, voted).
void BM_ClassifySegments(benchmark::State& state) {
    const Planned& p = Paths()[static_cast<size_t>(state.range(0))];
    const motiondb::BehaviourClassifier classifier(Db());
    const auto segs = segment::SegmentPath(p.plan.samples, kNeutral, 30, {});
    for (auto _ : state) {
        benchmark::DoNotOptimize(segment::ClassifySegments(p.plan.samples, segs, classifier,
                                                           kNeutral, Db().config().vector,
                                                           Db().config().cutting.window_s)
                                     .data());
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * segs.size()));
    state.counters["segments"] = static_cast<double>(segs.size());
    state.SetLabel(p.scene.name);
}
BENCHMARK(BM_ClassifySegments)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    PrintMarginSweep();
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
