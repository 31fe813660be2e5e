#include "core/build_info.h"

#include <vector>

#include "core/plugin.h"

#include <fstream>
#include <thread>

#include <fmt/format.h>

#include "core/rng.h"

namespace mocapnav::core {

const char* BuildType() { return MOCAPNAV_BUILD_TYPE; }

std::string CpuModel() {
    std::ifstream in("/proc/cpuinfo");
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("model name", 0) == 0) {
            const size_t colon = line.find(':');
            if (colon != std::string::npos)
                return line.substr(line.find_first_not_of(' ', colon + 1));
        }
    }
    return "unknown";
}

int HardwareThreads() {
    return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

std::string ExecutableFingerprint() {
    static const std::string fingerprint = [] {
        std::uint64_t h = 1469598103934665603ull;
        std::vector<std::filesystem::path> files = {"/proc/self/exe"};
        for (const auto& p : PluginFiles()) files.push_back(p);  // what it loads is it too
        for (const auto& file : files) {
            std::ifstream in(file, std::ios::binary);
            char buffer[1 << 16];
            while (in.read(buffer, sizeof(buffer)) || in.gcount() > 0) {
                h = HashCombine(
                    h, HashString(std::string_view(buffer, static_cast<size_t>(in.gcount()))));
            }
        }
        return fmt::format("{:016x}", h);
    }();
    return fingerprint;
}

}  // namespace mocapnav::core
