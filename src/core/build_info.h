#pragma once
// What built this binary and where it runs, for every report's provenance.

#include <string>

namespace mocapnav::core {

// `git describe --always --dirty` of the source tree at build time.
extern const char* const kGitRevision;
// CMAKE_BUILD_TYPE, with "+asan" when sanitizers are on.
const char* BuildType();
// The CPU model from /proc/cpuinfo ("unknown" elsewhere).
std::string CpuModel();
// Hardware threads.
int HardwareThreads();
// A fingerprint of the running executable's bytes: a rebuilt binary is a changed input.
std::string ExecutableFingerprint();

}  // namespace mocapnav::core
