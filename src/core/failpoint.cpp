#include "core/failpoint.h"

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <sstream>

#include <fmt/format.h>

#include "core/error.h"

namespace mocapnav::core {
namespace {

std::mutex g_mutex;
std::string g_scenario;

constexpr std::string_view kStages[] = {"plan", "segment", "synthesize", "render", "encode"};
constexpr std::string_view kActions[] = {"abort", "segv", "hang", "throw"};

template <size_t N>
bool OneOf(std::string_view v, const std::string_view (&set)[N]) {
    for (std::string_view s : set)
        if (v == s) return true;
    return false;
}

[[noreturn]] void Act(std::string_view action, std::string_view stage) {
    std::fprintf(stderr, "failpoint: %.*s at stage %.*s\n", static_cast<int>(action.size()),
                 action.data(), static_cast<int>(stage.size()), stage.data());
    std::fflush(stderr);
    if (action == "abort") std::abort();
    if (action == "segv") {
        // The default action, not a sanitizer's handler: the process must die by SIGSEGV.
        std::signal(SIGSEGV, SIG_DFL);
        std::raise(SIGSEGV);
    }
    if (action == "hang") {
        for (;;) pause();
    }
    throw InternalError(fmt::format("failpoint: throw at stage {}", stage));
}

}  // namespace

void SetFailpointScenario(std::string name) {
    const std::lock_guard<std::mutex> lock(g_mutex);
    g_scenario = std::move(name);
}

void Failpoint(std::string_view stage) {
    const char* env = std::getenv("MOCAPNAV_FAILPOINT");
    if (!env || !*env) return;
    std::string scenario;
    {
        const std::lock_guard<std::mutex> lock(g_mutex);
        scenario = g_scenario;
    }
    std::stringstream all(env);
    for (std::string item; std::getline(all, item, ',');) {
        const size_t a = item.find(':'), b = a == std::string::npos ? a : item.find(':', a + 1);
        const std::string_view name = std::string_view(item).substr(0, a);
        const std::string_view at =
            b == std::string::npos ? "" : std::string_view(item).substr(a + 1, b - a - 1);
        const std::string_view action =
            b == std::string::npos ? "" : std::string_view(item).substr(b + 1);
        if (!OneOf(at, kStages) || !OneOf(action, kActions)) {
            throw InputError(fmt::format(
                "MOCAPNAV_FAILPOINT {}: expected <scenario>:<stage>:<action>, stage one of plan, "
                "segment, synthesize, render, encode, action one of abort, segv, hang, throw",
                item));
        }
        if (at == stage && (name == "*" || name == scenario)) Act(action, stage);
    }
}

}  // namespace mocapnav::core
