#pragma once
// What built this binary and where it runs, for every report's provenance.

#include <filesystem>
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
// A fingerprint of the running executable's bytes and its plugins': a rebuilt binary is a
// changed input.
std::string ExecutableFingerprint();
// The source tree this binary was built from (scenes/, tests' fixtures).
std::filesystem::path SourceDir();
// Where the motion-capture data is looked for when neither --mocap nor MOCAPNAV_MOCAP says:
// `data/` in the source tree, which ci/demo and ci/test link to ../shared/mocap.
std::filesystem::path DefaultDataDir();

}  // namespace mocapnav::core
