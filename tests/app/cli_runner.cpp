#include "app/cli_runner.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <thread>

extern char** environ;

namespace mocapnav::testing {

CliResult RunCli(const std::vector<std::string>& args, const std::filesystem::path& cwd) {
    std::string cmd;
    if (!cwd.empty()) cmd = "cd '" + cwd.string() + "' && ";
    cmd += "'" + std::string(MOCAPNAV_CLI) + "'";
    for (const std::string& a : args) cmd += " '" + a + "'";
    cmd += " 2>&1";
    CliResult r;
    FILE* pipe = ::popen(cmd.c_str(), "r");
    if (!pipe) return r;
    char buf[4096];
    size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof(buf), pipe)) > 0) r.output.append(buf, n);
    const int status = ::pclose(pipe);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

bool CatchesSignal(int pid, int signal) {
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    for (std::string line; std::getline(status, line);) {
        if (line.rfind("SigCgt:", 0) != 0) continue;
        const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
        return (mask >> (signal - 1)) & 1ull;
    }
    return false;
}

SignalledRun RunCliUntil(const std::vector<std::string>& args,
                         const std::function<bool(int pid)>& ready, int signal) {
    std::vector<std::string> all = {MOCAPNAV_CLI};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    SignalledRun r;
    pid_t pid = 0;
    if (posix_spawn(&pid, MOCAPNAV_CLI, nullptr, nullptr, argv.data(), environ) != 0) return r;
    for (int i = 0; i < 3000 && !ready(pid); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const auto signalled = std::chrono::steady_clock::now();
    ::kill(pid, signal);
    int status = 0;
    ::waitpid(pid, &status, 0);
    r.seconds_after_signal =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - signalled).count();
    r.exited = WIFEXITED(status);
    r.exit_code = r.exited ? WEXITSTATUS(status) : -1;
    return r;
}

std::pair<int, int> PngSize(const std::filesystem::path& png) {
    std::ifstream in(png, std::ios::binary);
    unsigned char h[24] = {};
    in.read(reinterpret_cast<char*>(h), 24);
    if (!in || h[1] != 'P' || h[2] != 'N' || h[3] != 'G') return {0, 0};
    auto be32 = [&](int o) { return (h[o] << 24) | (h[o + 1] << 16) | (h[o + 2] << 8) | h[o + 3]; };
    return {be32(16), be32(20)};
}

}  // namespace mocapnav::testing

namespace mocapnav::testing {

bool ChromiumInstalled() { return std::system("command -v chromium >/dev/null 2>&1") == 0; }

bool BrowserRequired() {
    const char* v = std::getenv("MOCAPNAV_REQUIRE_BROWSER");
    return v && std::string(v) == "1";
}

std::string OpenInChromium(const std::filesystem::path& html, const std::filesystem::path& png) {
    const std::string cmd =
        "timeout 120 chromium --headless --no-sandbox --disable-gpu --enable-logging=stderr "
        "--v=0 --window-size=1280,2400 --screenshot='" +
        png.string() + "' 'file://" + std::filesystem::absolute(html).string() + "' 2>&1";
    std::string output;
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) return "popen failed";
    char buffer[4096];
    for (size_t n; (n = fread(buffer, 1, sizeof(buffer), pipe)) > 0;) output.append(buffer, n);
    pclose(pipe);
    return output;
}

std::string ConsoleErrors(const std::string& log) {
    std::string errors;
    std::istringstream in(log);
    for (std::string line; std::getline(in, line);) {
        if (line.find("CONSOLE") != std::string::npos ||
            line.find("ERR_FILE_NOT_FOUND") != std::string::npos ||
            line.find("Failed to load resource") != std::string::npos)
            errors += line + "\n";
    }
    return errors;
}

}  // namespace mocapnav::testing
