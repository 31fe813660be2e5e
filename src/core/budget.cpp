#include "core/budget.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>

namespace mocapnav::core {
namespace {

std::atomic<std::int64_t> g_deadline_ns{0};  // steady-clock time; 0: none
std::atomic<double> g_memory_limit_mb{0};    // resident set allowed; 0: none
std::atomic<std::int64_t> g_next_memory_check_ns{0};
std::atomic<int> g_spent{static_cast<int>(Budget::kLeft)};

std::int64_t NowNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

}  // namespace

double ResidentMegabytes() {
    std::FILE* f = std::fopen("/proc/self/statm", "r");
    if (!f) return 0;
    long size = 0, resident = 0;
    const int read = std::fscanf(f, "%ld %ld", &size, &resident);
    std::fclose(f);
    return read == 2 ? static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) /
                           (1024.0 * 1024.0)
                     : 0;
}

BudgetScope::BudgetScope(double seconds, double megabytes) {
    g_spent.store(static_cast<int>(Budget::kLeft));
    g_deadline_ns.store(seconds > 0 ? NowNs() + static_cast<std::int64_t>(seconds * 1e9) : 0);
    g_memory_limit_mb.store(megabytes > 0 ? ResidentMegabytes() + megabytes : 0);
    g_next_memory_check_ns.store(0);
}

BudgetScope::~BudgetScope() {
    g_deadline_ns.store(0);
    g_memory_limit_mb.store(0);
    g_spent.store(static_cast<int>(Budget::kLeft));
}

Budget BudgetSpent() {
    const auto spent = static_cast<Budget>(g_spent.load(std::memory_order_relaxed));
    if (spent != Budget::kLeft) return spent;
    const std::int64_t now = NowNs(), deadline = g_deadline_ns.load(std::memory_order_relaxed);
    Budget found = Budget::kLeft;
    if (deadline != 0 && now >= deadline) found = Budget::kTime;
    const double limit = g_memory_limit_mb.load(std::memory_order_relaxed);
    if (found == Budget::kLeft && limit > 0 &&
        now >= g_next_memory_check_ns.load(std::memory_order_relaxed)) {
        g_next_memory_check_ns.store(now + 10'000'000);
        if (ResidentMegabytes() > limit) found = Budget::kMemory;
    }
    if (found != Budget::kLeft) g_spent.store(static_cast<int>(found));
    return found;
}

}  // namespace mocapnav::core
