#pragma once
// Execution: what happens to the runner's committed windows on the floor.
// The runner plans windows ahead (plan time); an Executor decides, one wall
// step at a time, which agents take their next planned unit step. An agent
// that does not go holds its position for the step. What the runner writes,
// validates and counts is what was executed (taut/runtime/runner.hpp).
//
// taut ships DependencyExecutor (taut/runtime/dependency_executor.hpp), safe
// under any delays. A user can plug in their own robot model, or feed in the
// progress real robots report, with Runner::set_executor. An executor must be
// safe itself: the runner checks executed windows with the exact validator
// (RunnerOptions::check_executed) and stops with InvalidPlan when one fails.
#include <cstdint>
#include <vector>

#include "taut/core/grid.hpp"
#include "taut/core/trajectory.hpp"

namespace taut {

// A committed window: plan time first_step .. first_step + steps. Agent i's
// trajectory starts where its previous committed window ended (the first
// window: at its start cell's centre) and ends on a cell centre.
struct CommittedWindow {
  const Grid* grid = nullptr;
  std::int64_t first_step = 0;
  int steps = 0;
  const std::vector<Trajectory>* trajectories = nullptr;  // in plan time
  const std::vector<double>* radii = nullptr;
};

class Executor {
 public:
  virtual ~Executor() = default;
  // Before the first window of a run.
  virtual void start(std::size_t agents) = 0;
  // Every committed window, in order.
  virtual void commit(const CommittedWindow& window) = 0;
  // Wall step `step` (time step .. step + 1). progress[i] is the plan time of
  // agent i's next unit step not executed yet (the end of the committed plan
  // when it has none left); held[i] = 1 for an agent that cannot move now
  // (delayed or broken down). Sets go[i] to the number of unit steps agent i
  // executes during this step, from progress[i] on: 0 holds it; k > 1 runs
  // k - 1 planned waits (steps without motion) at once, then one more step.
  // Only agents with that many committed steps left and not held may go (the
  // runner stops with PluginError otherwise).
  virtual void advance(std::int64_t step, const std::vector<std::int64_t>& progress,
                       const std::vector<std::uint8_t>& held, std::vector<std::uint8_t>& go) = 0;
};

}  // namespace taut
