// The window's goals: each agent's next errand; a detour for a jammed agent;
// a parking cell (or its own) for an idle one.
#include <algorithm>
#include <cmath>

#include "run_loop.hpp"

namespace taut {

float octile(const Grid& g, CellId a, CellId b) {
  const int dx = std::abs(g.x_of(a) - g.x_of(b)), dy = std::abs(g.y_of(a) - g.y_of(b));
  return float(std::max(dx, dy) + (M_SQRT2 - 1.0) * std::min(dx, dy));
}

// A seeded random free cell a few cells away that nobody holds or targets.
CellId RunLoop::detour(std::size_t i, std::int64_t step, const std::vector<std::uint8_t>& targeted) {
  const std::uint64_t salt = (seed_ ^ (std::uint64_t(step) * 0x9E3779B97F4A7C15ull)) + i * 0xBF58476D1CE4E5B9ull;
  return distances_.nearest(
      pos_[i],
      [&](CellId c) {
        if (c == pos_[i] || occupant_[c] >= 0 || targeted[c]) return false;
        std::uint64_t h = (salt + std::uint64_t(c)) * 0x94D049BB133111EBull;
        return ((h ^ (h >> 31)) & 7) == 0;
      },
      8.0f);
}

// An idle agent's goal: a parking cell chosen before while it is still a good
// one, else the nearest good one, else its own cell.
void RunLoop::park(std::size_t i, CellId p, std::vector<std::uint8_t>& targeted) {
  task_goal_[i] = kNoCell;
  CellId g = pos_[i];
  if (options_.park_idle && !broken_[i]) {
    if (p != kNoCell && p != pos_[i] && !parking_.in_the_way(p) && occupant_[p] < 0 && !targeted[p] &&
        !board_.has_task(std::int32_t(i)))
      g = p;
    else
      g = parking_.choose(
          distances_, pos_[i], [&](CellId c) { return occupant_[c] >= 0 || targeted[c]; }, 30.0f);
    if (g != pos_[i] && g != p) ++stats_.parking_moves;
  }
  targeted[g] = 1;
  goal_[i] = g;
}

void RunLoop::set_goals(std::int64_t step) {
  for (CellId c : needed_) parking_.need(c, -1);
  needed_.clear();
  const std::vector<CellId> previous = goal_;
  for (std::size_t i = 0; i < n_; ++i) {
    goal_[i] = board_.goal(std::int32_t(i));
    if (goal_[i] != kNoCell) needed_.push_back(goal_[i]);
  }
  if (options_.park_idle) {
    std::vector<const Task*> open;
    std::vector<std::int32_t> agents;
    board_.unstarted(open, agents);
    for (std::size_t j = 0; j < open.size(); ++j)
      if (agents[j] < 0) needed_.push_back(open[j]->errands.front());
  }
  for (CellId c : needed_) parking_.need(c, +1);
  std::vector<std::uint8_t> targeted(grid_.size(), 0);
  for (std::size_t i = 0; i < n_; ++i) {
    if (goal_[i] == kNoCell) continue;
    if (goal_[i] != task_goal_[i]) {  // a new errand: progress counts afresh
      task_goal_[i] = goal_[i];
      waited_[i] = 0;
      best_[i] = octile(grid_, pos_[i], goal_[i]);
      since_progress_[i] = 0;
      stalled_[i] = 0;
      escape_until_[i] = -1;
      next_escape_[i] = options_.escape_steps;
    }
    if (escape_until_[i] > step && pos_[i] != previous[i]) {
      goal_[i] = previous[i];  // still on its detour
    } else {
      escape_until_[i] = -1;
      if (options_.escape_steps > 0 && since_progress_[i] >= next_escape_[i]) {
        const CellId d = options_.escape_detour ? detour(i, step, targeted) : kNoCell;
        next_escape_[i] = since_progress_[i] + options_.escape_steps + options_.escape_for;
        if (d != kNoCell || !options_.escape_detour) {
          if (d != kNoCell) goal_[i] = d;
          escape_until_[i] = step + options_.escape_for;
          ++stats_.escapes;
        }
      }
    }
    if (goal_[i] != task_goal_[i]) targeted[goal_[i]] = 1;
  }
  for (std::size_t i = 0; i < n_; ++i)
    if (goal_[i] == kNoCell) park(i, previous[i], targeted);
  for (std::size_t i = 0; i < n_; ++i)
    if (task_goal_[i] == kNoCell && goal_[i] != previous[i]) waited_[i] = 0;
}

}  // namespace taut
