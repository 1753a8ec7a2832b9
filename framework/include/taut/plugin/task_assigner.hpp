#pragma once
// Task assigner: decides which agent serves which open task. Called by the
// runner whenever tasks arrive or agents become idle; it sees every agent and
// every task not yet started (first errand not reached) and returns the new
// assignment of those tasks. Load a custom one with `[assigner] type = "..."`.
#include <cstdint>
#include <functional>
#include <vector>

#include "taut/core/grid.hpp"
#include "taut/core/status.hpp"
#include "taut/plugin/plugin.hpp"
#include "taut/plugin/task.hpp"

namespace taut {

struct AssignmentView {
  const Grid* grid = nullptr;
  std::int64_t step = 0;
  std::vector<CellId> positions;       // agent i's cell now
  // Agent i's task: an index into `tasks`, or -1. Agents whose task is
  // started (its first errand reached) are busy and cannot take another.
  std::vector<std::int32_t> task_of;
  std::vector<std::uint8_t> busy;      // 1: serving a started task
  std::vector<CellId> goals;           // agent i's next errand now, or kNoCell
  std::vector<const Task*> tasks;      // released tasks not started yet
  std::vector<std::int32_t> agent_of;  // task j's agent now, or -1
  // The agent nearest to `cell` by true shortest-path distance (cells) among
  // those `eligible` accepts, no farther than `max_distance`; -1 if none.
  // Costs a search proportional to that distance, not to the map.
  std::function<std::int32_t(CellId cell, const std::function<bool(std::int32_t)>& eligible,
                             double max_distance)>
      nearest_agent;
  // The cell nearest to `from` that `accept` takes, no farther than
  // `max_distance`; kNoCell if none (the same search, over cells).
  std::function<CellId(CellId from, const std::function<bool(CellId)>& accept, double max_distance)>
      nearest_cell;
};

class TAUT_API TaskAssigner : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::Assigner;
  // Fills `agent_of` (one entry per view.tasks, -1 for unassigned). An agent
  // may hold at most one task, and never a busy agent (the runner stops with
  // PluginError otherwise). Any task in the view may change agent (LoRR's
  // rule); an agent whose task goes elsewhere is idle unless it gets another.
  //   - The runner calls assign() only when tasks arrive or an agent finishes
  //     a task, so it must leave no task waiting while an idle agent that can
  //     reach the task's first errand gets none.
  //   - It never gives a task to an agent that cannot reach the task's first
  //     errand (nearest_agent only finds agents that can).
  //   - The same views give the same assignments (same seed, same run).
  // The view's functions are valid only during the call.
  // taut/testing/assigner_contract.hpp checks all of this.
  virtual Status assign(const AssignmentView& view, std::vector<std::int32_t>& agent_of) = 0;
};

}  // namespace taut
