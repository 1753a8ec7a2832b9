#pragma once
// Progress of a long command on stderr: a bar redrawn in place on a terminal
// (done / total, failed, ETA), plain lines otherwise (one per finished item).
#include <chrono>
#include <string>

namespace taut::cli {

class Progress {
 public:
  Progress(std::string what, std::size_t total);  // detects a terminal on stderr
  // One item finished; `line` describes it (printed when not a terminal).
  void finished(bool failed, const std::string& line);
  // Redraws the bar (a terminal only; at most a few times a second).
  void tick();
  void done();  // ends the bar's line

  static std::string format_seconds(double s);  // "42s", "3m05s", "1h02m"

 private:
  void draw(bool force);
  std::string what_;
  std::size_t total_, done_ = 0, failed_ = 0;
  bool tty_;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace taut::cli
