// libFuzzer's entry point for one harness, chosen at build time (MOCAPNAV_HARNESS).

#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "harnesses.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    mocapnav::fuzz::WorkInTheHarnessFolder();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const mocapnav::fuzz::Harness harness = mocapnav::fuzz::Find(MOCAPNAV_HARNESS);
    if (!harness) std::abort();
    harness(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
