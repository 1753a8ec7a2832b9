#pragma once
// The receding-horizon runner for lifelong task streams, after
//   J. Li, A. Tinka, S. Kiesel, J. W. Durham, T. K. S. Kumar, S. Koenig.
//   "Lifelong Multi-Agent Path Finding in Large-Scale Warehouses" (RHCR),
//   AAAI 2021,
// with the task model of the League of Robot Runners (tasks are ordered
// errands; a task may be reassigned until its first errand is reached).
//
// Plan time and wall time. The runner plans windows in plan time: a window of
// `window` (w >= h) steps from the end of the committed plan (every agent on
// a cell centre) towards the agents' current goals, of which the first
// `replan_every` (h) are committed (fewer when `replan_early` cuts the window
// at the first step where an agent's goal changes). Only committed steps are
// smoothed and repaired (Pipeline::run_window). An Executor
// (taut/runtime/executor.hpp; by default DependencyExecutor) then runs the
// committed steps in wall time: each agent advances one planned unit step per
// wall step as its delays (set_delays) and its dependencies on the others
// allow, and holds its position otherwise. Without delays the two clocks
// agree and the run is the plan.
//
// A new window is planned when some agent has executed every committed step
// and no agent lags more than `max_lag` steps behind the plan's end; while one
// does, the others hold (memory and the plan's lead stay bounded). Replanning
// starts from the committed plan's end, so it never undoes a step a lagging
// agent is bound to.
//
// Floor events (set_events, post): a breakdown (FloorEvent::Fail) takes the
// agent out of planning at once; it runs the steps it is committed to (at
// most a window: the others' committed steps are ordered around them) and
// then stands, an obstacle, on the cell where they end (its cell is blocked
// in the grid the pipeline plans on) until it recovers; the errands of its
// task not reached yet go back to the pool as a task. Agents whose errand a
// broken-down agent holds wait for it (blocked_waits).
//
// Map changes (Block, Unblock; run_map.cpp, run_cuts.cpp). The runner keeps
// the floor as it is now (the grid with the closed cells blocked); every
// stage plans on it, so closed cells are walls for PiBT-8's moves and disk
// rule, the smoother's and SIPP's obstacle checks and the window validator.
// Changes are applied at window boundaries: a block from the events file at
// step S at the boundary whose window reaches S (so every window planned to
// run at S or later avoids it), an unblock at the first boundary at or after
// S (cells reopen at S or later, never earlier), each after the file's
// earlier events on the same cells, and an event posted while
// the runner runs at the next boundary, from that boundary's step on (the
// observer's on_map_change says which; a posted event's own step is not
// used). When cells close:
//   - committed steps not executed yet that would take an agent's disk onto
//     a closed cell are cut: the agent stops on the last cell centre before
//     them and, in plan time, skips them once there (the executor sees them
//     done, so whoever waits for them is released); committed steps of
//     others that come within reach of that spot later, or that the
//     executor would run together with a cut step, are cut the same way;
//   - an agent whose committed plan ends on a closed cell is not planned by
//     the pipeline: it walks out, one orthogonal step per step over closed
//     cells (which nobody else's disk touches) to the nearest free cell, held
//     free for it by a stand-in in the window's query;
//   - a task not started whose first errand is closed is not assigned (it
//     waits in the pool for the cells to reopen); an agent on a closed cell
//     takes no new task; an agent whose next errand is closed or cut off
//     waits where it is (blocked_waits); a task whose every errand left is
//     closed or cut off from every agent is dropped (unreachable_tasks, one
//     warning line), and so is one released so;
//   - only the distance tables the change touches are rebuilt (the runner's
//     and the generator's; tables_rebuilt); the lanes are fitted once, to
//     the map at the start, so no aisle changes direction.
// The guarantee, checked by `taut validate RUN --events FILE --leave-within
// N` (taut/core/floor_check.hpp): from the step a change holds from, no
// agent's disk overlaps a closed cell, except an agent whose disk overlaps a
// cell closing at that step: it may cross the cells closing with it while it
// leaves, and is off them within N steps (its walk out, plus, under delays,
// its lag behind the plan and its delays). One exception under delays: an
// agent lagging on a smoothed segment that reaches a closed cell before its
// next cell centre cannot be stopped and finishes the segment (cuts_missed).
//
// What is observed, written, validated and counted is what was executed:
// executed windows (the wall steps between two plans) pass the exact
// validator before they are handed to the observer; a task counts as
// finished when the executed agent reaches its last errand. The task board
// runs in plan time (goals change as soon as the plan reaches an errand).
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "taut/core/agent.hpp"
#include "taut/core/deadline.hpp"
#include "taut/core/floor_event.hpp"
#include "taut/plugin/task_assigner.hpp"
#include "taut/plugin/task_source.hpp"
#include "taut/runtime/delay_source.hpp"
#include "taut/runtime/executor.hpp"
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
  // Execution: no new window while an agent lags more than this many steps
  // behind the committed plan's end (>= 0); the others hold meanwhile. It
  // bounds the steps queued per agent; set it above the longest delay (a
  // lag is a delay plus at most a window when hold_laggards is on).
  int max_lag = 100;
  // An agent still executing earlier windows when a window is planned is
  // planned to wait where its committed plan ends (and catches up by running
  // those waits at once); false: it is planned towards its goal like the
  // others, and the lag it gathered stays.
  bool hold_laggards = true;
  // A window holds in place (Query::held) the agents that cannot follow it:
  // those still executing earlier windows (with hold_laggards) and those
  // with a delay running when it is planned. The others plan around them
  // instead of through their cells, so nobody waits on their stale plans;
  // with hold_laggards, the cells a lagging agent has still to pass are
  // reserved for it too (stand-in held agents in the window's query).
  // false: they are planned (to wait, with hold_laggards) like the others.
  bool plan_around_held = true;
  // After a delay, the next window commits one step (replans at once).
  bool replan_after_delay = false;
  // Each executed window in which an agent held passes the exact validator
  // (false: handed on unchecked, for tests of unsafe executors).
  bool check_executed = true;
  double table_cache_mb = 256.0;   // the runner's distance tables
};

// One executed window (the wall steps between two plans), as it is made.
// Without delays it is the committed window; with them an agent may start or
// end it off a cell centre (on a smoothed segment).
struct ExecutedWindow {
  std::int64_t first_step = 0;  // the window starts at wall time first_step
  int steps = 0;                // executed steps
  // steps + 1 configurations: each agent's planned cell at the plan time it
  // has reached at each wall time.
  const DiscretePlan* raw = nullptr;
  const std::vector<Trajectory>* trajectories = nullptr;  // executed, validated
  double planning_ms = 0.0;
  const std::vector<StageTiming>* timings = nullptr;
};

struct StepRecord {
  std::int64_t step = 0;  // the step that ends at time step + 1
  int tasks_finished = 0;
  int errands_finished = 0;
  double planning_ms = 0.0;  // a window's planning time spread over its committed steps
  // The process's CPU time for the window (the runner's assignment and goals
  // included), spread over its steps: the figure that holds on a shared
  // machine, where wall-clock time includes waiting for a core.
  double cpu_ms = 0.0;
  int idle = 0;              // agents without a task after this step
  int stalled = 0;           // agents without progress for stall_steps
  std::size_t open = 0;      // released tasks not finished, after this step's releases
  // Every agent's cell after this step (executed: its planned cell at the
  // plan time it has reached).
  const std::vector<CellId>* positions = nullptr;
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_window(const ExecutedWindow&) {}
  virtual void on_step(const StepRecord&) {}
  // A map change (Block / Unblock) as applied: `step` is the step it holds
  // from (a posted one's: the window boundary it was applied at).
  virtual void on_map_change(const FloorEvent&) {}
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
  // Execution.
  std::int64_t delay_events = 0;
  std::int64_t delayed_agent_steps = 0;  // agent-steps held by a delay
  std::int64_t dependency_waits = 0;     // agent-steps held by the executor (with steps left)
  std::int64_t breakdowns = 0;
  std::int64_t map_changes = 0;
  std::int64_t tables_rebuilt = 0;       // distance tables rebuilt or repaired after map changes (runner's + generator's)
  std::int64_t blocked_waits = 0;        // agent-steps waiting for a blocked errand
  std::int64_t unreachable_tasks = 0;    // tasks dropped: every errand unreachable
  std::int64_t cut_agents = 0;           // agents whose committed steps a closure cut
  std::int64_t cuts_missed = 0;          // cuts not made: the agent was on a smoothed segment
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

  // Where delays come from (nullptr: none); it must outlive run().
  void set_delays(DelaySource* delays);
  // The execution model (nullptr: DependencyExecutor); it must outlive run().
  void set_executor(Executor* executor);
  // Floor events, applied at their steps.
  void set_events(std::vector<FloorEvent> events);
  // A floor event sent while the runner runs (from any thread): a breakdown
  // is applied at the next step boundary, a map change at the next window
  // boundary (see above).
  void post(const FloorEvent& e);

  // Runs `steps` wall steps from `starts` (one distinct free cell per agent;
  // InputError otherwise, before anything is written). Stops at the first
  // step after the deadline (Code::Timeout / Cancelled, with every executed
  // step already observed). Errors from the source, the assigner, the delay
  // source, the executor or the pipeline stop the run with their status.
  Status run(const std::vector<Agent>& agents, const std::vector<CellId>& starts, std::int64_t steps,
             std::uint64_t seed, const Deadline& deadline, RunObserver& observer, RunStats& stats);

 private:
  // Inside the run: takes the events posted so far.
  std::vector<FloorEvent> take_posted();
  Pipeline& pipeline_;
  const Grid& grid_;
  TaskSource& source_;
  TaskAssigner& assigner_;
  RunnerOptions options_;
  DelaySource* delays_ = nullptr;
  Executor* executor_ = nullptr;
  std::vector<FloorEvent> events_;
  std::mutex posted_mutex_;
  std::vector<FloorEvent> posted_;
};

}  // namespace taut
