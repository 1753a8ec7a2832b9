// The receding-horizon loop in plan time: assign, set goals, plan and commit
// a window from the committed plan's end; in wall time, execute a step.
#include "run_loop.hpp"

#include <algorithm>
#include <ctime>
#include <string>

namespace taut {

double cpu_now_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

namespace {

Status stopped(Code code, std::int64_t step) {
  return Status::error(code, "stopped after " + std::to_string(step) + " steps");
}

}  // namespace

RunLoop::RunLoop(Pipeline& pipeline, const Grid& grid, TaskSource& source, TaskAssigner& assigner,
                 const RunnerOptions& o, const std::vector<Agent>& agents, const std::vector<CellId>& starts,
                 std::uint64_t seed, RunObserver& observer, RunStats& stats, RunPlugs plugs)
    : pipeline_(pipeline), grid_(grid), source_(source), assigner_(assigner), options_(o), agents_(agents),
      seed_(seed), observer_(observer), stats_(stats), plugs_(std::move(plugs)), n_(agents.size()), map_(grid), board_(n_),
      distances_(map_, o.connectivity, std::size_t(o.table_cache_mb * 1048576.0)), parking_(grid),
      pos_(starts), occupant_(grid.size(), -1), goal_(n_, kNoCell), task_goal_(n_, kNoCell), waited_(n_, 0),
      best_(n_, 0.0f), since_progress_(n_, 0), stalled_(n_, 0), escape_until_(n_, -1), next_escape_(n_, 0),
      credit_errands_(n_, 0), credit_tasks_(n_, 0), owed_(n_, 0), queue_(n_), progress_(n_, 0), cell_(starts),
      delayed_until_(n_, 0), broken_(n_, 0), broken_until_(n_, 0), lanes_(pipeline.settings().lanes),
      caught_(n_, 0), exit_path_(n_), jump_from_(n_, -1), jump_to_(n_, -1), exec_(n_) {
  // Map changes are applied at window boundaries, breakdowns at their steps.
  std::vector<FloorEvent> fails;
  for (const FloorEvent& e : plugs_.events)
    (e.kind == FloorEvent::Kind::Fail ? fails : map_events_).push_back(e);
  plugs_.events = std::move(fails);
  map_done_.assign(map_events_.size(), 0);
  if (lanes_.needs_fit()) lanes_.fit(grid_);
  for (std::size_t i = 0; i < n_; ++i) {
    occupant_[starts[i]] = std::int32_t(i);
    radii_.push_back(agents[i].radius);
    const Vec2 c = cell_centre(grid, starts[i]);
    exec_[i].waypoints = {{0.0, c.x(), c.y()}};
  }
  exec_raw_.configs = {starts};
}

Query RunLoop::window_query(const std::vector<std::int32_t>& active, const Grid& grid, int length) {
  Query q;
  q.seed = seed_ + std::uint64_t(plan_time_);
  q.horizon = options_.window;
  q.start_time = double(plan_time_);
  for (std::int32_t i : active) {
    q.agents.push_back(agents_[i]);
    q.starts.push_back(pos_[i]);
    CellId g = goal_[i];
    if (!grid.free(g) || !reachable(pos_[i], g)) {  // held by a broken-down agent, closed or cut off: it waits
      g = pos_[i];
      stats_.blocked_waits += length;
    }
    q.goals.push_back(g);
    q.waited.push_back(escape_until_[i] >= 0 ? 0 : waited_[i]);  // a detour yields
    q.held.push_back(plan_held_[i]);
  }
  for (const auto& [cell, owner] : reserved_) {  // stand-ins, dropped after the window
    if (broken_[std::size_t(owner)] || !grid.free(cell)) continue;
    q.agents.push_back(agents_[std::size_t(owner)]);
    q.starts.push_back(cell);
    const CellId g = goal_[std::size_t(owner)];
    q.goals.push_back(grid.free(g) && reachable(cell, g) ? g : cell);
    q.waited.push_back(0);
    q.held.push_back(1);
  }
  if (!q.any_held()) q.held.clear();
  if (lanes_.on()) q.lanes = lanes_;
  return q;
}

// Where to cut the generator's window (replan_early), at most `commit`.
int RunLoop::cut(const DiscretePlan& raw, int commit, const std::vector<std::int32_t>& active) const {
  if (options_.replan_early == ReplanEarly::Off) return commit;
  const bool waiting = board_.unassigned() > 0;
  for (int k = 1; k < commit; ++k)
    for (std::size_t j = 0; j < active.size(); ++j) {
      const std::size_t i = std::size_t(active[j]);
      if (raw.configs[k][j] != goal_[i] || !board_.has_task(std::int32_t(i)) || lagging(i) || plan_held_[i])
        continue;
      if (options_.replan_early == ReplanEarly::Goal) return k;
      if (waiting) return k;  // Assign: agent i may finish and take a waiting task
    }
  return commit;
}

// The pipeline plans the agents that can move on the map as it is now; a
// broken-down agent is an obstacle (its cell blocked) and stays where it
// is; an agent caught on a closed cell walks out (run_map.cpp).
PipelineResult RunLoop::plan_window(int length, const Deadline& deadline) {
  plan_exits(length);
  std::vector<std::int32_t> active;
  bool broken = false;
  for (std::size_t i = 0; i < n_; ++i) {
    broken |= broken_[i] != 0;
    if (!broken_[i] && !caught_[i]) active.push_back(std::int32_t(i));
  }
  const bool all = active.size() == n_;
  if (broken) {
    planning_grid_ = map_;
    for (std::size_t i = 0; i < n_; ++i)
      if (broken_[i]) planning_grid_.set_blocked(grid_.x_of(pos_[i]), grid_.y_of(pos_[i]), true);
  }
  const Grid& grid = broken ? planning_grid_ : map_;
  PipelineResult sub;
  if (active.empty()) {
    sub.raw.configs.assign(std::size_t(length) + 1, Configuration{});
    sub.status = Status::success();
  } else {
    sub = pipeline_.run_window(grid, window_query(active, grid, length), length, deadline,
                               [&](const DiscretePlan& raw) { return cut(raw, length, active); });
  }
  if (sub.status.ok() && sub.trajectories.size() > active.size()) {  // drop the stand-ins
    for (Configuration& c : sub.raw.configs) c.resize(active.size());
    sub.trajectories.resize(active.size());
  }
  if (all || !sub.status.ok()) return sub;
  // Back to every agent: the broken-down ones stand still, the caught ones
  // walk out.
  PipelineResult r = std::move(sub);
  const int done = r.raw.steps();
  std::vector<Configuration> configs(std::size_t(done) + 1, pos_);
  std::vector<Trajectory> trajectories(n_);
  std::vector<std::uint8_t> inactive(n_, 1);
  for (std::size_t j = 0; j < active.size(); ++j) {
    const std::size_t i = std::size_t(active[j]);
    inactive[i] = 0;
    for (int k = 0; k <= done; ++k) configs[std::size_t(k)][i] = r.raw.configs[std::size_t(k)][j];
    trajectories[i] = std::move(r.trajectories[j]);
  }
  for (std::size_t i = 0; i < n_; ++i)
    if (inactive[i]) {
      for (int k = 0; k <= done; ++k) place_inactive(i, done, configs[std::size_t(k)], std::size_t(k));
      trajectories[i] = inactive_trajectory(i, done);
    }
  r.raw.configs = std::move(configs);
  r.trajectories = std::move(trajectories);
  return r;
}

void RunLoop::count_window(const PipelineResult& r, double cpu_ms) {
  stats_.cpu_ms += cpu_ms;
  ++stats_.replans;
  stats_.planning_ms += r.total_ms;
  for (const StageTiming& t : r.timings) stats_.stage_ms[t.stage] += t.ms;
  for (const auto& [k, v] : r.stats) stats_.stage_totals[k] += v;
  const int done = r.raw.steps();
  spread_ms_ = r.total_ms / done;
  spread_cpu_ = cpu_ms / done;
  spread_left_ = done;
  exec_planning_ms_ += r.total_ms;
  last_timings_ = r.timings;
}

// Agent `i` stands on `cell` after a step of the plan: errands, progress and
// stalls, in plan time.
void RunLoop::arrive(std::size_t i, CellId c, int& errands, int& tasks) {
  occupant_[c] = std::int32_t(i);
  const bool had = board_.has_task(std::int32_t(i));
  board_.arrive(std::int32_t(i), c, errands, tasks);
  if (had && !board_.has_task(std::int32_t(i))) need_assign_ = true;
  if (!had) return;
  ++waited_[i];
  const float h = octile(grid_, c, task_goal_[i]);
  if (h < best_[i] - 1e-6f) {
    best_[i] = h;
    since_progress_[i] = 0;
    stalled_[i] = 0;
  } else if (++since_progress_[i] >= options_.stall_steps && !stalled_[i]) {
    stalled_[i] = 1;
    ++stats_.stalls;
  }
}

// Some agent has executed every committed step, and none lags too far.
bool RunLoop::time_to_plan(std::int64_t steps) const {
  if (plan_time_ >= steps) return false;
  if (n_ == 0) return true;
  const auto [lo, hi] = std::minmax_element(progress_.begin(), progress_.end());
  return *hi == plan_time_ && plan_time_ - *lo <= options_.max_lag;
}

// An agent still executing earlier windows (hold_laggards) or held by a delay
// at wall step `step` cannot follow the window as planned: with
// plan_around_held the window holds it in place (Query::held) and the others
// plan around it; without, it is planned to wait (its goal is its cell) but
// may be pushed. A lagging agent runs those waits at once when it gets there;
// the cells it still has to pass before then are reserved (reserved_), so
// nobody is planned into a cell it has not left yet.
void RunLoop::mark_held(std::int64_t step) {
  plan_held_.assign(n_, 0);
  reserved_.clear();
  for (std::size_t i = 0; i < n_; ++i) {
    const bool lags = options_.hold_laggards && lagging(i);
    if (options_.plan_around_held && (lags || delayed_until_[i] > step))
      plan_held_[i] = 1;
    else if (lags || broken_[i])
      goal_[i] = pos_[i];
  }
  if (!options_.plan_around_held || !options_.hold_laggards) return;
  taken_.resize(grid_.size(), 0);
  for (std::size_t i = 0; i < n_; ++i) taken_[pos_[i]] = 1;
  for (std::size_t i = 0; i < n_; ++i) {
    if (!lagging(i)) continue;
    auto reserve = [&](CellId c) {
      if (taken_[c]) return;
      taken_[c] = 1;
      reserved_.push_back({c, std::int32_t(i)});
    };
    reserve(cell_[i]);
    for (const PlannedStep& p : queue_[i]) reserve(p.cell);
  }
  for (std::size_t i = 0; i < n_; ++i) taken_[pos_[i]] = 0;
  for (const auto& [c, owner] : reserved_) taken_[c] = 0;
}

// Plans and commits the next window from the committed plan's end. `stop`:
// the deadline passed while planning (status says so).
Status RunLoop::plan(std::int64_t step, std::int64_t steps, const Deadline& deadline, bool& stop) {
  const double cpu0 = cpu_now_ms();
  const int every = delayed_since_plan_ && options_.replan_after_delay ? 1 : options_.replan_every;
  const int length = int(std::min<std::int64_t>(every, steps - plan_time_));
  apply_map_changes(step, length);
  if (need_assign_)
    if (Status st = assign(plan_time_); !st.ok()) return st;
  set_goals(plan_time_);
  mark_held(step);
  delayed_since_plan_ = false;
  PipelineResult r = plan_window(length, deadline);
  if (!r.status.ok()) {
    if ((r.status.code == Code::Cancelled || r.status.code == Code::Timeout) && deadline.expired()) {
      stop = true;
      return Status::error(r.status.code, r.status.message);
    }
    return r.status;
  }
  commit(r);
  count_window(r, cpu_now_ms() - cpu0);
  return Status::success();
}

Status RunLoop::run(std::int64_t steps, const Deadline& deadline) {
  Status status = release(0);
  if (!status.ok()) return status;
  plugs_.executor.start(n_);
  std::int64_t step = 0;
  while (step < steps) {
    if (deadline.expired()) {
      status = stopped(deadline.cancelled() ? Code::Cancelled : Code::Timeout, step);
      break;
    }
    if (time_to_plan(steps)) {
      if (Status st = emit_window(step); !st.ok()) return st;
      bool stop = false;
      if (Status st = plan(step, steps, deadline, stop); !st.ok()) {
        if (!stop) return st;
        status = stopped(st.code, step);
        break;
      }
    }
    if (Status st = execute_step(step); !st.ok()) return st;
    ++step;
    stats_.steps = step;
  }
  if (Status st = emit_window(step); !st.ok()) return st;
  stats_.runner_tables_built = std::int64_t(distances_.tables_built());
  stats_.runner_tables_reused = std::int64_t(distances_.tables_reused());
  for (const char* k : {"distance_tables_repaired", "distance_tables_dropped"})
    if (auto it = stats_.stage_totals.find(k); it != stats_.stage_totals.end())
      stats_.tables_rebuilt += std::int64_t(it->second);
  return status;
}

}  // namespace taut
