// The task assigner contract suite (see assigner_contract.hpp).
#include "taut/testing/assigner_contract.hpp"

#include <random>

#include "taut/core/moves.hpp"
#include "taut/io/instance.hpp"
#include "taut/runtime/grid_distances.hpp"
#include "taut_testing_util.hpp"

namespace taut::testing {

namespace {

constexpr std::int64_t kSteps = 120;

struct World {
  std::string name;
  Grid grid;
  std::size_t agents = 0;
  std::uint64_t seed = 0;
};

// A 23 x 13 hall with walls and doors, a walled-in 2 x 2 pocket (21..22,
// 11..12) an agent may start in, and a walled-in cell (19, 12) that no agent
// reaches; two 8 x 7 rooms that no path joins.
std::vector<World> worlds() {
  std::vector<World> w;
  Grid hall(23, 13);
  for (int y = 0; y < 13; ++y)
    if (y != 3 && y != 9) hall.set_blocked(7, y, true), hall.set_blocked(15, y, true);
  for (int x = 0; x < 7; ++x)
    if (x != 2) hall.set_blocked(x, 6, true);
  for (int x = 18; x <= 22; ++x) hall.set_blocked(x, 10, true);
  for (auto [x, y] : {std::pair{18, 11}, {18, 12}, {19, 11}, {20, 11}, {20, 12}}) hall.set_blocked(x, y, true);
  w.push_back({"hall 23 x 13", hall, 12, 11});
  Grid rooms(17, 7);
  for (int y = 0; y < 7; ++y) rooms.set_blocked(8, y, true);
  rooms.set_blocked(3, 3, true), rooms.set_blocked(12, 2, true), rooms.set_blocked(12, 3, true);
  w.push_back({"two rooms 17 x 7", rooms, 10, 5});
  return w;
}

// What the suite saw over one world's run.
struct Transcript {
  Violations malformed;
  CappedViolations idle, unreachable;
  std::vector<std::int64_t> call_steps;
  std::vector<std::vector<std::int32_t>> outputs;
};

struct SimTask {
  Task task;
  std::size_t next = 0;
  std::int32_t agent = -1;
  bool done = false;
};

// Plays the runner on one world: releases, assign() when tasks arrive or an
// agent finishes, agents walking shortest paths (waiting when the next cell
// is taken), errands reached in order.
void play(TaskAssigner& assigner, const World& w, Transcript& t) {
  const Grid& g = w.grid;
  const std::size_t n = w.agents;
  GridDistances dist(g, 8, std::size_t(64) << 20);
  std::mt19937_64 rng(w.seed);
  auto below = [&](std::size_t k) { return std::size_t(rng() % k); };
  std::vector<CellId> cells, start_cells;
  const std::vector<int> comp = connected_components(g);
  std::vector<std::size_t> comp_size(g.size() + 1, 0);
  for (CellId c = 0; c < CellId(g.size()); ++c)
    if (comp[c] >= 0) ++comp_size[std::size_t(comp[c])];
  for (CellId c = 0; c < CellId(g.size()); ++c)
    if (g.free(c)) {
      cells.push_back(c);
      if (comp_size[std::size_t(comp[c])] > 1) start_cells.push_back(c);
    }
  std::vector<CellId> pos;
  std::vector<std::int32_t> occupant(g.size(), -1), task_of(n, -1);
  while (pos.size() < n) {
    const CellId c = start_cells[below(start_cells.size())];
    if (occupant[c] >= 0) continue;
    occupant[c] = std::int32_t(pos.size());
    pos.push_back(c);
  }
  std::vector<SimTask> tasks;
  auto release = [&](std::size_t k, std::int64_t step) {
    for (std::size_t i = 0; i < k; ++i) {
      SimTask s;
      s.task.id = std::int64_t(tasks.size());
      s.task.release_step = step;
      s.task.errands = {cells[below(cells.size())], cells[below(cells.size())]};
      tasks.push_back(std::move(s));
    }
  };
  auto arrive = [&](std::int32_t a) {
    if (task_of[a] < 0) return false;
    SimTask& s = tasks[std::size_t(task_of[a])];
    while (s.next < s.task.errands.size() && s.task.errands[s.next] == pos[a]) ++s.next;
    if (s.next < s.task.errands.size()) return false;
    s.done = true;
    task_of[a] = -1;
    return true;
  };
  const std::string at = "on the " + w.name + " map, ";
  bool need = false;
  for (std::int64_t step = 0; step < kSteps; ++step) {
    // A few tasks, then a backlog of more tasks than agents, then a trickle.
    const std::size_t fresh = step == 0 ? n / 2 : step == 30 ? 2 * n : step % 3 == 0 ? 1 : 0;
    release(fresh, step);
    need = need || fresh > 0;
    if (need) {
      AssignmentView view;
      view.grid = &g;
      view.step = step;
      view.positions = pos;
      view.task_of.assign(n, -1);
      view.busy.assign(n, 0);
      std::vector<std::size_t> offered;
      for (std::size_t k = 0; k < tasks.size(); ++k)
        if (!tasks[k].done && tasks[k].next == 0) {
          offered.push_back(k);
          view.tasks.push_back(&tasks[k].task);
          view.agent_of.push_back(tasks[k].agent);
          if (tasks[k].agent >= 0) view.task_of[std::size_t(tasks[k].agent)] = std::int32_t(offered.size() - 1);
        }
      for (std::size_t i = 0; i < n; ++i) view.busy[i] = task_of[i] >= 0 && tasks[std::size_t(task_of[i])].next > 0;
      view.nearest_agent = [&](CellId cell, const std::function<bool(std::int32_t)>& eligible, double max_distance) {
        const CellId c = dist.nearest(
            cell, [&](CellId c) { return occupant[c] >= 0 && eligible(occupant[c]); }, float(max_distance));
        return c == kNoCell ? -1 : occupant[c];
      };
      view.nearest_cell = [&](CellId from, const std::function<bool(CellId)>& accept, double max_distance) {
        return dist.nearest(from, accept, float(max_distance));
      };
      std::vector<std::int32_t> out;
      Status st;
      try {
        st = assigner.assign(view, out);
      } catch (const std::exception& e) {
        st = Status::error(Code::PluginError, std::string("assign() threw: ") + e.what());
      }
      // Tasks are named by their index in view.tasks.
      const std::string call = at + "step " + std::to_string(step) + ": ";
      if (!st.ok()) return t.malformed.push_back(call + "assign() failed: " + st.describe());
      if (out.size() != offered.size())
        return t.malformed.push_back(call + "assign() returned " + std::to_string(out.size()) + " entries for " +
                                     std::to_string(offered.size()) + " offered tasks");
      std::vector<std::int32_t> holds(n, -1);
      for (std::size_t j = 0; j < out.size(); ++j) {
        const std::int32_t a = out[j];
        const std::string task = "task " + std::to_string(j);
        if (a < -1 || a >= std::int32_t(n))
          return t.malformed.push_back(call + "gave " + task + " to agent " + std::to_string(a) + ", and there are " +
                                       std::to_string(n) + " agents (-1: unassigned)");
        if (a < 0) continue;
        if (view.busy[std::size_t(a)])
          return t.malformed.push_back(call + "gave " + task + " to agent " + std::to_string(a) +
                                       ", which is busy (serving a started task)");
        if (holds[std::size_t(a)] >= 0)
          return t.malformed.push_back(call + "gave agent " + std::to_string(a) + " two tasks (" +
                                       std::to_string(holds[std::size_t(a)]) + " and " + std::to_string(j) + ")");
        holds[std::size_t(a)] = std::int32_t(j);
      }
      t.call_steps.push_back(step);
      t.outputs.push_back(out);
      for (std::size_t j = 0; j < out.size(); ++j) {
        const CellId first = view.tasks[j]->errands.front();
        const std::string task = "task " + std::to_string(j) + " (released at step " +
                                 std::to_string(view.tasks[j]->release_step) + ", first errand " +
                                 point_text(g.x_of(first), g.y_of(first)) + ")";
        if (out[j] < 0) {
          const CellId c = dist.nearest(first, [&](CellId c) {
            const std::int32_t a = occupant[c];
            return a >= 0 && !view.busy[std::size_t(a)] && holds[std::size_t(a)] < 0;
          });
          if (c != kNoCell)
            t.idle.add(call + task + " is left waiting while agent " + std::to_string(occupant[c]) + ", idle at " +
                           point_text(g.x_of(c), g.y_of(c)) + " and able to reach it, gets no task");
        } else if (dist.distance(pos[std::size_t(out[j])], first) == GridDistances::kUnreachable) {
          const CellId p = pos[std::size_t(out[j])];
          t.unreachable.add(call + "gave " + task + " to agent " + std::to_string(out[j]) + " at " +
                         point_text(g.x_of(p), g.y_of(p)) + ", which cannot reach it");
        }
      }
      // Apply as the runner does: release first, then take.
      for (std::size_t j = 0; j < out.size(); ++j) {
        SimTask& s = tasks[offered[j]];
        if (s.agent >= 0 && s.agent != out[j] && task_of[std::size_t(s.agent)] == std::int32_t(offered[j]))
          task_of[std::size_t(s.agent)] = -1;
      }
      for (std::size_t j = 0; j < out.size(); ++j) {
        tasks[offered[j]].agent = out[j];
        if (out[j] >= 0) task_of[std::size_t(out[j])] = std::int32_t(offered[j]);
      }
      need = false;
      for (std::size_t i = 0; i < n; ++i) need = arrive(std::int32_t(i)) || need;
    }
    // One step: each agent with a task moves to the free neighbour nearest
    // its next errand, if that is nearer than where it stands.
    for (std::size_t i = 0; i < n; ++i) {
      if (task_of[i] < 0) continue;
      const SimTask& s = tasks[std::size_t(task_of[i])];
      const std::vector<float>& d = dist.table(s.task.errands[s.next]);
      CellId best = pos[i];
      for (int m = 1; m < 9; ++m) {
        const int x = g.x_of(pos[i]), y = g.y_of(pos[i]);
        if (!move_allowed(g, x, y, kMoves[m].dx, kMoves[m].dy)) continue;
        const CellId c = g.id(x + kMoves[m].dx, y + kMoves[m].dy);
        if (occupant[c] < 0 && d[c] < d[best]) best = c;
      }
      occupant[pos[i]] = -1;
      pos[i] = best;
      occupant[best] = std::int32_t(i);
      need = arrive(std::int32_t(i)) || need;
    }
  }
}

// Each world's transcript with a fresh instance, or none with the violation
// that stopped it.
std::vector<Transcript> play_all(const AssignerFactory& make, Violations& v) {
  std::vector<Transcript> out;
  for (const World& w : worlds()) {
    auto a = make_or_note(make, v);
    if (!a) return {};
    play(*a, w, out.emplace_back());
  }
  return out;
}

}  // namespace

Violations check_assigner_well_formed(const AssignerFactory& make) {
  Violations v;
  for (const Transcript& t : play_all(make, v)) v.insert(v.end(), t.malformed.begin(), t.malformed.end());
  return v;
}

Violations check_assigner_leaves_no_agent_idle_beside_a_task(const AssignerFactory& make) {
  Violations v;
  for (const Transcript& t : play_all(make, v)) t.idle.append_to(v, "tasks left waiting beside an idle agent");
  return v;
}

Violations check_assigner_assigns_only_reachable_tasks(const AssignerFactory& make) {
  Violations v;
  for (const Transcript& t : play_all(make, v))
    t.unreachable.append_to(v, "tasks given to an agent that cannot reach them");
  return v;
}

Violations check_assigner_deterministic(const AssignerFactory& make) {
  Violations v;
  const std::vector<Transcript> a = play_all(make, v), b = play_all(make, v);
  const std::vector<World> w = worlds();
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    const Transcript &x = a[k], &y = b[k];
    const std::string at = "on the " + w[k].name + " map, a second instance given the same views ";
    for (std::size_t c = 0; c < std::min(x.outputs.size(), y.outputs.size()); ++c) {
      if (x.outputs[c] == y.outputs[c]) continue;
      std::size_t j = 0;
      while (j < x.outputs[c].size() && j < y.outputs[c].size() && x.outputs[c][j] == y.outputs[c][j]) ++j;
      const auto agent = [](const std::vector<std::int32_t>& o, std::size_t j) {
        return j >= o.size() ? std::string("nothing") : o[j] < 0 ? std::string("no agent")
                                                                 : "agent " + std::to_string(o[j]);
      };
      v.push_back(at + "assigned otherwise at step " + std::to_string(x.call_steps[c]) + ": task " +
                  std::to_string(j) + " to " + agent(y.outputs[c], j) + ", the first instance to " +
                  agent(x.outputs[c], j));
      break;
    }
  }
  return v;
}

bool link_AssignerContract() { return true; }

GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(AssignerContract);

TEST_P(AssignerContract, WellFormedAssignments) { expect_none(check_assigner_well_formed(GetParam().make)); }
TEST_P(AssignerContract, NoAgentIdleBesideAWaitingTask) {
  expect_none(check_assigner_leaves_no_agent_idle_beside_a_task(GetParam().make));
}
TEST_P(AssignerContract, OnlyReachableTasks) {
  expect_none(check_assigner_assigns_only_reachable_tasks(GetParam().make));
}
TEST_P(AssignerContract, SameViewsSameAssignments) { expect_none(check_assigner_deterministic(GetParam().make)); }

}  // namespace taut::testing
