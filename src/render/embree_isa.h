#pragma once
// Which of Embree's kernel sets (its ISA) a device uses. Embree picks other kernels on other
// CPUs (16-wide packets run natively on AVX-512 and as two 8-wide halves on AVX2), so the ISA
// is chosen explicitly, recorded in every output, and each one can be tested on any machine
// whose CPU has it.

#include <string>
#include <string_view>
#include <vector>

namespace mocapnav::render {

enum class EmbreeIsa { kSse42, kAvx, kAvx2, kAvx512 };

// The name used on the command line, in MOCAPNAV_EMBREE_ISA and in outputs: "sse4.2", "avx",
// "avx2" or "avx512".
const char* IsaName(EmbreeIsa isa);

// Whether this CPU (and its operating system) can run the ISA's kernels.
bool CpuSupports(EmbreeIsa isa);

// Every ISA this CPU can run, slowest first.
std::vector<EmbreeIsa> SupportedIsas();

// Resolves a requested ISA: a name above, or "auto" (the best this CPU runs). An empty
// request falls back to the environment variable MOCAPNAV_EMBREE_ISA, then to "auto".
// Throws core::InputError for an unknown name or an ISA this CPU lacks, naming `where`
// (e.g. "--embree-isa") and the ISAs it does have.
EmbreeIsa ResolveIsa(std::string_view requested, std::string_view where = "--embree-isa");

}  // namespace mocapnav::render
