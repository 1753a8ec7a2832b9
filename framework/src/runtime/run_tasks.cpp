// The runner's tasks: releases from the task source and assignment by the
// task assigner, with what each returns checked.
#include <string>

#include "run_loop.hpp"

namespace taut {

namespace {

Status from_exception(const char* who, const std::exception& e) {
  if (const auto* err = dynamic_cast<const Error*>(&e)) return Status::error(err->code(), err->what());
  return Status::error(Code::PluginError, std::string(who) + " threw: " + e.what());
}

}  // namespace

Status RunLoop::release(std::int64_t step) {
  std::vector<Task> fresh;
  Status st;
  try {
    st = source_.release(step, finished_since_release_, open_tasks(), fresh);
  } catch (const std::exception& e) {
    st = from_exception("task source", e);
  }
  if (!st.ok()) return st;
  finished_since_release_ = 0;
  for (Task& t : fresh) {
    if (t.errands.empty()) return Status::error(Code::InputError, "task source: a task with no errands");
    for (CellId c : t.errands)
      if (!grid_.free(c)) return Status::error(Code::InputError, "task source: an errand off the free cells");
    t.release_step = step;
    if (unreachable(t.errands)) {  // the map as it is now: reported, never served
      ++stats_.tasks_released;
      ++stats_.unreachable_tasks;
      continue;
    }
    board_.add(std::move(t));
    ++stats_.tasks_released;
    need_assign_ = true;
  }
  return Status::success();
}

Status RunLoop::assign(std::int64_t step) {
  AssignmentView view;
  view.grid = &grid_;
  view.step = step;
  view.positions = pos_;
  view.task_of.assign(n_, -1);
  view.busy.assign(n_, 0);
  board_.unstarted(view.tasks, view.agent_of);
  // A task not started whose first errand is closed, or whose agent stands
  // on a closed cell, is offered as unassigned (nobody waits on it; nobody
  // searches for an agent the open floor cannot reach).
  const auto closed = [&](CellId c) { return !closed_cells_.empty() && !map_.free(c); };
  for (std::size_t j = 0; j < view.tasks.size(); ++j)
    if (view.agent_of[j] >= 0 && (closed(view.tasks[j]->errands.front()) || closed(pos_[view.agent_of[j]])))
      view.agent_of[j] = -1;
  for (std::size_t j = 0; j < view.tasks.size(); ++j)
    if (view.agent_of[j] >= 0) view.task_of[view.agent_of[j]] = std::int32_t(j);
  view.goals.assign(n_, kNoCell);
  for (std::size_t i = 0; i < n_; ++i) {
    // A broken-down agent, or one on a closed cell, takes no new task.
    view.busy[i] = board_.busy(std::int32_t(i)) || broken_[i] || closed(pos_[i]);
    view.goals[i] = board_.goal(std::int32_t(i));
  }
  view.nearest_agent = [&](CellId cell, const std::function<bool(std::int32_t)>& eligible,
                           double max_distance) -> std::int32_t {
    const CellId c = distances_.nearest(
        cell, [&](CellId c) { return occupant_[c] >= 0 && eligible(occupant_[c]); }, float(max_distance));
    return c == kNoCell ? -1 : occupant_[c];
  };
  view.nearest_cell = [&](CellId from, const std::function<bool(CellId)>& accept, double max_distance) {
    return distances_.nearest(from, accept, float(max_distance));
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
  // Tasks whose first errand reopened a moment ago go out a few hundred a
  // window: each new errand cell costs the generator a distance table.
  if (!reopened_.empty() && step >= reopened_until_) reopened_.clear();
  int fresh = 0;
  if (agent_of.size() == view.tasks.size())
    for (std::size_t j = 0; j < view.tasks.size(); ++j) {
      const CellId first = view.tasks[j]->errands.front();
      if (closed(first)) agent_of[j] = -1;  // waits in the pool until it reopens
      const bool newly = agent_of[j] >= 0 && view.agent_of[j] < 0;  // a first assignment
      if (newly && !reopened_.empty() && reopened_[std::size_t(first)] && ++fresh > kReopenedPerWindow)
        agent_of[j] = -1;
    }
  std::vector<std::uint8_t> taken(n_, 0);
  for (std::int32_t a : agent_of) {
    if (a < -1 || a >= std::int32_t(n_) || (a >= 0 && (view.busy[a] || taken[a])))
      return Status::error(Code::PluginError, "task assigner gave an agent two tasks or a busy agent");
    if (a >= 0) taken[a] = 1;
  }
  stats_.reassignments += board_.apply(view.tasks, agent_of);
  // An agent may stand on its new task's first errand already.
  // Credited to its next committed step.
  for (std::int32_t a : board_.changed()) {
    const int before = credit_tasks_[a];
    board_.arrive(a, pos_[a], credit_errands_[a], credit_tasks_[a]);
    unexecuted_tasks_ += std::size_t(credit_tasks_[a] - before);
    owed_[a] += credit_tasks_[a] - before;
  }
  need_assign_ = false;
  return Status::success();
}

}  // namespace taut
