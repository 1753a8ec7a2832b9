#include "elapsed_ticker.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "progress.hpp"

namespace taut::cli {

ElapsedTicker::ElapsedTicker(std::string what, double limit_s, bool enabled)
    : what_(std::move(what)), limit_s_(limit_s), tty_(::isatty(STDERR_FILENO) == 1) {
  if (enabled) thread_ = std::thread([this] { loop(); });
}

ElapsedTicker::~ElapsedTicker() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
  if (drawn_ && tty_) {
    std::fputs("\r\033[K", stderr);
    std::fflush(stderr);
  }
}

std::string ElapsedTicker::line(const std::string& what, double elapsed_s, double limit_s) {
  std::string s = what + ": " + Progress::format_seconds(elapsed_s) + " elapsed";
  if (std::isfinite(limit_s)) s += ", time limit " + Progress::format_seconds(limit_s);
  return s;
}

void ElapsedTicker::loop() {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  const std::chrono::seconds every(tty_ ? 1 : 10);
  std::unique_lock<std::mutex> lock(mutex_);
  for (Clock::time_point next = start + every;; next += every) {
    if (wake_.wait_until(lock, next, [this] { return stop_; })) return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    const std::string text = line(what_, elapsed, limit_s_);
    if (tty_) std::fprintf(stderr, "\r%s\033[K", text.c_str());
    else std::fprintf(stderr, "%s\n", text.c_str());
    std::fflush(stderr);
    drawn_ = true;
  }
}

}  // namespace taut::cli
