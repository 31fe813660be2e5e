#pragma once
// A budget on a stage (planning): wall-clock seconds, and memory, the growth of the process's
// resident set since the budget began. For the budget's life, BudgetSpent() says which ran out,
// for the stage's long loops to poll as they poll the interrupt. One budget at a time per
// process (a batch runs each scenario in a process of its own); a limit <= 0 never runs out.

#include <string>

#include "core/error.h"

namespace mocapnav::core {

enum class Budget { kLeft, kTime, kMemory };

class BudgetScope {
  public:
    BudgetScope(double seconds, double megabytes);
    ~BudgetScope();
    BudgetScope(const BudgetScope&) = delete;
    BudgetScope& operator=(const BudgetScope&) = delete;
};

// What ran out first, once one has (it stays run out for the scope's life). The resident set
// is read at most every 10 ms, so polling is cheap.
Budget BudgetSpent();
// The resident set of this process now, in MB (2^20 bytes); 0 where it cannot be read.
double ResidentMegabytes();
// Whether long work should stop now: an interrupt came or the budget ran out.
inline bool StopRequested() { return InterruptRequested() || BudgetSpent() != Budget::kLeft; }

}  // namespace mocapnav::core
