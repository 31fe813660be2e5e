#pragma once
// Runs the mocapnav binary as a user would, for end-to-end tests of commands.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace mocapnav::testing {

struct CliResult {
    int exit_code = -1;
    std::string output;  // stdout + stderr
};

// Runs `mocapnav args...` in `cwd` (the test's scratch folder by default).
CliResult RunCli(const std::vector<std::string>& args, const std::filesystem::path& cwd = {});
// `mocapnav args...` started, then sent `signal` once `ready(pid)` holds (polled every 20 ms, up
// to 60 s): how it ended, and how long after the signal.
struct SignalledRun {
    bool exited = false;  // by exit(), not killed by the signal
    int exit_code = -1;
    double seconds_after_signal = 0;
};
SignalledRun RunCliUntil(const std::vector<std::string>& args,
                         const std::function<bool(int pid)>& ready, int signal);
// Whether process `pid` has a handler of its own for `signal` (Linux: /proc/PID/status SigCgt).
bool CatchesSignal(int pid, int signal);

// Whether headless Chromium is installed, and whether a test must fail without it
// (MOCAPNAV_REQUIRE_BROWSER=1, as in CI) rather than skip.
bool ChromiumInstalled();
bool BrowserRequired();
// Opens a page in headless Chromium, saves a screenshot, returns its log.
std::string OpenInChromium(const std::filesystem::path& html, const std::filesystem::path& png);
// The lines of a Chromium log that tell of console errors or files that did not load.
std::string ConsoleErrors(const std::string& log);

// Width and height of a PNG file read from its IHDR chunk (0, 0 when not a PNG).
std::pair<int, int> PngSize(const std::filesystem::path& png);

}  // namespace mocapnav::testing
