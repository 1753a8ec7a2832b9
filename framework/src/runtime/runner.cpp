// Runner: checks what it is given, then hands the run to RunLoop.
#include "taut/runtime/runner.hpp"

#include <algorithm>
#include <string>

#include "run_loop.hpp"
#include "taut/runtime/dependency_executor.hpp"

namespace taut {

Status check_run_inputs(const Grid& grid, const std::vector<Agent>& agents, const std::vector<CellId>& starts,
                        const RunnerOptions& o) {
  if (o.window < 1 || o.replan_every < 1 || o.replan_every > o.window)
    return Status::error(Code::ConfigError, "runner: need 1 <= replan_every <= window");
  if (starts.size() != agents.size())
    return Status::error(Code::InputError, "runner: " + std::to_string(agents.size()) + " agents but " +
                                               std::to_string(starts.size()) + " starts");
  std::vector<std::uint8_t> taken(grid.size(), 0);
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const CellId c = starts[i];
    if (c < 0 || c >= CellId(grid.size()))
      return Status::error(Code::InputError, "runner: agent " + std::to_string(i) + " starts off the map (cell " +
                                                 std::to_string(c) + ")");
    const Cell xy = grid.cell(c);
    const std::string at = "(" + std::to_string(xy.x) + ", " + std::to_string(xy.y) + ")";
    if (!grid.free(c))
      return Status::error(Code::InputError, "runner: agent " + std::to_string(i) + " starts on a blocked cell " + at);
    if (taken[c])
      return Status::error(Code::InputError, "runner: two agents start on " + at);
    taken[c] = 1;
  }
  return Status::success();
}

Runner::Runner(Pipeline& pipeline, const Grid& grid, TaskSource& source, TaskAssigner& assigner,
               RunnerOptions options)
    : pipeline_(pipeline), grid_(grid), source_(source), assigner_(assigner), options_(options) {}

Runner::~Runner() = default;

Status Runner::run(const std::vector<Agent>& agents, const std::vector<CellId>& starts,
                   std::int64_t steps, std::uint64_t seed, const Deadline& deadline,
                   RunObserver& observer, RunStats& stats) {
  if (Status st = check_run_inputs(grid_, agents, starts, options_); !st.ok()) return st;
  if (steps < 0) return Status::error(Code::InputError, "runner: a negative number of steps");
  if (options_.max_lag < 0) return Status::error(Code::ConfigError, "runner: max_lag must be >= 0");
  DependencyExecutor builtin;
  std::vector<FloorEvent> events = events_;
  std::stable_sort(events.begin(), events.end(),
                   [](const FloorEvent& a, const FloorEvent& b) { return a.step < b.step; });
  for (const FloorEvent& e : events)
    if (e.step < 0) return Status::error(Code::InputError, "runner: a floor event at a negative step");
  RunPlugs plugs{executor_ ? *executor_ : builtin, delays_, std::move(events), [this] { return take_posted(); }};
  RunLoop loop(pipeline_, grid_, source_, assigner_, options_, agents, starts, seed, observer, stats,
               std::move(plugs));
  return loop.run(steps, deadline);
}

void Runner::set_delays(DelaySource* delays) { delays_ = delays; }
void Runner::set_executor(Executor* executor) { executor_ = executor; }
void Runner::set_events(std::vector<FloorEvent> events) { events_ = std::move(events); }

void Runner::post(const FloorEvent& e) {
  std::lock_guard<std::mutex> lock(posted_mutex_);
  posted_.push_back(e);
}

std::vector<FloorEvent> Runner::take_posted() {
  std::lock_guard<std::mutex> lock(posted_mutex_);
  std::vector<FloorEvent> out;
  out.swap(posted_);
  return out;
}

}  // namespace taut
