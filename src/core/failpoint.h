#pragma once
// Failpoints: deliberate failures that tests use to prove a batch records every way a
// scenario can die. Inert unless MOCAPNAV_FAILPOINT is set, as
//   MOCAPNAV_FAILPOINT=<scenario>:<stage>:<action>[,<scenario>:<stage>:<action>...]
// with stage one of plan, segment, synthesize, render, encode and action one of abort, segv,
// hang or throw. `*` as the scenario matches every scenario.

#include <string>
#include <string_view>

namespace mocapnav::core {

// Names the scenario this process is running, the one failpoints match against.
void SetFailpointScenario(std::string name);

// Fires the failpoint set for (this process's scenario, stage), if any: abort() raises
// SIGABRT, segv dies by SIGSEGV, hang sleeps until killed, throw raises InternalError.
// Throws InputError when MOCAPNAV_FAILPOINT is malformed.
void Failpoint(std::string_view stage);

}  // namespace mocapnav::core
