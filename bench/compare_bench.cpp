// mocapnav compare's per-frame measures at the paper's 960x540, one core: what a comparison
// of the whole paper batch (about 930 frame pairs) costs, measure by measure. The frames are
// generated: a smooth gradient with 8-bit noise, the second a noisy copy of the first.

#include <random>

#include <benchmark/benchmark.h>

#include "compare/flip.h"
#include "compare/frame_metrics.h"
#include "compare/noise_test.h"

namespace mocapnav::compare {
namespace {

constexpr int kW = 960, kH = 540;

std::pair<Rgb8Image, Rgb8Image> Pair() {
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0, 3);
    Rgb8Image a{kW, kH, std::vector<std::uint8_t>(3 * kW * kH)}, b = a;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x)
            for (int c = 0; c < 3; ++c) {
                const size_t i = static_cast<size_t>(3 * (y * kW + x) + c);
                const double v = 40 + 0.15 * x + 0.2 * y + 10 * c;
                a.rgb[i] =
                    static_cast<std::uint8_t>(std::clamp(std::lround(v + noise(rng)), 0L, 255L));
                b.rgb[i] =
                    static_cast<std::uint8_t>(std::clamp(std::lround(v + noise(rng)), 0L, 255L));
            }
    return {a, b};
}

void BM_CompareFrames(benchmark::State& state) {
    const auto [a, b] = Pair();
    for (auto _ : state) benchmark::DoNotOptimize(CompareFrames(a, b, 0.02));
}
BENCHMARK(BM_CompareFrames)->Unit(benchmark::kMillisecond);

void BM_Ssim(benchmark::State& state) {
    const auto [a, b] = Pair();
    for (auto _ : state) benchmark::DoNotOptimize(Ssim(a, b));
}
BENCHMARK(BM_Ssim)->Unit(benchmark::kMillisecond);

void BM_Flip(benchmark::State& state) {
    const auto [a, b] = Pair();
    for (auto _ : state) benchmark::DoNotOptimize(MeanFlip(a, b));
}
BENCHMARK(BM_Flip)->Unit(benchmark::kMillisecond);

void BM_NoiseTest(benchmark::State& state) {
    const auto [a, b] = Pair();
    const StandardErrorImage se{kW, kH, 4, std::vector<float>(3 * kW * kH, 2.0f)};
    for (auto _ : state) benchmark::DoNotOptimize(NoiseTest(a, b, se, se, {}));
}
BENCHMARK(BM_NoiseTest)->Unit(benchmark::kMillisecond);

void BM_ReadPng(benchmark::State& state) {
    const auto [a, b] = Pair();
    const auto png = std::filesystem::temp_directory_path() / "mocapnav_compare_bench.png";
    WriteFrame(a, png);
    for (auto _ : state) benchmark::DoNotOptimize(ReadFrame(png));
    std::filesystem::remove(png);
}
BENCHMARK(BM_ReadPng)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace mocapnav::compare
