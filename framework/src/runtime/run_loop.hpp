#pragma once
// Inside the runner: the state of one run and the steps of its loop, each in
// its own file (run_tasks.cpp: releases and assignment; run_goals.cpp: the
// window's goals; run_loop.cpp: planning and executing windows; runner.cpp:
// the checks of the inputs and the loop itself).
#include <cstdint>
#include <vector>

#include "parking.hpp"
#include "task_board.hpp"
#include "taut/runtime/grid_distances.hpp"
#include "taut/runtime/runner.hpp"

namespace taut {

// Sizes, ranges and distinct free starts: checked before anything is written.
Status check_run_inputs(const Grid& grid, const std::vector<Agent>& agents, const std::vector<CellId>& starts,
                        const RunnerOptions& options);
// Octile distance ignoring obstacles: a cheap progress measure for stalls.
float octile(const Grid& g, CellId a, CellId b);

class RunLoop {
 public:
  RunLoop(Pipeline& pipeline, const Grid& grid, TaskSource& source, TaskAssigner& assigner,
          const RunnerOptions& options, const std::vector<Agent>& agents, const std::vector<CellId>& starts,
          std::uint64_t seed, RunObserver& observer, RunStats& stats);

  Status run(std::int64_t steps, const Deadline& deadline);

 private:
  std::size_t open_tasks() const { return board_.open(); }
  // run_tasks.cpp
  Status release(std::int64_t step);
  Status assign(std::int64_t step);
  // run_goals.cpp
  void set_goals(std::int64_t step);
  CellId detour(std::size_t agent, std::int64_t step, const std::vector<std::uint8_t>& targeted);
  void park(std::size_t agent, CellId previous, std::vector<std::uint8_t>& targeted);
  // run_loop.cpp
  Query window_query(std::int64_t step) const;
  int cut(const DiscretePlan& raw, int commit) const;
  void count_window(const PipelineResult& r, double cpu_ms);
  Status execute_window(std::int64_t step, const PipelineResult& r, double cpu_ms);
  void arrive(std::size_t agent, CellId cell, StepRecord& rec);

  Pipeline& pipeline_;
  const Grid& grid_;
  TaskSource& source_;
  TaskAssigner& assigner_;
  const RunnerOptions& options_;
  const std::vector<Agent>& agents_;
  std::uint64_t seed_;
  RunObserver& observer_;
  RunStats& stats_;
  std::size_t n_;

  TaskBoard board_;
  GridDistances distances_;
  Parking parking_;
  std::vector<CellId> pos_;
  std::vector<std::int32_t> occupant_;  // cell -> agent or -1
  std::vector<CellId> goal_;            // this window's goal per agent
  std::vector<CellId> task_goal_;       // its next errand (progress is measured to it)
  std::vector<std::int32_t> waited_;    // steps on the current goal
  std::vector<float> best_;             // closest (octile) to the goal so far
  std::vector<std::int32_t> since_progress_;
  std::vector<std::uint8_t> stalled_;
  std::vector<std::int64_t> escape_until_;  // detouring until this step (-1: not)
  std::vector<std::int32_t> next_escape_;   // since_progress that allows the next detour
  std::vector<CellId> needed_;              // cells counted in parking_
  bool need_assign_ = true;
  int pending_errands_ = 0, pending_tasks_ = 0;
  std::size_t finished_since_release_ = 0;
};

}  // namespace taut
