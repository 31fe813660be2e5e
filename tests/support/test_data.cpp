#include "support/test_data.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>

#include "core/build_info.h"

namespace mocapnav::testing {
namespace fs = std::filesystem;

namespace {
fs::path FromEnvOr(const char* var, const fs::path& fallback) {
    const char* v = std::getenv(var);
    fs::path p = (v && *v) ? fs::path(v) : fallback;
    return fs::exists(p / "MANIFEST.tsv") ? p : fs::path();
}
}  // namespace

fs::path SharedCmuDir() { return FromEnvOr("MOCAPNAV_MOCAP", core::DefaultDataDir() / "cmu"); }

fs::path SharedExtraDir() {
    const fs::path cmu = SharedCmuDir();
    std::error_code ec;
    const fs::path beside =
        cmu.empty() ? fs::path() : fs::weakly_canonical(cmu, ec).parent_path() / "extra";
    return FromEnvOr("MOCAPNAV_EXTRA", beside);
}

bool DataRequired() {
    const char* v = std::getenv("MOCAPNAV_REQUIRE_DATA");
    return v && std::string(v) == "1";
}

fs::path ScratchDir(const std::string& name) {
    // One folder per process: ctest -j runs each test of a suite in its own process, and
    // every one of them sets the suite's fixture up in its scratch folder. Folders of
    // processes that have ended are removed.
    const char* base = std::getenv("MOCAPNAV_TEST_TMP");
    const fs::path parent = fs::path(base && *base ? base : fs::temp_directory_path().string()) /
                            "mocapnav_tests" / name;
    std::error_code ec;
    fs::create_directories(parent);
    for (const auto& e : fs::directory_iterator(parent, ec)) {
        const std::string n = e.path().filename().string();
        const long pid = std::strtol(n.c_str() + (n.rfind("pid", 0) == 0 ? 3 : 0), nullptr, 10);
        if (n.rfind("pid", 0) == 0 && pid > 0 && kill(static_cast<pid_t>(pid), 0) != 0 &&
            errno == ESRCH)
            fs::remove_all(e.path(), ec);
    }
    const fs::path dir = parent / ("pid" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

}  // namespace mocapnav::testing
