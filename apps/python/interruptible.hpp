#pragma once
// Runs C++ work without the GIL so that other Python threads run meanwhile,
// while the calling thread checks for signals every 10 ms: a Ctrl-C raises
// `cancel` (the work's deadline flag), the work stops at its next check, and
// KeyboardInterrupt is raised once it has returned.
#include <atomic>
#include <functional>

namespace taut::python {

void run_interruptible(std::atomic<bool>& cancel, const std::function<void()>& work);

}  // namespace taut::python
