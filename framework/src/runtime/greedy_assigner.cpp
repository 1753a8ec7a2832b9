// "greedy": tasks in release order each go to the nearest idle agent by true
// distance to their first errand; when more tasks wait than agents are idle,
// each idle agent takes the nearest waiting task instead (a backlog would
// otherwise send every agent that frees up to the oldest task, anywhere),
// preferring cells that no other agent is heading for: a backlog piles up on
// the cells inside a jam, and sending more agents there feeds the jam (the
// stalled agents crowd a few shared goal cells); `backlog_nearest = false`
// keeps release order then too (oldest first). With `reassign` (LoRR's rule: a task may
// change agent until its first errand is reached), a task whose agent has
// not reached its first errand yet moves to an idle agent that is strictly
// nearer; the agent it leaves becomes idle and may take a later task.
#include <algorithm>
#include <unordered_map>

#include "task_sources.hpp"
#include "taut/plugin/task_assigner.hpp"

namespace taut {

namespace {

constexpr double kUntargetedRadius = 16.0;  // cells

class GreedyAssigner : public TaskAssigner {
 public:
  Status configure(const Params& p) override {
    reassign_ = p.get_bool("reassign", true);
    backlog_nearest_ = p.get_bool("backlog_nearest", true);
    radius_ = p.get_double("max_distance", 1e9);
    if (!(radius_ > 0.0)) p.fail("max_distance", "must be > 0 (cells)");
    return Status::success();
  }
  Status assign(const AssignmentView& v, std::vector<std::int32_t>& agent_of) override {
    const std::size_t n = v.positions.size();
    agent_of = v.agent_of;
    std::vector<std::uint8_t> free(n, 0);
    std::size_t free_count = 0;
    for (std::size_t i = 0; i < n; ++i) {
      free[i] = !v.busy[i] && v.task_of[i] < 0;
      free_count += free[i];
    }
    auto is_free = [&](std::int32_t a) { return free[a] != 0; };
    std::size_t waiting = 0;
    for (std::int32_t a : agent_of) waiting += a < 0;
    if (backlog_nearest_ && waiting > free_count) {
      // A backlog: each idle agent takes the nearest waiting task instead
      // (first errand by true distance; the oldest among tasks on one cell).
      std::unordered_map<CellId, std::vector<std::size_t>> at;
      for (std::size_t j = v.tasks.size(); j-- > 0;)
        if (agent_of[j] < 0) at[v.tasks[j]->errands.front()].push_back(j);
      std::unordered_map<CellId, int> heading;  // agents heading for a cell
      for (std::size_t i = 0; i < n; ++i)
        if (i < v.goals.size() && v.goals[i] != kNoCell) ++heading[v.goals[i]];
      for (std::size_t j = 0; j < v.tasks.size(); ++j)
        if (agent_of[j] >= 0 && (v.goals.size() != n || v.goals[agent_of[j]] == kNoCell))
          ++heading[v.tasks[j]->errands.front()];
      for (std::size_t i = 0; i < n && !at.empty(); ++i) {
        if (!free[i]) continue;
        // Within a few cells only: farther, any nearest task will do (so a
        // few shared errand cells, as in a warehouse, cost no long searches).
        CellId c = v.nearest_cell(
            v.positions[i], [&](CellId c) { return at.count(c) > 0 && !heading.count(c); },
            std::min(radius_, kUntargetedRadius));
        if (c == kNoCell)
          c = v.nearest_cell(v.positions[i], [&](CellId c) { return at.count(c) > 0; }, radius_);
        if (c == kNoCell) continue;
        ++heading[c];
        auto& list = at[c];
        agent_of[list.back()] = std::int32_t(i);
        list.pop_back();
        if (list.empty()) at.erase(c);
        free[i] = 0;
        --free_count;
      }
    }
    for (std::size_t j = 0; j < v.tasks.size() && free_count > 0; ++j) {
      if (agent_of[j] >= 0) continue;
      const std::int32_t a = v.nearest_agent(v.tasks[j]->errands.front(), is_free, radius_);
      if (a < 0) continue;
      agent_of[j] = a;
      free[a] = 0;
      --free_count;
    }
    if (!reassign_) return Status::success();
    for (std::size_t j = 0; j < v.tasks.size() && free_count > 0; ++j) {
      const std::int32_t holder = agent_of[j];
      if (holder < 0) continue;
      // The nearest of the idle agents and the holder: a strictly nearer idle
      // agent is found first (ties go to the search order, so the holder is
      // accepted as soon as it is reached).
      const std::int32_t a = v.nearest_agent(
          v.tasks[j]->errands.front(), [&](std::int32_t x) { return x == holder || free[x]; }, radius_);
      if (a < 0 || a == holder) continue;
      agent_of[j] = a;
      free[a] = 0;
      free[holder] = 1;
    }
    return Status::success();
  }

 private:
  bool reassign_ = true;
  bool backlog_nearest_ = true;  // with a backlog, idle agents pick the nearest task
  double radius_ = 1e9;
};

}  // namespace

const PluginDescriptor kGreedyAssignerDescriptor = {
    kPluginAbiVersion, TAUT_BUILD_FINGERPRINT, static_cast<int>(PluginKind::Assigner), "greedy",
    "nearest idle agent by true distance, tasks in release order; LoRR reassignment (built in)",
    []() -> Plugin* { return new GreedyAssigner(); }};

}  // namespace taut
