#include "progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace taut::cli {

using Clock = std::chrono::steady_clock;

Progress::Progress(std::string what, std::size_t total)
    : what_(std::move(what)), total_(total), tty_(::isatty(STDERR_FILENO) == 1), start_(Clock::now()) {
  draw(true);
}

std::string Progress::format_seconds(double s) {
  char buf[32];
  const long t = static_cast<long>(s + 0.5);
  if (t < 60) std::snprintf(buf, sizeof buf, "%lds", t);
  else if (t < 3600) std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t % 3600) / 60);
  return buf;
}

void Progress::finished(bool failed, const std::string& line) {
  ++done_;
  failed_ += failed;
  if (!tty_) {
    std::cerr << what_ << ": " << done_ << "/" << total_ << " " << line << '\n';
    return;
  }
  draw(true);
}

void Progress::tick() { draw(false); }

void Progress::draw(bool force) {
  if (!tty_) return;
  const Clock::time_point now = Clock::now();
  if (!force && now - last_draw_ < std::chrono::milliseconds(250)) return;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const int width = 30;
  const int filled = total_ ? static_cast<int>(width * done_ / total_) : width;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(width, '.');
  std::string eta = "--";
  if (done_ > 0 && done_ < total_) eta = format_seconds(elapsed / double(done_) * double(total_ - done_));
  if (done_ == total_) eta = "0s";
  std::fprintf(stderr, "\r%s [%s] %zu/%zu runs, %zu failed, %s elapsed, ETA %s\033[K", what_.c_str(),
               bar.c_str(), done_, total_, failed_, format_seconds(elapsed).c_str(), eta.c_str());
  std::fflush(stderr);
}

void Progress::done() {
  if (tty_) {
    draw(true);
    std::fputc('\n', stderr);
  }
}

}  // namespace taut::cli
