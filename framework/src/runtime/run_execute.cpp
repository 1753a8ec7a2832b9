// The runner in wall time: committed windows become per-agent queues of unit
// steps; each wall step the executor says who takes their next one; arrivals
// count when executed; executed windows are validated and observed.
#include <string>

#include "run_loop.hpp"
#include "taut/core/validator.hpp"

namespace taut {

namespace {

// The trajectory over t0..t1, as waypoints.
std::vector<Waypoint> piece(const Trajectory& tr, double t0, double t1) {
  const Vec2 a = tr.at(t0), b = tr.at(t1);
  std::vector<Waypoint> out{{t0, a.x(), a.y()}};
  for (const Waypoint& w : tr.waypoints)
    if (w.t > t0 && w.t < t1) out.push_back(w);
  out.push_back({t1, b.x(), b.y()});
  return out;
}

bool still(const RunLoop::PlannedStep& p) {
  for (const Waypoint& w : p.piece)
    if (w.x != p.piece.front().x || w.y != p.piece.front().y) return false;
  return true;
}

}  // namespace

void RunLoop::commit(const PipelineResult& r) {
  const int done = r.raw.steps();
  plugs_.executor.commit({&grid_, plan_time_, done, &r.trajectories, &radii_});
  for (std::size_t i = 0; i < n_; ++i) {
    for (int k = 0; k < done; ++k) {
      PlannedStep p;
      p.piece = piece(r.trajectories[i], double(plan_time_ + k), double(plan_time_ + k + 1));
      p.cell = r.raw.configs[std::size_t(k) + 1][i];
      queue_[i].push_back(std::move(p));
    }
    PlannedStep& first = queue_[i][queue_[i].size() - std::size_t(done)];
    first.errands += credit_errands_[i];
    first.tasks += credit_tasks_[i];
    credit_errands_[i] = credit_tasks_[i] = 0;
  }
  // The task board follows the plan.
  for (int k = 1; k <= done; ++k) {
    for (std::size_t i = 0; i < n_; ++i) {
      if (occupant_[pos_[i]] == std::int32_t(i)) occupant_[pos_[i]] = -1;
      pos_[i] = r.raw.configs[std::size_t(k)][i];
    }
    for (std::size_t i = 0; i < n_; ++i) {
      PlannedStep& p = queue_[i][queue_[i].size() - std::size_t(done - k + 1)];
      const int before = p.tasks;  // the first step holds the assignment's credits already
      arrive(i, pos_[i], p.errands, p.tasks);
      unexecuted_tasks_ += std::size_t(p.tasks - before);
      owed_[i] += p.tasks - before;
    }
  }
  plan_time_ += done;
}

Status RunLoop::draw_delays(std::int64_t step, std::vector<std::uint8_t>& held) {
  held.assign(n_, 0);
  if (plugs_.delays) {
    available_.assign(n_, 0);
    for (std::size_t i = 0; i < n_; ++i) available_[i] = delayed_until_[i] <= step && !broken_[i];
    delay_events_.clear();
    plugs_.delays->delays_at(step, available_, delay_events_);
    for (const DelayEvent& d : delay_events_) {
      if (d.agent < 0 || std::size_t(d.agent) >= n_ || d.duration < 1 || !available_[std::size_t(d.agent)])
        return Status::error(Code::InputError, "delay source: at step " + std::to_string(step) + ", agent " +
                                                   std::to_string(d.agent) + " cannot be delayed for " +
                                                   std::to_string(d.duration) + " steps");
      delayed_until_[std::size_t(d.agent)] = step + d.duration;
      ++stats_.delay_events;
      delayed_since_plan_ = true;
    }
  }
  for (std::size_t i = 0; i < n_; ++i) held[i] = delayed_until_[i] > step;
  return Status::success();
}

// Agent `i` keeps its position for wall step `step`.
void RunLoop::hold(std::size_t i, std::int64_t step) {
  auto& w = exec_[i].waypoints;
  const double t = double(step + 1);
  if (w.size() >= 2 && w[w.size() - 2].x == w.back().x && w[w.size() - 2].y == w.back().y)
    w.back().t = t;
  else
    w.push_back({t, w.back().x, w.back().y});
}

Status RunLoop::execute_step(std::int64_t step) {
  const double cpu0 = cpu_now_ms();
  if (Status st = apply_events(step); !st.ok()) return st;
  if (Status st = draw_delays(step, held_); !st.ok()) return st;
  plugs_.executor.advance(step, progress_, held_, go_);
  if (go_.size() != n_) return Status::error(Code::PluginError, "executor: a wrong-sized answer");
  StepRecord rec;
  rec.step = step;
  for (std::size_t i = 0; i < n_; ++i) {
    if (!go_[i]) {
      hold(i, step);
      if (held_[i])
        ++stats_.delayed_agent_steps;
      else if (!queue_[i].empty())
        ++stats_.dependency_waits;
      exec_check_ = true;
      continue;
    }
    if (held_[i] || queue_[i].size() < go_[i])
      return Status::error(Code::PluginError, "executor moved agent " + std::to_string(i) +
                                                  ", which is held or has fewer committed steps left");
    for (int k = 0; k < go_[i]; ++k) {
      const PlannedStep& p = queue_[i].front();
      const bool last = k + 1 == go_[i];
      if (!last && !still(p))
        return Status::error(Code::PluginError, "executor ran a step with motion of agent " + std::to_string(i) +
                                                    " in no time");
      if (last) {
        const double shift = double(step - progress_[i]);
        auto& w = exec_[i].waypoints;
        for (std::size_t j = 1; j < p.piece.size(); ++j)
          w.push_back({p.piece[j].t + shift, p.piece[j].x, p.piece[j].y});
      }
      cell_[i] = p.cell;
      rec.errands_finished += p.errands;
      rec.tasks_finished += p.tasks;
      owed_[i] -= p.tasks;
      ++progress_[i];
      queue_[i].pop_front();
    }
    if (go_[i] > 1) exec_check_ = true;
  }
  exec_raw_.configs.push_back(cell_);
  unexecuted_tasks_ -= std::size_t(rec.tasks_finished);
  stats_.tasks_finished += rec.tasks_finished;
  stats_.errands_finished += rec.errands_finished;
  finished_since_release_ += std::size_t(rec.tasks_finished);
  for (std::size_t i = 0; i < n_; ++i) {
    rec.idle += !board_.has_task(std::int32_t(i)) && owed_[i] == 0;  // as executed
    rec.stalled += stalled_[i];
  }
  if (Status st = release(step + 1); !st.ok()) return st;
  rec.open = open_tasks();
  rec.positions = &cell_;
  const double cpu_ms = cpu_now_ms() - cpu0;
  stats_.cpu_ms += cpu_ms;
  rec.cpu_ms = cpu_ms;
  if (spread_left_ > 0) {
    --spread_left_;
    rec.planning_ms = spread_ms_;
    rec.cpu_ms += spread_cpu_;
  }
  observer_.on_step(rec);
  return Status::success();
}

// Hands the executed steps since the last plan to the observer, checked by
// the exact validator when they differ from the plan; starts the next.
Status RunLoop::emit_window(std::int64_t step) {
  const int steps = exec_raw_.steps();
  if (steps == 0) return Status::success();
  if (exec_check_ && options_.check_executed) {
    const ValidationReport v = validate(grid_, exec_, radii_);
    if (!v.ok()) {
      std::string why = "executed steps " + std::to_string(exec_first_) + ".." + std::to_string(step) + ": ";
      if (!v.conflicts.empty())
        why += "agents " + std::to_string(v.conflicts[0].a) + " and " + std::to_string(v.conflicts[0].b) +
               " overlap at t = " + std::to_string(v.conflicts[0].first_contact);
      else if (!v.obstacles.empty())
        why += "agent " + std::to_string(v.obstacles[0].agent) + " hits an obstacle at t = " +
               std::to_string(v.obstacles[0].time);
      else
        why += "a malformed trajectory";
      return Status::error(Code::InvalidPlan, why);
    }
  }
  observer_.on_window({exec_first_, steps, &exec_raw_, &exec_, exec_planning_ms_, &last_timings_});
  exec_first_ = step;
  exec_planning_ms_ = 0.0;
  exec_raw_.configs = {cell_};
  exec_check_ = false;
  for (std::size_t i = 0; i < n_; ++i) {
    const Waypoint last = exec_[i].waypoints.back();
    exec_[i].waypoints = {{double(step), last.x, last.y}};
    if (progress_[i] != progress_[0]) exec_check_ = true;  // agents at different plan times
  }
  return Status::success();
}

}  // namespace taut
