#pragma once
// The fuzz harnesses: one function per reader of outside input. Each feeds the bytes to the
// reader as a user's file would reach it; a clear InputError is the right answer to bad
// bytes, anything else (a crash, another exception, a sanitizer report) is a bug. libFuzzer
// runs them from fuzz/fuzz_main.cpp, and tests/fuzz/ replays every crash ever found.

#include <string>
#include <string_view>
#include <vector>

namespace mocapnav::fuzz {

using Harness = void (*)(std::string_view bytes);

struct NamedHarness {
    const char* name;  // "bvh", "manifest", "scene", "batch", "db_config", "motion_db", "roadmap",
                       // "tolerance"
    Harness run;
};

// Every harness, in a fixed order.
const std::vector<NamedHarness>& Harnesses();
// The harness of a name, or null.
Harness Find(std::string_view name);

// Moves the process into the harnesses' private folder, and hands the readers names relative
// to it. The folder's name is random (mkdtemp), and it would reach every path a reader
// compares, sorts or hashes, so a fixed-seed fuzzing run would not repeat itself from run to
// run nor from machine to machine. For the fuzzer's process only: paths given to it must
// then be absolute.
void WorkInTheHarnessFolder();

}  // namespace mocapnav::fuzz
