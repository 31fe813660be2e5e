#include "core/plugin.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <mutex>
#include <vector>

#include <fmt/format.h>

#include "core/error.h"

namespace mocapnav::core {
std::filesystem::path PluginDir() {
    if (const char* dir = std::getenv("MOCAPNAV_PLUGIN_DIR"); dir && *dir) return dir;
    return BuildTreePluginDir();
}

void* PluginSymbol(const std::string& name, const char* symbol) {
    static std::mutex mutex;
    static std::map<std::string, void*> handles;
    const std::lock_guard<std::mutex> lock(mutex);
    const std::filesystem::path file = PluginDir() / ("libmocapnav_" + name + ".so");
    void*& handle = handles[file.string()];
    if (!handle) {
        // RTLD_NOW: a plugin built against another library version fails here, not at a call.
        handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            const char* why = dlerror();
            throw InputError({file.string()},
                             fmt::format("cannot load mocapnav's {} plugin: {} (set "
                                         "MOCAPNAV_PLUGIN_DIR to the folder that holds it)",
                                         name, why ? why : "unknown error"));
        }
    }
    dlerror();
    void* address = dlsym(handle, symbol);
    if (!address) throw InputError({file.string()}, fmt::format("the plugin has no {}", symbol));
    return address;
}

std::vector<std::filesystem::path> PluginFiles() {
    std::vector<std::filesystem::path> out;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(PluginDir(), ec))
        if (e.path().extension() == ".so") out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace mocapnav::core
