#include "core/error.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdint>

#include <fmt/format.h>

namespace mocapnav::core {

std::string SourceLocation::ToString() const {
    const std::string& name = file.empty() ? std::string("<input>") : file;
    if (line <= 0) return name;
    if (column <= 0) return fmt::format("{}:{}", name, line);
    return fmt::format("{}:{}:{}", name, line, column);
}

InputError::InputError(SourceLocation where, const std::string& message)
    : std::runtime_error(where.ToString() + ": " + message),
      where_(std::move(where)),
      message_(message) {}

InputError::InputError(const std::string& message)
    : std::runtime_error(message), message_(message) {}

void ThrowInternal(const char* file, int line, const std::string& what) {
    throw InternalError(fmt::format("{}:{}: check failed: {}", file, line, what));
}

namespace {
std::atomic<bool> g_interrupted{false};
extern "C" void OnInterrupt(int) { g_interrupted.store(true); }
}  // namespace

void InstallInterruptHandler() {
    std::signal(SIGINT, OnInterrupt);
    std::signal(SIGTERM, OnInterrupt);
}

bool InterruptRequested() { return g_interrupted.load(std::memory_order_relaxed); }

void ThrowIfInterrupted() {
    if (InterruptRequested()) throw Interrupted();
}

}  // namespace mocapnav::core
