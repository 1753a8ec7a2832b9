#pragma once
// Shows that a long single command is still working: on a terminal, one line
// on stderr redrawn every second from the first second on ("plan: generator,
// smoother, resolver: 12s elapsed, time limit 60s"), erased when the ticker
// ends; otherwise a plain line every 10 seconds. Nothing at all for work
// that ends within the first second (or the first 10 s off a terminal).
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace taut::cli {

class ElapsedTicker {
 public:
  // `what` heads the line; `limit_s` is the time limit shown (infinity: none).
  // A ticker that is not `enabled` does nothing.
  ElapsedTicker(std::string what, double limit_s, bool enabled);
  ~ElapsedTicker();  // stops the thread and erases the line
  ElapsedTicker(const ElapsedTicker&) = delete;
  ElapsedTicker& operator=(const ElapsedTicker&) = delete;

  // The line for `elapsed_s` seconds.
  static std::string line(const std::string& what, double elapsed_s, double limit_s);

 private:
  void loop();
  std::string what_;
  double limit_s_;
  bool tty_ = false;
  bool drawn_ = false;
  bool stop_ = false;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::thread thread_;
};

}  // namespace taut::cli
