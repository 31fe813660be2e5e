#include "core/log.h"

#include <spdlog/sinks/stdout_color_sinks.h>

namespace mocapnav::core {

spdlog::logger& Log() {
    static std::shared_ptr<spdlog::logger> logger = [] {
        auto l = spdlog::stderr_color_mt("mocapnav");
        l->set_pattern("%^[%l]%$ %v");
        l->set_level(spdlog::level::info);
        return l;
    }();
    return *logger;
}

void SetLogLevel(const std::string& level) { Log().set_level(spdlog::level::from_str(level)); }

}  // namespace mocapnav::core
