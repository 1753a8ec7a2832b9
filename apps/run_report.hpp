#pragma once
// taut run's observer: writes each executed window to the plan output and a
// CSV row per step, keeps the per-step numbers the summary needs (a few
// numbers per step, never the trajectories), and shows progress: a bar with
// an ETA on a terminal, a line every 5 % otherwise. O(1) per step.
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "step_totals.hpp"
#include "taut/io/atomic_write.hpp"
#include "taut/io/compact_plan.hpp"
#include "taut/runtime/runner.hpp"

namespace taut::cli {

class RunReport : public RunObserver {
 public:
  RunReport(std::unique_ptr<CompactPlanWriter> plan, const std::string& csv_path, std::int64_t steps,
            bool quiet);
  ~RunReport() override;

  void on_window(const ExecutedWindow& w) override;
  void on_step(const StepRecord& r) override;
  // Ends a progress bar left mid-line (a run stopped early), so that what
  // follows starts on its own line.
  void end_progress();

  // Summary numbers (plan-file stats: numbers only) and the printed summary.
  Stats summary(const RunStats& s, std::size_t agents) const;
  std::string text(const Stats& summary, const RunStats& s) const;
  // Finishes the outputs (atomic renames); the CSV and the plan. Not
  // finishing them (destroying the report) leaves any old files as they were.
  void finish(const Stats& summary);
  // Windows executed so far (a run stopped before its first has nothing to write).
  std::size_t windows() const { return windows_; }

 private:
  std::unique_ptr<CompactPlanWriter> plan_;
  std::unique_ptr<AtomicWrite> csv_;
  std::int64_t steps_ = 0;
  bool quiet_ = false, tty_ = false;
  std::vector<float> step_ms_, step_cpu_ms_;
  std::vector<std::int32_t> step_tasks_;
  StepTotals totals_;
  std::size_t windows_ = 0;
  std::int64_t last_line_ = -1;
  bool bar_open_ = false;  // a bar is drawn and its line not ended
  std::chrono::steady_clock::time_point start_;
};

}  // namespace taut::cli
