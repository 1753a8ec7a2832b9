#include "task_board.hpp"

namespace taut {

void TaskBoard::add(Task task) {
  task.id = next_id_++;
  const std::int64_t id = task.id;
  tasks_.emplace(id, Entry{std::move(task), -1, 0});
  order_.push_back(id);
  ++unassigned_;
}

bool TaskBoard::busy(std::int32_t agent) const {
  const std::int64_t t = task_of_[agent];
  return t >= 0 && tasks_.at(t).next > 0;
}

CellId TaskBoard::goal(std::int32_t agent) const {
  const std::int64_t t = task_of_[agent];
  if (t < 0) return kNoCell;
  const Entry& e = tasks_.at(t);
  return e.task.errands[e.next];
}

void TaskBoard::arrive(std::int32_t agent, CellId cell, int& errands, int& tasks) {
  const std::int64_t t = task_of_[agent];
  if (t < 0) return;
  Entry& e = tasks_.at(t);
  while (e.next < e.task.errands.size() && e.task.errands[e.next] == cell) {
    ++e.next;
    ++errands;
  }
  if (e.next == e.task.errands.size()) {
    ++tasks;
    task_of_[agent] = -1;
    tasks_.erase(t);
  }
}

bool TaskBoard::drop(std::int32_t agent, Task& rest) {
  const std::int64_t t = task_of_[agent];
  if (t < 0) return false;
  Entry& e = tasks_.at(t);
  rest = Task{};
  rest.release_step = e.task.release_step;
  rest.errands.assign(e.task.errands.begin() + std::ptrdiff_t(e.next), e.task.errands.end());
  task_of_[agent] = -1;
  tasks_.erase(t);
  return true;
}

void TaskBoard::compact() {
  std::size_t k = 0;
  for (std::int64_t id : order_) {
    auto it = tasks_.find(id);
    if (it != tasks_.end() && it->second.next == 0) order_[k++] = id;
  }
  order_.resize(k);
}

void TaskBoard::unstarted(std::vector<const Task*>& tasks, std::vector<std::int32_t>& agents) {
  compact();
  tasks.clear();
  agents.clear();
  for (std::int64_t id : order_) {
    const Entry& e = tasks_.at(id);
    tasks.push_back(&e.task);
    agents.push_back(e.agent);
  }
}

std::int64_t TaskBoard::apply(const std::vector<const Task*>& tasks,
                              const std::vector<std::int32_t>& agents) {
  changed_.clear();
  std::int64_t moved = 0;
  // Release first, then take, so that tasks can trade agents.
  for (std::size_t j = 0; j < tasks.size(); ++j) {
    Entry& e = tasks_.at(tasks[j]->id);
    if (e.agent == agents[j]) continue;
    if (e.agent >= 0) {
      if (task_of_[e.agent] == e.task.id) task_of_[e.agent] = -1;
      changed_.push_back(e.agent);
      ++moved;
    } else {
      --unassigned_;
    }
  }
  for (std::size_t j = 0; j < tasks.size(); ++j) {
    Entry& e = tasks_.at(tasks[j]->id);
    if (e.agent == agents[j]) continue;
    e.agent = agents[j];
    if (e.agent >= 0) {
      task_of_[e.agent] = e.task.id;
      changed_.push_back(e.agent);
    } else {
      ++unassigned_;
    }
  }
  return moved;
}

}  // namespace taut
