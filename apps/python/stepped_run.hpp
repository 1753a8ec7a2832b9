#pragma once
// taut.Runner's engine: the receding-horizon runner (taut/runtime/runner.hpp)
// on a worker thread, stepped from Python. The worker runs Runner::run for
// the run's whole length; after each executed step the observer counts it
// and, once the steps asked for are done, waits for the next step() (or for
// close()). Tasks come from Python: add_task() queues them and the run's task
// source releases the queue at the next step, in order, so the runner's task
// ids are the order of add_task() calls.
//
// Events. The runner reports counts per step; the events (which agent was
// given, reached or finished which task) are followed here from the
// assigner's answers and the executed cells, by the task board's rules: an
// agent reaches its task's next errand when it stands on it (errands on one
// cell together), also at the moment it is given the task. Each step's
// counts are checked against the runner's (InternalError if they differ).
// The Python runner has no delays, so the executed cells are the plan's.
//
// The worker never takes the GIL: add_task and the accessors lock a mutex,
// and step() is waited for with the GIL released (run_interruptible).
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "taut/runtime/lifelong_config.hpp"
#include "taut/runtime/runner.hpp"

namespace taut::python {

struct RunEvent {
  enum Kind { Assigned, Errand, Finished };
  std::int64_t step = 0;  // the run's clock: steps executed when it happened
  std::int32_t agent = 0;
  std::int64_t task = 0;  // the runner's id: the task's place in add_task order
  Kind kind = Assigned;
  int errand = 0;  // Errand: which of the task's errands (0-based)
};

// Registers the task source type "python" (a placeholder SteppedRun
// replaces), which the run's config override names.
void register_python_tasks(Registry& registry);

class SteppedRun : RunObserver {
 public:
  // `config` comes from load_lifelong_config; its task source and assigner
  // are replaced by the queue and a recording wrapper. Throws InputError for
  // starts that are not distinct free cells.
  SteppedRun(LifelongConfig config, std::shared_ptr<Grid> grid, std::vector<CellId> starts,
             std::uint64_t seed, std::int64_t steps, bool record);
  ~SteppedRun() override;

  // Queues a task (errands: free cells in one connected part of the map
  // that a robot stands in; InputError otherwise). Any thread.
  // Returns its id.
  std::int64_t add_task(std::vector<CellId> errands);
  // Runs n more steps (at most to the run's end) and returns once they are
  // executed or the run has stopped; `cancel` stops it (Ctrl-C). Throws the
  // run's error, Cancelled after the run was stopped.
  void step(std::int64_t n);
  // Ends the run at the next step boundary; the executed record is complete.
  void close();

  std::atomic<bool>& cancel_flag() { return cancel_; }
  std::vector<RunEvent> take_events();
  std::vector<CellId> positions();
  RunStats stats();
  std::int64_t steps_done();
  std::int64_t length() const { return total_; }
  std::size_t open_tasks();
  bool finished();
  // The executed trajectories of the windows finished so far (every step
  // once the run has ended); empty without `record`.
  std::vector<Trajectory> executed();
  const std::shared_ptr<Grid>& grid() const { return grid_; }
  const std::vector<Agent>& agents() const { return agents_; }
  const std::vector<CellId>& starts() const { return starts_; }
  double radius() const { return radius_; }

  // From the recording assigner, on the worker thread.
  void assigned(const AssignmentView& view, const std::vector<std::int32_t>& agent_of);
  // From the task source, on the worker thread.
  void release(std::vector<Task>& out);

 private:
  void on_window(const ExecutedWindow& w) override;
  void on_step(const StepRecord& r) override;
  void arrive(std::int32_t agent, CellId cell, std::int64_t when, int& errands, int& tasks);
  void work();
  void start();

  LifelongConfig config_;
  std::shared_ptr<Grid> grid_;
  std::vector<CellId> starts_;
  std::vector<Agent> agents_;
  double radius_ = 0.0;
  std::uint64_t seed_;
  std::int64_t total_;
  bool record_;
  std::unique_ptr<Runner> runner_;

  std::mutex mu_;
  std::condition_variable cv_;
  std::atomic<bool> cancel_{false};
  std::thread worker_;
  bool started_ = false, finished_ = false, closing_ = false, stepping_ = false;
  std::int64_t target_ = 0, done_ = 0;
  Status status_;
  RunStats run_stats_;  // the worker's
  RunStats stats_;      // as of the last step
  std::vector<CellId> positions_;
  std::vector<Trajectory> executed_;
  // Tasks: queued (not released yet), every task's errands by id, and the
  // board as followed here (each agent's task and its next errand).
  std::vector<Task> queue_;
  std::vector<std::vector<CellId>> errands_;
  std::vector<int> component_;   // connected part of the map per cell (the runner's connectivity)
  std::set<int> served_;         // the parts some robot stands in
  std::vector<std::int64_t> task_of_;
  std::vector<std::size_t> next_;
  std::vector<RunEvent> events_, pending_;
  int pending_errands_ = 0, pending_tasks_ = 0;
  std::int64_t finished_tasks_ = 0;
  std::string mismatch_;  // the first step whose counts differ from the runner's
};

}  // namespace taut::python
