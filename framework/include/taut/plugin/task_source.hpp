#pragma once
// Task source: feeds the receding-horizon runner the tasks that arrive while
// the robots move (a LoRR task file, a random stream, a warehouse system).
// Load a custom one like any plugin: `[tasks] type = "my_source"` in the
// lifelong config, TAUT_REGISTER_PLUGIN(MySource, "my_source", "...").
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "taut/core/grid.hpp"
#include "taut/core/status.hpp"
#include "taut/plugin/plugin.hpp"
#include "taut/plugin/task.hpp"

namespace taut {

// Values a run gives the source beside its config keys, which they replace
// when set (`taut run`: a LoRR problem's task file and numTasksReveal,
// --tasks FILE, --rate, --errands). A source reads those it knows; `taut run`
// sets rate and errands only for the built-in "random" source and refuses the
// flags for any other, so a source never has keys it does not read forced
// into its table.
struct TaskSourceOverrides {
  std::optional<std::string> file;      // "lorr", "timed_file": the task file
  std::optional<double> reveal;         // "lorr": numTasksReveal
  std::optional<double> rate;           // "random": tasks per step
  std::optional<std::int64_t> errands;  // "random": errands per task
};

struct TaskSourceContext {
  const Grid* grid = nullptr;
  std::string map_path;     // the map file the grid came from, if any
  std::size_t agents = 0;   // team size
  std::uint64_t seed = 0;   // the run's seed
  std::vector<CellId> starts;  // the agents' start cells (empty when not known)
  TaskSourceOverrides overrides;
};

class TAUT_API TaskSource : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::TaskSource;
  // Called once before the first release(): an instance serves one run
  // (`taut run` calls it; a program driving Runner::run calls it before).
  // Errors: InputError (file:line); UsageError for an override out of the
  // source's bounds (naming the value).
  virtual Status start(const TaskSourceContext& context) = 0;
  // Appends the tasks released at `step` (steps count from 0) to `out`,
  // leaving what `out` already holds. The runner calls release(0) before the
  // first window, then release(s) once for every executed step s = 1, 2, ...
  // in order. `finished` is how many tasks were finished since the previous
  // call; `open` how many released tasks are not finished yet.
  // Every task has at least one errand, and every errand is a free cell of
  // context.grid (the runner stops with InputError otherwise). The tasks are
  // a function of the context (its seed) and the calls' arguments: the same
  // seed gives the same run. Task ids and release steps need not be set: the
  // runner numbers tasks in release order and sets release_step = step.
  // taut/testing/task_source_contract.hpp checks all of this.
  virtual Status release(std::int64_t step, std::size_t finished, std::size_t open,
                         std::vector<Task>& out) = 0;
};

}  // namespace taut
