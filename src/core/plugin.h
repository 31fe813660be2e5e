#pragma once
// Libraries that cost a program's start-up are loaded on first use, from a plugin of
// mocapnav's own: OpenImageIO alone brings 261 shared libraries and half a second before
// main() (its codecs, OpenCV, OpenVDB, DCMTK...), which every command paid, `--help` too. A
// plugin is a shared module (CMake MODULE) in PluginDir() that exports one function
// returning its table of entry points; the module that needs it casts the table to its own
// interface type.

#include <filesystem>
#include <string>
#include <vector>

namespace mocapnav::core {

// Where the plugins are: MOCAPNAV_PLUGIN_DIR when set, else the build tree's `plugins/`.
std::filesystem::path PluginDir();
// The build tree's `plugins/` (generated with the checkout's paths).
std::filesystem::path BuildTreePluginDir();

// The address of `symbol` in the plugin `name` (libmocapnav_<name>.so), loaded once per
// process (thread-safe). Throws core::InputError naming the file and the loader's error when
// it is missing or broken.
void* PluginSymbol(const std::string& name, const char* symbol);

// The plugins' files, for fingerprints of what a run depends on.
std::vector<std::filesystem::path> PluginFiles();

}  // namespace mocapnav::core
