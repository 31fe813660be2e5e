#include "render/embree_isa.h"

#include <cstdlib>

#include <fmt/format.h>

#include "core/error.h"

namespace mocapnav::render {
namespace {

constexpr EmbreeIsa kAll[] = {EmbreeIsa::kSse42, EmbreeIsa::kAvx, EmbreeIsa::kAvx2,
                              EmbreeIsa::kAvx512};

std::string SupportedList() {
    std::string out;
    for (EmbreeIsa isa : SupportedIsas())
        out += fmt::format("{}{}", out.empty() ? "" : ", ", IsaName(isa));
    return out;
}

}  // namespace

const char* IsaName(EmbreeIsa isa) {
    switch (isa) {
        case EmbreeIsa::kSse42:
            return "sse4.2";
        case EmbreeIsa::kAvx:
            return "avx";
        case EmbreeIsa::kAvx2:
            return "avx2";
        case EmbreeIsa::kAvx512:
            return "avx512";
    }
    return "?";
}

bool CpuSupports(EmbreeIsa isa) {
    // __builtin_cpu_supports also checks that the OS saves the wider registers (XGETBV).
    switch (isa) {
        case EmbreeIsa::kSse42:
            return __builtin_cpu_supports("sse4.2");
        case EmbreeIsa::kAvx:
            return __builtin_cpu_supports("avx");
        case EmbreeIsa::kAvx2:
            return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                   __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2");
        case EmbreeIsa::kAvx512:
            // Embree 3's AVX-512 kernels are the Skylake-X set: F, DQ, CD, BW and VL.
            return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                   __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512bw") &&
                   __builtin_cpu_supports("avx512vl");
    }
    return false;
}

std::vector<EmbreeIsa> SupportedIsas() {
    std::vector<EmbreeIsa> out;
    for (EmbreeIsa isa : kAll)
        if (CpuSupports(isa)) out.push_back(isa);
    return out;
}

EmbreeIsa ResolveIsa(std::string_view requested, std::string_view where) {
    std::string name(requested);
    std::string from(where);
    if (name.empty()) {
        const char* env = std::getenv("MOCAPNAV_EMBREE_ISA");
        name = env && *env ? env : "auto";
        from = "MOCAPNAV_EMBREE_ISA";
    }
    if (name == "auto") {
        const std::vector<EmbreeIsa> all = SupportedIsas();
        if (all.empty())
            throw core::InputError("this CPU has none of Embree's ISAs (sse4.2 at least)");
        return all.back();
    }
    for (EmbreeIsa isa : kAll) {
        if (name != IsaName(isa)) continue;
        if (!CpuSupports(isa)) {
            throw core::InputError(
                fmt::format("{} {}: this CPU cannot run Embree's {} kernels (it can run: {})", from,
                            name, name, SupportedList()));
        }
        return isa;
    }
    throw core::InputError(
        fmt::format("{} {}: expected sse4.2, avx, avx2, avx512 or auto", from, name));
}

}  // namespace mocapnav::render
