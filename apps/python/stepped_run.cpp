#include "stepped_run.hpp"

#include <string>
#include <utility>

#include "taut/io/instance.hpp"
#include "taut/plugin/descriptor.hpp"
#include "taut/runtime/registry.hpp"

namespace taut::python {

namespace {

// The tasks added from Python, released at the next step.
class QueuedTasks : public TaskSource {
 public:
  explicit QueuedTasks(SteppedRun& run) : run_(run) {}
  Status start(const TaskSourceContext&) override { return Status::success(); }
  Status release(std::int64_t, std::size_t, std::size_t, std::vector<Task>& out) override {
    run_.release(out);
    return Status::success();
  }

 private:
  SteppedRun& run_;
};

// The config's assigner, its answers seen by the run (for the events).
class RecordingAssigner : public TaskAssigner {
 public:
  RecordingAssigner(std::shared_ptr<TaskAssigner> inner, SteppedRun& run) : inner_(std::move(inner)), run_(run) {}
  Status assign(const AssignmentView& view, std::vector<std::int32_t>& agent_of) override {
    const Status st = inner_->assign(view, agent_of);
    if (st.ok() && agent_of.size() == view.tasks.size()) run_.assigned(view, agent_of);
    return st;
  }

 private:
  std::shared_ptr<TaskAssigner> inner_;
  SteppedRun& run_;
};

std::string at(const Grid& g, CellId c) {
  return "(" + std::to_string(g.x_of(c)) + ", " + std::to_string(g.y_of(c)) + ")";
}

// Stands for the queue while the config is read.
class Placeholder : public TaskSource {
 public:
  Status start(const TaskSourceContext&) override { return Status::success(); }
  Status release(std::int64_t, std::size_t, std::size_t, std::vector<Task>&) override { return Status::success(); }
};

const PluginDescriptor kPythonTasks = {
    kPluginAbiVersion, TAUT_BUILD_FINGERPRINT, static_cast<int>(PluginKind::TaskSource), "python",
    "tasks added from Python (taut.Runner.add_task)", []() -> Plugin* { return new Placeholder(); }};

}  // namespace

void register_python_tasks(Registry& registry) { registry.add_builtin(kPythonTasks); }

SteppedRun::SteppedRun(LifelongConfig config, std::shared_ptr<Grid> grid, std::vector<CellId> starts,
                       std::uint64_t seed, std::int64_t steps, bool record)
    : config_(std::move(config)), grid_(std::move(grid)), starts_(std::move(starts)), seed_(seed),
      total_(steps), record_(record) {
  const Grid& g = *grid_;
  std::vector<std::uint8_t> taken(g.size(), 0);
  for (std::size_t i = 0; i < starts_.size(); ++i) {
    const CellId c = starts_[i];
    if (c == kNoCell) throw Error(Code::InputError, "Runner: agent " + std::to_string(i) + " starts outside the map");
    if (!g.free(c))
      throw Error(Code::InputError, "Runner: agent " + std::to_string(i) + " starts on an obstacle " + at(g, c));
    if (taken[c]) throw Error(Code::InputError, "Runner: two agents start on " + at(g, c));
    taken[c] = 1;
  }
  radius_ = config_.pipeline.settings().radius;
  for (std::size_t i = 0; i < starts_.size(); ++i) agents_.push_back({static_cast<int>(i), radius_});
  config_.source = std::make_shared<QueuedTasks>(*this);
  config_.assigner = std::make_shared<RecordingAssigner>(config_.assigner, *this);
  runner_ = std::make_unique<Runner>(config_.pipeline, g, *config_.source, *config_.assigner, config_.runner);
  component_ = connected_components(g, config_.runner.connectivity);
  for (const CellId c : starts_) served_.insert(component_[std::size_t(c)]);
  positions_ = starts_;
  task_of_.assign(starts_.size(), -1);
  next_.assign(starts_.size(), 0);
  for (const CellId c : starts_) {
    Trajectory t;
    t.waypoints.push_back({0.0, double(g.x_of(c)), double(g.y_of(c))});
    executed_.push_back(std::move(t));
  }
}

SteppedRun::~SteppedRun() { close(); }

std::int64_t SteppedRun::add_task(std::vector<CellId> errands) {
  if (errands.empty()) throw Error(Code::InputError, "add_task: a task needs at least one errand");
  for (std::size_t k = 0; k < errands.size(); ++k) {
    if (errands[k] == kNoCell)
      throw Error(Code::InputError, "add_task: errand " + std::to_string(k) + " is outside the map");
    if (!grid_->free(errands[k]))
      throw Error(Code::InputError, "add_task: errand " + std::to_string(k) + " " + at(*grid_, errands[k]) +
                                        " is on an obstacle");
    // One robot visits every errand: all in one connected part of the map, one a robot stands in.
    const int part = component_[std::size_t(errands[k])];
    if (part != component_[std::size_t(errands[0])])
      throw Error(Code::InputError, "add_task: errand " + std::to_string(k) + " " + at(*grid_, errands[k]) +
                                        " cannot be reached from errand 0 " + at(*grid_, errands[0]));
    if (!served_.count(part))
      throw Error(Code::InputError, "add_task: errand " + std::to_string(k) + " " + at(*grid_, errands[k]) +
                                        " cannot be reached by any robot");
  }
  std::lock_guard<std::mutex> lock(mu_);
  Task t;
  t.errands = errands;
  queue_.push_back(std::move(t));
  errands_.push_back(std::move(errands));
  return std::int64_t(errands_.size()) - 1;
}

void SteppedRun::release(std::vector<Task>& out) {
  std::lock_guard<std::mutex> lock(mu_);
  for (Task& t : queue_) out.push_back(std::move(t));
  queue_.clear();
}

void SteppedRun::start() {
  started_ = true;
  worker_ = std::thread([this] { work(); });
}

void SteppedRun::work() {
  const Deadline deadline(Deadline::Clock::time_point::max(), &cancel_);
  Status st;
  try {
    st = runner_->run(agents_, starts_, total_, seed_, deadline, *this, run_stats_);
  } catch (const Error& e) {
    st = Status::error(e.code(), e.what());
  } catch (const std::exception& e) {
    st = Status::error(Code::InternalError, std::string("the runner threw: ") + e.what());
  }
  std::lock_guard<std::mutex> lock(mu_);
  status_ = st;
  stats_ = run_stats_;
  stats_.steps = done_;
  finished_ = true;
  cv_.notify_all();
}

void SteppedRun::step(std::int64_t n) {
  std::unique_lock<std::mutex> lock(mu_);
  if (n < 0) throw Error(Code::UsageError, "step: n must be >= 0");
  if (finished_ && !status_.ok() && status_.code != Code::Cancelled) throw Error(status_.code, status_.describe());
  if (done_ + n > total_)
    throw Error(Code::UsageError, "step: " + std::to_string(done_) + " of the run's " + std::to_string(total_) +
                                      " steps are done, " + std::to_string(n) + " more asked for (Runner's steps=)");
  if (finished_ || closing_)
    throw Error(Code::Cancelled, "the run was stopped after " + std::to_string(done_) + " steps");
  if (n == 0) return;
  if (stepping_) throw Error(Code::UsageError, "step: another thread is stepping this run");
  stepping_ = true;
  target_ = done_ + n;
  if (!started_) start();
  cv_.notify_all();
  // Done when the steps are executed (and, at the run's end, its last window written).
  cv_.wait(lock, [&] { return finished_ || (done_ >= target_ && done_ < total_); });
  stepping_ = false;
  if (!mismatch_.empty()) throw Error(Code::InternalError, mismatch_);
  if (finished_ && status_.code == Code::Cancelled)  // close() from another thread
    throw Error(Code::Cancelled, "the run was stopped after " + std::to_string(done_) + " steps");
  if (finished_ && !status_.ok()) throw Error(status_.code, status_.describe());
}

void SteppedRun::close() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    closing_ = true;
    cancel_ = true;
    cv_.notify_all();
  }
  if (worker_.joinable()) worker_.join();
}

// Agent `agent` stands on `cell` at time `when`: the task board's arrive().
void SteppedRun::arrive(std::int32_t agent, CellId cell, std::int64_t when, int& errands, int& tasks) {
  const std::int64_t t = task_of_[agent];
  if (t < 0) return;
  const std::vector<CellId>& e = errands_[std::size_t(t)];
  std::size_t& next = next_[agent];
  while (next < e.size() && e[next] == cell) {
    events_.push_back({when, agent, t, RunEvent::Errand, int(next)});
    ++next;
    ++errands;
  }
  if (next == e.size()) {
    events_.push_back({when, agent, t, RunEvent::Finished, 0});
    ++tasks;
    ++finished_tasks_;
    task_of_[agent] = -1;
    next_[agent] = 0;
  }
}

void SteppedRun::assigned(const AssignmentView& view, const std::vector<std::int32_t>& agent_of) {
  std::lock_guard<std::mutex> lock(mu_);
  std::vector<std::int32_t> took;
  for (std::size_t j = 0; j < view.tasks.size(); ++j) {  // release first, then take (tasks may trade agents)
    const std::int32_t before = view.agent_of[j];
    if (before == agent_of[j] || before < 0) continue;
    if (task_of_[before] == view.tasks[j]->id) task_of_[before] = -1, next_[before] = 0;
  }
  for (std::size_t j = 0; j < view.tasks.size(); ++j) {
    const std::int32_t a = agent_of[j];
    if (view.agent_of[j] == a || a < 0) continue;
    task_of_[a] = view.tasks[j]->id;
    next_[a] = 0;
    events_.push_back({view.step, a, view.tasks[j]->id, RunEvent::Assigned, 0});
    took.push_back(a);
  }
  // An agent may stand on its new task's first errand: the runner credits
  // it to the agent's next step.
  const std::size_t before = events_.size();
  for (const std::int32_t a : took) arrive(a, view.positions[a], view.step + 1, pending_errands_, pending_tasks_);
  pending_.insert(pending_.end(), events_.begin() + std::ptrdiff_t(before), events_.end());
  events_.resize(before);
}

void SteppedRun::on_step(const StepRecord& r) {
  std::unique_lock<std::mutex> lock(mu_);
  const std::int64_t when = r.step + 1;
  int errands = pending_errands_, tasks = pending_tasks_;
  for (RunEvent& e : pending_) events_.push_back(e);
  pending_.clear();
  pending_errands_ = pending_tasks_ = 0;
  positions_ = *r.positions;
  for (std::size_t i = 0; i < positions_.size(); ++i) arrive(std::int32_t(i), positions_[i], when, errands, tasks);
  if ((errands != r.errands_finished || tasks != r.tasks_finished) && mismatch_.empty())
    mismatch_ = "Runner: the events of step " + std::to_string(r.step) + " (" + std::to_string(errands) +
                " errands, " + std::to_string(tasks) + " tasks) differ from the runner's counts (" +
                std::to_string(r.errands_finished) + ", " + std::to_string(r.tasks_finished) + ")";
  done_ = when;
  stats_ = run_stats_;  // the worker's, copied where the main thread may read it
  stats_.steps = when;
  cv_.notify_all();
  // Wait for the next step() unless the run ends here.
  cv_.wait(lock, [&] { return closing_ || done_ < target_ || done_ >= total_; });
}

void SteppedRun::on_window(const ExecutedWindow& w) {
  std::lock_guard<std::mutex> lock(mu_);
  if (!record_) return;
  for (std::size_t i = 0; i < executed_.size(); ++i) {
    std::vector<Waypoint>& out = executed_[i].waypoints;
    for (const Waypoint& p : (*w.trajectories)[i].waypoints)
      if (p.t > out.back().t) out.push_back(p);
  }
}

std::vector<RunEvent> SteppedRun::take_events() {
  std::lock_guard<std::mutex> lock(mu_);
  std::vector<RunEvent> out;
  out.swap(events_);
  return out;
}

RunStats SteppedRun::stats() {
  std::lock_guard<std::mutex> lock(mu_);
  return stats_;
}

std::vector<CellId> SteppedRun::positions() {
  std::lock_guard<std::mutex> lock(mu_);
  return positions_;
}

std::int64_t SteppedRun::steps_done() {
  std::lock_guard<std::mutex> lock(mu_);
  return done_;
}

std::size_t SteppedRun::open_tasks() {
  std::lock_guard<std::mutex> lock(mu_);
  return errands_.size() - std::size_t(finished_tasks_);
}

bool SteppedRun::finished() {
  std::lock_guard<std::mutex> lock(mu_);
  return finished_ || closing_;
}

std::vector<Trajectory> SteppedRun::executed() {
  std::lock_guard<std::mutex> lock(mu_);
  return executed_;
}

}  // namespace taut::python
