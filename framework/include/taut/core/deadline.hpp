#pragma once
// A point in time after which work should stop, plus an optional cancel flag
// raised by another thread. Every plugin call receives one.
#include <atomic>
#include <chrono>
#include <limits>

namespace taut {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  Deadline() : at_(Clock::time_point::max()) {}
  explicit Deadline(Clock::time_point at, const std::atomic<bool>* cancel = nullptr)
      : at_(at), cancel_(cancel) {}

  static Deadline never() { return Deadline(); }
  static Deadline in_seconds(double s, const std::atomic<bool>* cancel = nullptr) {
    if (!(s < 1e9)) return Deadline(Clock::time_point::max(), cancel);
    return Deadline(Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(s)),
                    cancel);
  }

  bool cancelled() const { return cancel_ != nullptr && cancel_->load(std::memory_order_relaxed); }
  bool expired() const { return cancelled() || Clock::now() >= at_; }
  double remaining_seconds() const {
    if (at_ == Clock::time_point::max()) return std::numeric_limits<double>::infinity();
    return std::chrono::duration<double>(at_ - Clock::now()).count();
  }
  // A deadline no later than this one and no later than s seconds from now.
  Deadline within(double s) const {
    Deadline d = in_seconds(s, cancel_);
    if (at_ < d.at_) d.at_ = at_;
    return d;
  }
  Clock::time_point time_point() const { return at_; }
  const std::atomic<bool>* cancel_flag() const { return cancel_; }

 private:
  Clock::time_point at_;
  const std::atomic<bool>* cancel_ = nullptr;
};

}  // namespace taut
