// The receding-horizon loop: assign, set goals, plan a window, execute its
// committed steps (arrivals, releases, stalls), repeat.
#include "run_loop.hpp"

#include <algorithm>
#include <ctime>
#include <string>

namespace taut {

namespace {

double cpu_now_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

Status stopped(Code code, std::int64_t step) {
  return Status::error(code, "stopped after " + std::to_string(step) + " steps");
}

}  // namespace

RunLoop::RunLoop(Pipeline& pipeline, const Grid& grid, TaskSource& source, TaskAssigner& assigner,
                 const RunnerOptions& o, const std::vector<Agent>& agents, const std::vector<CellId>& starts,
                 std::uint64_t seed, RunObserver& observer, RunStats& stats)
    : pipeline_(pipeline), grid_(grid), source_(source), assigner_(assigner), options_(o), agents_(agents),
      seed_(seed), observer_(observer), stats_(stats), n_(agents.size()), board_(n_),
      distances_(grid, o.connectivity, std::size_t(o.table_cache_mb * 1048576.0)), parking_(grid),
      pos_(starts), occupant_(grid.size(), -1), goal_(n_, kNoCell), task_goal_(n_, kNoCell), waited_(n_, 0),
      best_(n_, 0.0f), since_progress_(n_, 0), stalled_(n_, 0), escape_until_(n_, -1), next_escape_(n_, 0) {
  for (std::size_t i = 0; i < n_; ++i) occupant_[starts[i]] = std::int32_t(i);
}

Query RunLoop::window_query(std::int64_t step) const {
  Query q;
  q.agents = agents_;
  q.starts = pos_;
  q.goals = goal_;
  q.seed = seed_ + std::uint64_t(step);
  q.horizon = options_.window;
  q.start_time = double(step);
  q.waited = waited_;
  for (std::size_t i = 0; i < n_; ++i)
    if (escape_until_[i] >= 0) q.waited[i] = 0;  // a detour yields
  return q;
}

// Where to cut the generator's window (replan_early), at most `commit`.
int RunLoop::cut(const DiscretePlan& raw, int commit) const {
  if (options_.replan_early == ReplanEarly::Off) return commit;
  const bool waiting = board_.unassigned() > 0;
  for (int k = 1; k < commit; ++k)
    for (std::size_t i = 0; i < n_; ++i) {
      if (raw.configs[k][i] != goal_[i] || !board_.has_task(std::int32_t(i))) continue;
      if (options_.replan_early == ReplanEarly::Goal) return k;
      if (waiting) return k;  // Assign: agent i may finish and take a waiting task
    }
  return commit;
}

void RunLoop::count_window(const PipelineResult& r, double cpu_ms) {
  stats_.cpu_ms += cpu_ms;
  ++stats_.replans;
  stats_.planning_ms += r.total_ms;
  for (const StageTiming& t : r.timings) stats_.stage_ms[t.stage] += t.ms;
  for (const auto& [k, v] : r.stats) stats_.stage_totals[k] += v;
}

// Agent `i` stands on `cell` after a step: errands, progress and stalls.
void RunLoop::arrive(std::size_t i, CellId c, StepRecord& rec) {
  occupant_[c] = std::int32_t(i);
  const bool had = board_.has_task(std::int32_t(i));
  board_.arrive(std::int32_t(i), c, rec.errands_finished, rec.tasks_finished);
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

Status RunLoop::execute_window(std::int64_t step, const PipelineResult& r, double cpu_ms) {
  const int done = r.raw.steps();
  observer_.on_window({step, done, &r.raw, &r.trajectories, r.total_ms, &r.timings});
  for (int k = 1; k <= done; ++k) {
    StepRecord rec;
    rec.step = step + k - 1;
    rec.planning_ms = r.total_ms / done;
    rec.cpu_ms = cpu_ms / done;
    rec.errands_finished = pending_errands_;
    rec.tasks_finished = pending_tasks_;
    pending_errands_ = pending_tasks_ = 0;
    for (std::size_t i = 0; i < n_; ++i) {
      if (occupant_[pos_[i]] == std::int32_t(i)) occupant_[pos_[i]] = -1;
      pos_[i] = r.raw.configs[k][i];
    }
    for (std::size_t i = 0; i < n_; ++i) arrive(i, pos_[i], rec);
    stats_.tasks_finished += rec.tasks_finished;
    stats_.errands_finished += rec.errands_finished;
    finished_since_release_ += std::size_t(rec.tasks_finished);
    for (std::size_t i = 0; i < n_; ++i) {
      rec.idle += !board_.has_task(std::int32_t(i));
      rec.stalled += stalled_[i];
    }
    if (Status st = release(step + k); !st.ok()) return st;
    rec.open = open_tasks();
    rec.positions = &pos_;
    observer_.on_step(rec);
  }
  return Status::success();
}

Status RunLoop::run(std::int64_t steps, const Deadline& deadline) {
  Status status = release(0);
  if (!status.ok()) return status;
  std::int64_t step = 0;
  while (step < steps) {
    if (deadline.expired()) {
      status = stopped(deadline.cancelled() ? Code::Cancelled : Code::Timeout, step);
      break;
    }
    const double cpu0 = cpu_now_ms();
    if (need_assign_)
      if (Status st = assign(step); !st.ok()) return st;
    set_goals(step);
    const int commit = int(std::min<std::int64_t>(options_.replan_every, steps - step));
    PipelineResult r = pipeline_.run_window(grid_, window_query(step), commit, deadline,
                                            [&](const DiscretePlan& raw) { return cut(raw, commit); });
    if (!r.status.ok()) {
      if ((r.status.code == Code::Cancelled || r.status.code == Code::Timeout) && deadline.expired()) {
        status = stopped(r.status.code, step);
        break;
      }
      return r.status;
    }
    const double cpu_ms = cpu_now_ms() - cpu0;
    count_window(r, cpu_ms);
    if (Status st = execute_window(step, r, cpu_ms); !st.ok()) return st;
    step += r.raw.steps();
    stats_.steps = step;
  }
  stats_.runner_tables_built = std::int64_t(distances_.tables_built());
  stats_.runner_tables_reused = std::int64_t(distances_.tables_reused());
  return status;
}

}  // namespace taut
