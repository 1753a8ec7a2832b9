// SIGINT / SIGTERM -> one cancel flag (see interrupt.hpp).
#include "interrupt.hpp"

#include <csignal>

#include "taut/io/input_file.hpp"

namespace taut::cli {

namespace {

std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the flag is set from a signal handler");

extern "C" void on_signal(int sig) {
  g_interrupted.store(true, std::memory_order_relaxed);
  std::signal(sig, SIG_DFL);  // a second signal ends the process
}

void install() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  // A parent may start us with the signals blocked: unblock them, so that one
  // already pending arrives now and cancels before any work starts.
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigprocmask(SIG_UNBLOCK, &set, nullptr);
  set_input_cancel_flag(&g_interrupted);  // Ctrl-C also stops a long read
}

}  // namespace

const std::atomic<bool>* interrupt_flag() {
  static const bool installed = (install(), true);
  (void)installed;
  return &g_interrupted;
}

bool interrupted() { return g_interrupted.load(std::memory_order_relaxed); }

}  // namespace taut::cli
