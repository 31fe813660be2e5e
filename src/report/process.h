#pragma once
// Running an external program (gnuplot, ffprobe) without a shell.

#include <string>
#include <vector>

namespace mocapnav::report {

struct ProcessResult {
    int exit_code = -1;  // -1 when the program could not be started
    std::string output;  // stdout and stderr together
};

// Runs argv[0] (looked up on PATH) with the arguments and waits for it.
ProcessResult RunProcess(const std::vector<std::string>& argv);
// True when a program of that name is on PATH.
bool ProgramOnPath(const std::string& name);

}  // namespace mocapnav::report
