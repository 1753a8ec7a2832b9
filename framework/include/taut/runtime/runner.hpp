#pragma once
// The receding-horizon runner for lifelong task streams, after
//   J. Li, A. Tinka, S. Kiesel, J. W. Durham, T. K. S. Kumar, S. Koenig.
//   "Lifelong Multi-Agent Path Finding in Large-Scale Warehouses" (RHCR),
//   AAAI 2021,
// with the task model of the League of Robot Runners (tasks are ordered
// errands; a task may be reassigned until its first errand is reached).
//
// Every `replan_every` (h) steps the runner asks the pipeline for a window of
// `window` (w >= h) steps from the agents' cells towards their current goals
// and executes the first h (fewer when `replan_early` cuts the window at the
// first step where an agent's goal changes). Only executed steps are smoothed
// and repaired (Pipeline::run_window), so every window starts with all agents
// on cell centres; each executed window passes the exact validator before it
// is handed to the observer, and nothing of past windows is kept.
#include <cstdint>
#include <string>
#include <vector>

#include "taut/core/agent.hpp"
#include "taut/core/deadline.hpp"
#include "taut/plugin/task_assigner.hpp"
#include "taut/plugin/task_source.hpp"
#include "taut/runtime/pipeline.hpp"

namespace taut {

enum class ReplanEarly { Off, Assign, Goal };

struct RunnerOptions {
  int window = 5;                  // w: steps planned per window
  int replan_every = 5;            // h: steps executed per window, 1..w
  // Off: always h steps. Assign: cut the window at the first step where an
  // agent finishes a task while tasks wait. Goal: at the first step where any
  // agent reaches its current goal (its goal changes).
  ReplanEarly replan_early = ReplanEarly::Goal;
  bool park_idle = true;           // idle agents leave errand cells and aisles
  int stall_steps = 100;           // no progress for this long counts as a stall
  // Jams: a busy agent `escape_steps` steps without getting closer to its
  // errand leaves for a random free cell a few cells away, for at most
  // `escape_for` steps and at the lowest priority, then resumes (0: off).
  // Plain PIBT deadlocks where agents crowd a dead-end pocket: those inside
  // cannot leave while those outside, of ever higher priority, push in.
  int escape_steps = 0;
  int escape_for = 10;
  // false: the agent only yields (lowest priority) and keeps its goal, so no
  // new distance table is needed (large maps, where each costs a search).
  bool escape_detour = true;
  int connectivity = 8;            // of the runner's own distances (assignment, parking)
  double table_cache_mb = 256.0;   // the runner's distance tables
};

// One executed window, as it is made.
struct ExecutedWindow {
  std::int64_t first_step = 0;  // the window starts at time first_step
  int steps = 0;                // executed steps
  const DiscretePlan* raw = nullptr;                 // steps + 1 configurations
  const std::vector<Trajectory>* trajectories = nullptr;  // validated
  double planning_ms = 0.0;
  const std::vector<StageTiming>* timings = nullptr;
};

struct StepRecord {
  std::int64_t step = 0;  // the step that ends at time step + 1
  int tasks_finished = 0;
  int errands_finished = 0;
  double planning_ms = 0.0;  // the window's planning time spread over its steps
  // The process's CPU time for the window (the runner's assignment and goals
  // included), spread over its steps: the figure that holds on a shared
  // machine, where wall-clock time includes waiting for a core.
  double cpu_ms = 0.0;
  int idle = 0;              // agents without a task after this step
  int stalled = 0;           // agents without progress for stall_steps
  std::size_t open = 0;      // released tasks not finished, after this step's releases
  const std::vector<CellId>* positions = nullptr;  // every agent's cell after this step
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_window(const ExecutedWindow&) {}
  virtual void on_step(const StepRecord&) {}
};

struct RunStats {
  std::int64_t steps = 0;
  std::int64_t tasks_released = 0, tasks_finished = 0, errands_finished = 0;
  std::int64_t replans = 0;
  std::int64_t stalls = 0;  // stall events (an agent entering the stalled state)
  std::int64_t escapes = 0;  // detours started (escape_steps)
  std::int64_t reassignments = 0;
  std::int64_t parking_moves = 0;
  std::int64_t runner_tables_built = 0, runner_tables_reused = 0;
  double planning_ms = 0.0;
  double cpu_ms = 0.0;  // process CPU time of the windows, runner included
  Stats stage_ms;      // per stage id, summed over windows
  Stats stage_totals;  // the stages' own numeric stats, summed (distance_tables, ...)
};

class TAUT_API Runner {
 public:
  // `pipeline`, `grid`, `source` and `assigner` must outlive the runner.
  Runner(Pipeline& pipeline, const Grid& grid, TaskSource& source, TaskAssigner& assigner,
         RunnerOptions options);
  ~Runner();

  // Runs `steps` steps from `starts` (distinct free cells). Stops at the
  // first window boundary after the deadline (Code::Timeout / Cancelled,
  // with every executed window already observed). Errors from the source,
  // the assigner or the pipeline stop the run with their status.
  Status run(const std::vector<Agent>& agents, const std::vector<CellId>& starts, std::int64_t steps,
             std::uint64_t seed, const Deadline& deadline, RunObserver& observer, RunStats& stats);

 private:
  struct State;
  Pipeline& pipeline_;
  const Grid& grid_;
  TaskSource& source_;
  TaskAssigner& assigner_;
  RunnerOptions options_;
};

}  // namespace taut
