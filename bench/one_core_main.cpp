// main() of the benchmarks whose targets are stated for one core: TBB limited to one thread.

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
