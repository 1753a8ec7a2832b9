#pragma once
// Running totals of a lifelong run's steps, each step added in O(1): the
// progress line and the summary read them instead of re-summing the steps.
#include <algorithm>
#include <cstdint>

#include "taut/runtime/runner.hpp"

namespace taut::cli {

class StepTotals {
 public:
  void add(const StepRecord& r) {
    ++steps_;
    tasks_finished_ += r.tasks_finished;
    planning_ms_ += r.planning_ms;
    const std::int64_t agents = r.positions ? std::int64_t(r.positions->size()) : 0;
    const std::int64_t idle = std::clamp<std::int64_t>(r.idle, 0, agents);
    // Tasks released and not taken by a busy agent are waiting; idle agents
    // beyond those have no task to take.
    const std::int64_t waiting = std::max<std::int64_t>(0, std::int64_t(r.open) - (agents - idle));
    agent_steps_ += agents;
    starved_agent_steps_ += std::max<std::int64_t>(0, idle - waiting);
  }

  std::int64_t steps() const { return steps_; }
  std::int64_t tasks_finished() const { return tasks_finished_; }
  double planning_ms() const { return planning_ms_; }
  double planning_ms_mean() const { return steps_ ? planning_ms_ / double(steps_) : 0.0; }
  // Agent-steps spent idle with no released task waiting for an agent.
  std::int64_t starved_agent_steps() const { return starved_agent_steps_; }
  double starved_fraction() const {
    return agent_steps_ ? double(starved_agent_steps_) / double(agent_steps_) : 0.0;
  }

 private:
  std::int64_t steps_ = 0, tasks_finished_ = 0, agent_steps_ = 0, starved_agent_steps_ = 0;
  double planning_ms_ = 0.0;
};

}  // namespace taut::cli
