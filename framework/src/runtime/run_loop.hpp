#pragma once
// Inside the runner: the state of one run and the steps of its loop, each in
// its own file (run_tasks.cpp: releases and assignment; run_goals.cpp: the
// window's goals; run_loop.cpp: planning windows in plan time;
// run_execute.cpp: executing them in wall time; run_map.cpp: map changes;
// runner.cpp: the checks of the inputs).
#include <cstdint>
#include <deque>
#include <functional>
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
// The process's CPU time in ms.
double cpu_now_ms();

struct RunPlugs {
  Executor& executor;
  DelaySource* delays = nullptr;
  std::vector<FloorEvent> events;                  // sorted by step
  std::function<std::vector<FloorEvent>()> posted;  // events posted during the run
};

class RunLoop {
 public:
  RunLoop(Pipeline& pipeline, const Grid& grid, TaskSource& source, TaskAssigner& assigner,
          const RunnerOptions& options, const std::vector<Agent>& agents, const std::vector<CellId>& starts,
          std::uint64_t seed, RunObserver& observer, RunStats& stats, RunPlugs plugs);

  Status run(std::int64_t steps, const Deadline& deadline);

 private:
  // Released tasks not finished by the executed agents.
  std::size_t open_tasks() const { return board_.open() + unexecuted_tasks_; }
  // run_tasks.cpp
  Status release(std::int64_t step);
  Status assign(std::int64_t step);
  // run_goals.cpp
  void set_goals(std::int64_t step);
  CellId detour(std::size_t agent, std::int64_t step, const std::vector<std::uint8_t>& targeted);
  void park(std::size_t agent, CellId previous, std::vector<std::uint8_t>& targeted);
  // run_events.cpp
  Status apply_events(std::int64_t step);
  Status apply(const FloorEvent& e, std::int64_t step);
  void fail(std::size_t agent, std::int32_t duration, std::int64_t step);
  // run_map.cpp
  // Applies the map changes due for a window of `length` steps planned at
  // wall step `step` (see runner.hpp).
  void apply_map_changes(std::int64_t step, int length);
  void change_cells(const FloorEvent& e, std::int64_t from);
  // Agents whose committed plan ends on a closed cell, and their way out
  // over the window's `length` steps (exit_path_); stand-ins reserve the
  // free cell each steps out to.
  void plan_exits(int length);
  // Agent i's path in a window of `done` steps: its exit, or standing still.
  void place_inactive(std::size_t agent, int done, Configuration& at_k, std::size_t k) const;
  Trajectory inactive_trajectory(std::size_t agent, int done) const;
  bool reachable(CellId from, CellId to) const;
  // run_cuts.cpp
  void cut_committed(const std::vector<CellId>& newly_closed);
  bool stop_point(std::size_t agent, std::size_t j, Vec2& at, CellId& cell) const;
  void skip_cut_steps();
  // Every one of `errands` closed, or in a region no agent stands in.
  bool unreachable(const std::vector<CellId>& errands) const;
  void drop_unreachable_tasks(std::int64_t step);
  // run_loop.cpp
  bool time_to_plan(std::int64_t steps) const;
  // `step`: the wall step the window is planned at.
  Status plan(std::int64_t step, std::int64_t steps, const Deadline& deadline, bool& stop);
  // Which agents the window holds in place (Query::held) planned at wall step `step`.
  void mark_held(std::int64_t step);
  // The agents the pipeline plans (not broken down), the grid it plans on
  // (broken-down agents' cells blocked) and their query.
  Query window_query(const std::vector<std::int32_t>& active, const Grid& grid, int length);
  int cut(const DiscretePlan& raw, int commit, const std::vector<std::int32_t>& active) const;
  PipelineResult plan_window(int length, const Deadline& deadline);
  void count_window(const PipelineResult& r, double cpu_ms);
  void arrive(std::size_t agent, CellId cell, int& errands, int& tasks);
  // run_execute.cpp
  void commit(const PipelineResult& r);
  Status execute_step(std::int64_t step);
  Status draw_delays(std::int64_t step, std::vector<std::uint8_t>& held);
  void hold(std::size_t agent, std::int64_t step);
  Status emit_window(std::int64_t step);

  bool lagging(std::size_t i) const { return progress_[i] < plan_time_; }

 public:
  // One committed unit step of an agent, waiting to be executed.
  struct PlannedStep {
    std::vector<Waypoint> piece;  // plan time a .. a + 1
    CellId cell = kNoCell;        // the raw plan's cell at a + 1
    int errands = 0, tasks = 0;   // finished when it is executed
  };

 private:

  Pipeline& pipeline_;
  const Grid& grid_;
  TaskSource& source_;
  TaskAssigner& assigner_;
  const RunnerOptions& options_;
  const std::vector<Agent>& agents_;
  std::uint64_t seed_;
  RunObserver& observer_;
  RunStats& stats_;
  RunPlugs plugs_;
  std::size_t n_;
  std::vector<double> radii_;

  // The floor as it is now: grid_ with the closed cells blocked.
  Grid map_;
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
  std::size_t finished_since_release_ = 0;

  // Plan time: the committed plan ends at plan_time_, with every agent on
  // pos_. The credits of an assignment (an agent already on its new task's
  // first errand) go to the agent's next committed step.
  std::int64_t plan_time_ = 0;
  std::vector<int> credit_errands_, credit_tasks_;
  std::size_t unexecuted_tasks_ = 0;  // finished in the plan, not yet executed
  std::vector<int> owed_;             // the same, per agent
  // Wall time: each agent's committed steps not executed, the plan time it
  // has reached, where it is, and until when it is delayed.
  std::vector<std::deque<PlannedStep>> queue_;
  std::vector<std::int64_t> progress_;
  std::vector<CellId> cell_;
  std::vector<std::int64_t> delayed_until_;
  std::vector<std::uint8_t> held_, go_, available_;
  // The agents the window being planned holds in place: lagging or delayed.
  std::vector<std::uint8_t> plan_held_;
  // Cells a lagging agent still has to pass (its committed steps not yet
  // executed, before the cell its plan ends on) and the agent: the window
  // holds a stand-in there, so the others do not plan into them.
  std::vector<std::pair<CellId, std::int32_t>> reserved_;
  std::vector<std::uint8_t> taken_;  // per cell, scratch of mark_held
  std::vector<DelayEvent> delay_events_;
  // Floor events: the file's (sorted by step) and how far they are applied;
  // broken-down agents and until when (INT64_MAX: for good).
  std::size_t next_event_ = 0;
  std::vector<std::uint8_t> broken_;
  std::vector<std::int64_t> broken_until_;
  Grid planning_grid_;
  // Map changes: the file's Block / Unblock events (sorted by step) and how
  // far they are applied; posted ones waiting for the next window; the
  // closed cells (free in grid_, blocked in map_), the connected regions of
  // map_ (empty while the map never changed), the lanes fitted to grid_
  // (kept as the map changes, so no aisle changes direction).
  std::vector<FloorEvent> map_events_;
  std::size_t next_map_event_ = 0;
  std::vector<std::uint8_t> map_done_;  // by map_events_: applied
  std::vector<FloorEvent> posted_map_;
  std::vector<CellId> closed_cells_;
  std::vector<int> region_;
  std::vector<std::uint8_t> staffed_;  // by region: some agent can get there
  // Cells reopened lately (until plan time reopened_until_): tasks on them
  // are assigned at most kReopenedPerWindow a window.
  static constexpr std::int64_t kReopenedFor = 100;
  static constexpr int kReopenedPerWindow = 256;
  std::vector<std::uint8_t> reopened_;
  std::int64_t reopened_until_ = 0;
  Lanes lanes_;
  // Agents caught on closed cells (not planned by the pipeline; they walk
  // out along exit_path_, one cell per step, over closed cells only) and
  // the distance of each closed cell to the nearest free one (-1: none).
  std::vector<std::uint8_t> caught_;
  bool had_caught_ = false;
  std::vector<std::vector<CellId>> exit_path_;
  std::vector<int> exit_dist_;
  // An agent whose committed steps were cut skips them in plan time when it
  // gets to the first one (-1: none).
  std::vector<std::int64_t> jump_from_, jump_to_;
  bool delayed_since_plan_ = false;
  // The executed window being made (since the last plan).
  std::int64_t exec_first_ = 0;
  std::vector<Trajectory> exec_;
  DiscretePlan exec_raw_;
  bool exec_check_ = false;  // an agent held: executed differs from planned
  double exec_planning_ms_ = 0.0;
  std::vector<StageTiming> last_timings_;
  // A window's planning time and CPU, spread over its committed steps.
  double spread_ms_ = 0.0, spread_cpu_ = 0.0;
  int spread_left_ = 0;
};

}  // namespace taut
