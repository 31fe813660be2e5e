// BVH parsing throughput on the largest shared clip, beside the time to merely read the same
// bytes from the (cached) file, so that the ratio parse/read is visible.
//   build/release/bench/bvh_parse_bench [--benchmark_repetitions=5]

#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "core/atomic_file.h"
#include "core/build_info.h"
#include "core/mapped_file.h"
#include "mocap/bvh.h"

namespace fs = std::filesystem;
using namespace mocapnav;

namespace {

fs::path LargestSharedClip() {
    const char* env = std::getenv("MOCAPNAV_MOCAP");
    const fs::path cmu = env && *env ? fs::path(env) : core::DefaultDataDir() / "cmu";
    fs::path best;
    std::uintmax_t size = 0;
    for (const fs::path& dir : {cmu, cmu.parent_path() / "extra"}) {
        if (!fs::exists(dir)) continue;
        for (const auto& e : fs::directory_iterator(dir)) {
            if (e.path().extension() == ".bvh" && e.file_size() > size) {
                size = e.file_size();
                best = e.path();
            }
        }
    }
    return best;
}

const fs::path& Clip() {
    static const fs::path p = LargestSharedClip();
    return p;
}

// Reading the bytes, three ways. A warm buffer is a page-cache memcpy; a fresh buffer is
// what a program pays to load a file once (on this VM every new 4 KiB page costs ~13 us);
// a populated mmap is how ReadBvhFile gets at the bytes.
void BM_ReadWarmBuffer(benchmark::State& state) {
    const int fd = ::open(Clip().c_str(), O_RDONLY);
    const size_t n = static_cast<size_t>(fs::file_size(Clip()));
    std::vector<char> buffer(n);
    for (auto _ : state) {
        benchmark::DoNotOptimize(::pread(fd, buffer.data(), n, 0));
        benchmark::ClobberMemory();
    }
    ::close(fd);
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * n));
    state.SetLabel(Clip().filename().string());
}
BENCHMARK(BM_ReadWarmBuffer)->Unit(benchmark::kMillisecond);

void BM_ReadFreshBuffer(benchmark::State& state) {
    const size_t n = static_cast<size_t>(fs::file_size(Clip()));
    for (auto _ : state) {
        const int fd = ::open(Clip().c_str(), O_RDONLY);
        void* p = ::mmap(nullptr, n, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        benchmark::DoNotOptimize(::pread(fd, p, n, 0));
        ::munmap(p, n);
        ::close(fd);
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * n));
}
BENCHMARK(BM_ReadFreshBuffer)->Unit(benchmark::kMillisecond);

void BM_MapAndTouch(benchmark::State& state) {
    for (auto _ : state) {
        const core::MappedFile file(Clip());
        long sum = 0;
        for (size_t i = 0; i < file.text().size(); i += 4096) sum += file.text()[i];
        benchmark::DoNotOptimize(sum);
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * fs::file_size(Clip())));
}
BENCHMARK(BM_MapAndTouch)->Unit(benchmark::kMillisecond);

void BM_ReadAndParse(benchmark::State& state) {
    size_t bytes = 0;
    for (auto _ : state) {
        const mocap::BvhDocument doc = mocap::ReadBvhFile(Clip());
        benchmark::DoNotOptimize(doc.motion.data());
        bytes += static_cast<size_t>(fs::file_size(Clip()));
    }
    state.SetBytesProcessed(static_cast<int64_t>(bytes));
}
BENCHMARK(BM_ReadAndParse)->Unit(benchmark::kMillisecond);

void BM_ParseFromMemory(benchmark::State& state) {
    const std::string text = core::ReadFile(Clip());
    for (auto _ : state) {
        const mocap::BvhDocument doc = mocap::ParseBvh(text, "bench.bvh");
        benchmark::DoNotOptimize(doc.motion.data());
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_ParseFromMemory)->Unit(benchmark::kMillisecond);

// Prints the ratio of parse throughput to raw read throughput after the usual table.
class RatioReporter : public benchmark::ConsoleReporter {
  public:
    void ReportRuns(const std::vector<Run>& runs) override {
        ConsoleReporter::ReportRuns(runs);
        for (const Run& r : runs) {
            if (r.run_type == Run::RT_Iteration || r.aggregate_name == "mean") {
                const auto it = r.counters.find("bytes_per_second");
                if (it != r.counters.end()) rates_[r.run_name.function_name] = it->second;
            }
        }
    }
    void Finalize() override {
        ConsoleReporter::Finalize();
        const double parse = rates_["BM_ReadAndParse"];
        std::printf(
            "\nread+parse (ReadBvhFile) %.0f MB/s, as a share of reading the same bytes (target >= "
            "25%%):\n",
            parse / 1e6);
        for (const char* name : {"BM_ReadFreshBuffer", "BM_MapAndTouch", "BM_ReadWarmBuffer"}) {
            const double read = rates_[name];
            if (read > 0)
                std::printf("  vs %-20s %8.0f MB/s: %6.1f%%\n", name, read / 1e6,
                            100.0 * parse / read);
        }
    }

  private:
    std::map<std::string, double> rates_;
};

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (Clip().empty()) {
        std::fprintf(stderr, "no shared BVH clips found (set MOCAPNAV_MOCAP)\n");
        return 1;
    }
    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();
    return 0;
}
