#pragma once
// Ctrl-C for long commands: the first SIGINT or SIGTERM raises one
// process-wide cancel flag (pass it to a taut::Deadline; work stops at its
// next check and the command exits 21 without writing its output); a second
// signal ends the process at once.
#include <atomic>

namespace taut::cli {

// Installs the handlers on first use (unblocking both signals, so one that
// was pending is taken at once) and returns the flag they raise.
const std::atomic<bool>* interrupt_flag();

// True once SIGINT or SIGTERM has arrived.
bool interrupted();

}  // namespace taut::cli
