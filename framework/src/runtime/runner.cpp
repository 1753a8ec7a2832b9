// The receding-horizon loop: assign, set goals, plan a window, execute its
// committed steps (arrivals, releases, stalls), repeat.
#include "taut/runtime/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <unordered_set>

#include "parking.hpp"
#include "task_board.hpp"
#include "taut/runtime/grid_distances.hpp"

namespace taut {

namespace {

// Octile distance ignoring obstacles: a cheap progress measure for stalls.
float octile(const Grid& g, CellId a, CellId b) {
  const int dx = std::abs(g.x_of(a) - g.x_of(b)), dy = std::abs(g.y_of(a) - g.y_of(b));
  return float(std::max(dx, dy) + (M_SQRT2 - 1.0) * std::min(dx, dy));
}

double cpu_now_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

Status from_exception(const char* who, const std::exception& e) {
  if (const auto* err = dynamic_cast<const Error*>(&e)) return Status::error(err->code(), err->what());
  return Status::error(Code::PluginError, std::string(who) + " threw: " + e.what());
}

}  // namespace

struct Runner::State {
  State(const Grid& grid, std::size_t n, const RunnerOptions& o)
      : board(n), distances(grid, o.connectivity, std::size_t(o.table_cache_mb * 1048576.0)),
        parking(grid), occupant(grid.size(), -1), goal(n, kNoCell), task_goal(n, kNoCell), waited(n, 0),
        best(n, 0.0f), since_progress(n, 0), stalled(n, 0), escape_until(n, -1), next_escape(n, 0) {}

  TaskBoard board;
  GridDistances distances;
  Parking parking;
  std::vector<CellId> pos;
  std::vector<std::int32_t> occupant;  // cell -> agent or -1
  std::vector<CellId> goal;            // this window's goal per agent
  std::vector<CellId> task_goal;       // its next errand (progress is measured to it)
  std::vector<std::int32_t> waited;    // steps on the current goal
  std::vector<float> best;             // closest (octile) to the goal so far
  std::vector<std::int32_t> since_progress;
  std::vector<std::uint8_t> stalled;
  std::vector<std::int64_t> escape_until;  // detouring until this step (-1: not)
  std::vector<std::int32_t> next_escape;   // since_progress that allows the next detour
  bool need_assign = true;
  int pending_errands = 0, pending_tasks = 0;
  std::size_t finished_since_release = 0;
};

Runner::Runner(Pipeline& pipeline, const Grid& grid, TaskSource& source, TaskAssigner& assigner,
               RunnerOptions options)
    : pipeline_(pipeline), grid_(grid), source_(source), assigner_(assigner), options_(options) {}

Runner::~Runner() = default;

Status Runner::run(const std::vector<Agent>& agents, const std::vector<CellId>& starts,
                   std::int64_t steps, std::uint64_t seed, const Deadline& deadline,
                   RunObserver& observer, RunStats& stats) {
  const std::size_t n = agents.size();
  if (options_.window < 1 || options_.replan_every < 1 || options_.replan_every > options_.window)
    return Status::error(Code::ConfigError, "runner: need 1 <= replan_every <= window");
  State s(grid_, n, options_);
  s.pos = starts;
  for (std::size_t i = 0; i < n; ++i) s.occupant[starts[i]] = std::int32_t(i);

  auto release = [&](std::int64_t step) -> Status {
    std::vector<Task> fresh;
    Status st;
    try {
      st = source_.release(step, s.finished_since_release, s.board.open(), fresh);
    } catch (const std::exception& e) {
      st = from_exception("task source", e);
    }
    if (!st.ok()) return st;
    s.finished_since_release = 0;
    for (Task& t : fresh) {
      if (t.errands.empty()) return Status::error(Code::InputError, "task source: a task with no errands");
      for (CellId c : t.errands)
        if (!grid_.free(c)) return Status::error(Code::InputError, "task source: an errand off the free cells");
      t.release_step = step;
      s.board.add(std::move(t));
      ++stats.tasks_released;
      s.need_assign = true;
    }
    return Status::success();
  };

  auto assign = [&](std::int64_t step) -> Status {
    AssignmentView view;
    view.grid = &grid_;
    view.step = step;
    view.positions = s.pos;
    view.task_of.assign(n, -1);
    view.busy.assign(n, 0);
    s.board.unstarted(view.tasks, view.agent_of);
    for (std::size_t j = 0; j < view.tasks.size(); ++j)
      if (view.agent_of[j] >= 0) view.task_of[view.agent_of[j]] = std::int32_t(j);
    view.goals.assign(n, kNoCell);
    for (std::size_t i = 0; i < n; ++i) {
      view.busy[i] = s.board.busy(std::int32_t(i));
      view.goals[i] = s.board.goal(std::int32_t(i));
    }
    view.nearest_agent = [&](CellId cell, const std::function<bool(std::int32_t)>& eligible,
                             double max_distance) -> std::int32_t {
      const CellId c = s.distances.nearest(
          cell, [&](CellId c) { return s.occupant[c] >= 0 && eligible(s.occupant[c]); },
          float(max_distance));
      return c == kNoCell ? -1 : s.occupant[c];
    };
    view.nearest_cell = [&](CellId from, const std::function<bool(CellId)>& accept, double max_distance) {
      return s.distances.nearest(from, accept, float(max_distance));
    };
    std::vector<std::int32_t> agent_of;
    Status st;
    try {
      st = assigner_.assign(view, agent_of);
    } catch (const std::exception& e) {
      st = from_exception("task assigner", e);
    }
    if (!st.ok()) return st;
    if (agent_of.size() != view.tasks.size())
      return Status::error(Code::PluginError, "task assigner returned a wrong-sized assignment");
    std::vector<std::uint8_t> taken(n, 0);
    for (std::int32_t a : agent_of) {
      if (a < -1 || a >= std::int32_t(n) || (a >= 0 && (view.busy[a] || taken[a])))
        return Status::error(Code::PluginError, "task assigner gave an agent two tasks or a busy agent");
      if (a >= 0) taken[a] = 1;
    }
    stats.reassignments += s.board.apply(view.tasks, agent_of);
    // An agent may stand on its new task's first errand already.
    for (std::int32_t a : s.board.changed()) s.board.arrive(a, s.pos[a], s.pending_errands, s.pending_tasks);
    s.need_assign = false;
    return Status::success();
  };

  // This window's goals: the next errand, else a parking cell, else stay.
  std::vector<CellId> needed;  // cells counted in s.parking
  std::vector<const Task*> open_tasks;
  std::vector<std::int32_t> open_agents;
  // A detour for a jammed agent: a seeded random free cell a few cells away
  // that nobody holds or targets.
  auto detour = [&](std::size_t i, std::int64_t step, const std::unordered_set<CellId>& targeted) {
    const std::uint64_t salt = (seed ^ (std::uint64_t(step) * 0x9E3779B97F4A7C15ull)) + i * 0xBF58476D1CE4E5B9ull;
    return s.distances.nearest(
        s.pos[i],
        [&](CellId c) {
          if (c == s.pos[i] || s.occupant[c] >= 0 || targeted.count(c)) return false;
          std::uint64_t h = (salt + std::uint64_t(c)) * 0x94D049BB133111EBull;
          return ((h ^ (h >> 31)) & 7) == 0;
        },
        8.0f);
  };

  auto set_goals = [&](std::int64_t step) {
    for (CellId c : needed) s.parking.need(c, -1);
    needed.clear();
    const std::vector<CellId> previous = s.goal;
    for (std::size_t i = 0; i < n; ++i) {
      s.goal[i] = s.board.goal(std::int32_t(i));
      if (s.goal[i] != kNoCell) needed.push_back(s.goal[i]);
    }
    if (options_.park_idle) {
      s.board.unstarted(open_tasks, open_agents);
      for (std::size_t j = 0; j < open_tasks.size(); ++j)
        if (open_agents[j] < 0) needed.push_back(open_tasks[j]->errands.front());
    }
    for (CellId c : needed) s.parking.need(c, +1);
    std::unordered_set<CellId> targeted;
    for (std::size_t i = 0; i < n; ++i) {
      if (s.goal[i] == kNoCell) continue;
      if (s.goal[i] != s.task_goal[i]) {  // a new errand: progress counts afresh
        s.task_goal[i] = s.goal[i];
        s.waited[i] = 0;
        s.best[i] = octile(grid_, s.pos[i], s.goal[i]);
        s.since_progress[i] = 0;
        s.stalled[i] = 0;
        s.escape_until[i] = -1;
        s.next_escape[i] = options_.escape_steps;
      }
      if (s.escape_until[i] > step && s.pos[i] != previous[i]) {
        s.goal[i] = previous[i];  // still on its detour
      } else {
        s.escape_until[i] = -1;
        if (options_.escape_steps > 0 && s.since_progress[i] >= s.next_escape[i]) {
          const CellId d = options_.escape_detour ? detour(i, step, targeted) : kNoCell;
          s.next_escape[i] = s.since_progress[i] + options_.escape_steps + options_.escape_for;
          if (d != kNoCell || !options_.escape_detour) {
            if (d != kNoCell) s.goal[i] = d;
            s.escape_until[i] = step + options_.escape_for;
            ++stats.escapes;
          }
        }
      }
      if (s.goal[i] != s.task_goal[i]) targeted.insert(s.goal[i]);
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (s.goal[i] != kNoCell) continue;
      s.task_goal[i] = kNoCell;
      CellId g = s.pos[i];
      if (options_.park_idle) {
        // Keep a parking goal chosen before while it is still a good one.
        const CellId p = previous[i];
        if (p != kNoCell && p != s.pos[i] && !s.parking.in_the_way(p) && s.occupant[p] < 0 &&
            !targeted.count(p) && !s.board.has_task(std::int32_t(i)))
          g = p;
        else
          g = s.parking.choose(
              s.distances, s.pos[i],
              [&](CellId c) { return s.occupant[c] >= 0 || targeted.count(c) > 0; }, 30.0f);
        if (g != s.pos[i] && g != p) ++stats.parking_moves;
      }
      targeted.insert(g);
      s.goal[i] = g;
    }
    for (std::size_t i = 0; i < n; ++i)
      if (s.task_goal[i] == kNoCell && s.goal[i] != previous[i]) s.waited[i] = 0;
  };

  Status status = release(0);
  if (!status.ok()) return status;
  std::int64_t step = 0;
  while (step < steps) {
    if (deadline.expired()) {
      status = Status::error(deadline.cancelled() ? Code::Cancelled : Code::Timeout,
                             "stopped after " + std::to_string(step) + " steps");
      break;
    }
    const double cpu0 = cpu_now_ms();
    if (s.need_assign) {
      if (Status st = assign(step); !st.ok()) return st;
    }
    set_goals(step);

    Query q;
    q.agents = agents;
    q.starts = s.pos;
    q.goals = s.goal;
    q.seed = seed + std::uint64_t(step);
    q.horizon = options_.window;
    q.start_time = double(step);
    q.waited = s.waited;
    for (std::size_t i = 0; i < n; ++i)
      if (s.escape_until[i] >= 0) q.waited[i] = 0;  // a detour yields
    const int commit = int(std::min<std::int64_t>(options_.replan_every, steps - step));
    auto cut = [&](const DiscretePlan& raw) {
      if (options_.replan_early == ReplanEarly::Off) return commit;
      const bool waiting = s.board.unassigned() > 0;
      for (int k = 1; k < commit; ++k)
        for (std::size_t i = 0; i < n; ++i) {
          if (raw.configs[k][i] != s.goal[i] || !s.board.has_task(std::int32_t(i))) continue;
          if (options_.replan_early == ReplanEarly::Goal) return k;
          if (waiting) return k;  // Assign: agent i may finish and take a waiting task
        }
      return commit;
    };
    PipelineResult r = pipeline_.run_window(grid_, q, commit, deadline, cut);
    if (!r.status.ok()) {
      if ((r.status.code == Code::Cancelled || r.status.code == Code::Timeout) && deadline.expired()) {
        status = Status::error(r.status.code, "stopped after " + std::to_string(step) + " steps");
        break;
      }
      return r.status;
    }
    const int done = r.raw.steps();
    const double cpu_ms = cpu_now_ms() - cpu0;
    stats.cpu_ms += cpu_ms;
    ++stats.replans;
    stats.planning_ms += r.total_ms;
    for (const StageTiming& t : r.timings) stats.stage_ms[t.stage] += t.ms;
    for (const auto& [k, v] : r.stats) stats.stage_totals[k] += v;
    observer.on_window({step, done, &r.raw, &r.trajectories, r.total_ms, &r.timings});

    for (int k = 1; k <= done; ++k) {
      StepRecord rec;
      rec.step = step + k - 1;
      rec.planning_ms = r.total_ms / done;
      rec.cpu_ms = cpu_ms / done;
      rec.errands_finished = s.pending_errands;
      rec.tasks_finished = s.pending_tasks;
      s.pending_errands = s.pending_tasks = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const CellId c = r.raw.configs[k][i];
        if (s.occupant[s.pos[i]] == std::int32_t(i)) s.occupant[s.pos[i]] = -1;
        s.pos[i] = c;
      }
      for (std::size_t i = 0; i < n; ++i) {
        const CellId c = s.pos[i];
        s.occupant[c] = std::int32_t(i);
        const bool had = s.board.has_task(std::int32_t(i));
        s.board.arrive(std::int32_t(i), c, rec.errands_finished, rec.tasks_finished);
        if (had && !s.board.has_task(std::int32_t(i))) s.need_assign = true;
        if (!had) continue;
        ++s.waited[i];
        const float h = octile(grid_, c, s.task_goal[i]);
        if (h < s.best[i] - 1e-6f) {
          s.best[i] = h;
          s.since_progress[i] = 0;
          s.stalled[i] = 0;
        } else if (++s.since_progress[i] >= options_.stall_steps && !s.stalled[i]) {
          s.stalled[i] = 1;
          ++stats.stalls;
        }
      }
      stats.tasks_finished += rec.tasks_finished;
      stats.errands_finished += rec.errands_finished;
      s.finished_since_release += std::size_t(rec.tasks_finished);
      for (std::size_t i = 0; i < n; ++i) {
        rec.idle += !s.board.has_task(std::int32_t(i));
        rec.stalled += s.stalled[i];
      }
      if (Status st = release(step + k); !st.ok()) return st;
      rec.open = s.board.open();
      rec.positions = &s.pos;
      observer.on_step(rec);
    }
    step += done;
    stats.steps = step;
  }
  stats.runner_tables_built = std::int64_t(s.distances.tables_built());
  stats.runner_tables_reused = std::int64_t(s.distances.tables_reused());
  return status;
}

}  // namespace taut
