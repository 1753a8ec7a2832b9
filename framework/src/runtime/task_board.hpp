#pragma once
// Inside the runner: the released tasks not finished yet, who serves which,
// and how far each task has come (its next errand).
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "taut/plugin/task.hpp"

namespace taut {

class TaskBoard {
 public:
  explicit TaskBoard(std::size_t agents) : task_of_(agents, -1) {}

  // Numbers the task (release order) and keeps it; false if it has no errand.
  void add(Task task);
  // Agent `agent` stands on `cell`: advances its task if that is its next
  // errand (repeatedly, for errands on the same cell). Adds to the counts.
  void arrive(std::int32_t agent, CellId cell, int& errands, int& tasks);

  bool has_task(std::int32_t agent) const { return task_of_[agent] >= 0; }
  bool busy(std::int32_t agent) const;  // serving a started task
  CellId goal(std::int32_t agent) const;  // its next errand, or kNoCell
  std::size_t open() const { return tasks_.size(); }
  std::size_t unassigned() const { return unassigned_; }

  // Tasks not started yet, oldest first, and their agents (or -1). Not
  // const: it first drops the ids of tasks started or finished since.
  void unstarted(std::vector<const Task*>& tasks, std::vector<std::int32_t>& agents);
  // Applies an assignment of the tasks unstarted() listed; returns how many
  // tasks changed agent (reassignments, not first assignments).
  std::int64_t apply(const std::vector<const Task*>& tasks, const std::vector<std::int32_t>& agents);
  // Takes agent's task away (it broke down): what is left of it, its errands
  // not reached yet, goes back as a new unstarted task. False if it had none.
  bool drop(std::int32_t agent, Task& rest);
  // Removes the tasks for which dead(errands not reached yet) holds, and
  // frees their agents (appended to `freed`); returns how many.
  template <class Dead>
  std::size_t drop_tasks(Dead dead, std::vector<std::int32_t>& freed) {
    std::size_t n = 0;
    for (auto it = tasks_.begin(); it != tasks_.end();) {
      Entry& e = it->second;
      const std::vector<CellId> left(e.task.errands.begin() + std::ptrdiff_t(e.next), e.task.errands.end());
      if (!dead(left)) {
        ++it;
        continue;
      }
      if (e.agent >= 0) {
        if (task_of_[e.agent] == e.task.id) task_of_[e.agent] = -1;
        freed.push_back(e.agent);
      } else {
        --unassigned_;
      }
      it = tasks_.erase(it);
      ++n;
    }
    return n;
  }
  // Agents whose task changed in the last apply() (to recompute goals).
  const std::vector<std::int32_t>& changed() const { return changed_; }

 private:
  struct Entry {
    Task task;
    std::int32_t agent = -1;
    std::size_t next = 0;  // index of the next errand
  };
  void compact();

  std::unordered_map<std::int64_t, Entry> tasks_;
  std::vector<std::int64_t> order_;  // ids of unstarted tasks, oldest first (may hold stale ids)
  std::vector<std::int64_t> task_of_;  // agent -> task id or -1
  std::vector<std::int32_t> changed_;
  std::int64_t next_id_ = 0;
  std::size_t unassigned_ = 0;
};

}  // namespace taut
