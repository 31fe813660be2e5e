// Motion database speed: building it from the shared clips (with and without BVH parsing),
// and classifying one segment (the paper: 0.018 s; target under 18 us on one core).
//   build/release/bench/motiondb_bench

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "core/build_info.h"
#include "mocap/clip_library.h"
#include "motiondb/behaviour_classifier.h"
#include "motiondb/motion_database.h"

namespace fs = std::filesystem;
using namespace mocapnav;
using namespace mocapnav::motiondb;

namespace {

fs::path CmuDir() {
    const char* env = std::getenv("MOCAPNAV_MOCAP");
    return env && *env ? fs::path(env) : core::DefaultDataDir() / "cmu";
}

const std::vector<mocap::LibraryClip>& Clips() {
    static const auto clips = mocap::LoadCollection(CmuDir(), "cmu", DatabaseConfig{}.labels);
    return clips;
}

const MotionDatabase& Db() {
    static const MotionDatabase db = [] {
        const DatabaseConfig c;
        return MotionDatabase::Build(MakeExamples(PrepareSourceClips(Clips(), c), c), c, "bench");
    }();
    return db;
}

void BM_BuildDatabaseWithParsing(benchmark::State& state) {
    const DatabaseConfig c;
    for (auto _ : state) {
        const auto clips = mocap::LoadCollection(CmuDir(), "cmu", c.labels);
        benchmark::DoNotOptimize(
            MotionDatabase::Build(MakeExamples(PrepareSourceClips(clips, c), c), c, "bench"));
    }
}
BENCHMARK(BM_BuildDatabaseWithParsing)->Unit(benchmark::kMillisecond);

void BM_BuildDatabaseFromParsedClips(benchmark::State& state) {
    const DatabaseConfig c;
    for (auto _ : state) {
        benchmark::DoNotOptimize(
            MotionDatabase::Build(MakeExamples(PrepareSourceClips(Clips(), c), c), c, "bench"));
    }
}
BENCHMARK(BM_BuildDatabaseFromParsedClips)->Unit(benchmark::kMillisecond);

void BM_KernelPcaFitOnly(benchmark::State& state) {
    const Eigen::MatrixXd rows = Db().HeightVectorRows();
    for (auto _ : state) benchmark::DoNotOptimize(FitKernelPca(rows, 3));
    state.SetLabel(std::to_string(rows.rows()) + " x " + std::to_string(rows.cols()));
}
BENCHMARK(BM_KernelPcaFitOnly)->Unit(benchmark::kMicrosecond);

// One segment's height vector (5 x 500): project on 3 axes, vote among the examples.
void BM_ClassifyHeightVector(benchmark::State& state) {
    const BehaviourClassifier classifier(Db());
    const Eigen::VectorXd query = Db().examples()[3].height_vector.array() + 0.02;
    for (auto _ : state) benchmark::DoNotOptimize(classifier.Classify(query));
}
BENCHMARK(BM_ClassifyHeightVector)->Unit(benchmark::kMicrosecond);

// The same from a segment's raw heights (5 x 180 frames): resample to m, time-centre, classify.
void BM_ClassifySegmentHeights(benchmark::State& state) {
    const BehaviourClassifier classifier(Db());
    const Eigen::MatrixXd heights = Eigen::MatrixXd::Random(5, 180).array() * 0.1 + 1.0;
    for (auto _ : state) benchmark::DoNotOptimize(classifier.ClassifyHeights(heights));
}
BENCHMARK(BM_ClassifySegmentHeights)->Unit(benchmark::kMicrosecond);

}  // namespace
