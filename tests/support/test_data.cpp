#include "support/test_data.h"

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
    const char* base = std::getenv("MOCAPNAV_TEST_TMP");
    fs::path dir = fs::path(base && *base ? base : fs::temp_directory_path().string()) /
                   "mocapnav_tests" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

}  // namespace mocapnav::testing
