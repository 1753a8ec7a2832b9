// The receding-horizon runner end to end with the real plugins: tasks that
// arrive later are served, errands in order, legal moves, windows that join
// on cell centres, an executed run that validates, determinism, the LoRR
// pool, and idle agents that leave errand cells.
#include "taut/runtime/runner.hpp"

#include <gtest/gtest.h>

#include <map>

#include "../common/io_helpers.hpp"
#include "../common/run_helpers.hpp"
#include "taut/core/moves.hpp"
#include "taut/core/validator.hpp"
#include "taut/io/movingai.hpp"
#include "taut/plugin/task_assigner.hpp"
#include "taut/runtime/grid_distances.hpp"
#include "taut/runtime/registry.hpp"

namespace taut {
namespace {

using test_support::pipeline_toml;
using test_support::Recorder;
using test_support::registry;
using test_support::ScriptedSource;

std::shared_ptr<TaskAssigner> greedy() {
  auto a = registry().create<TaskAssigner>("greedy");
  a->configure(Params());
  return a;
}

struct Fleet {
  Grid grid;
  std::vector<Agent> agents;
  std::vector<CellId> starts;
  Recorder rec;
  RunStats stats;
  Status status;
};

// An assigner a user could write: every task to agent 0.
class AgentZero : public TaskAssigner {
 public:
  Status assign(const AssignmentView& v, std::vector<std::int32_t>& agent_of) override {
    agent_of.assign(v.tasks.size(), -1);
    if (!v.tasks.empty() && !v.busy[0]) agent_of[0] = 0;
    return Status::success();
  }
};

void run(Fleet& r, TaskSource& source, RunnerOptions options, std::int64_t steps, int connectivity = 8,
         bool smooth = true, std::uint64_t seed = 0, TaskAssigner* custom = nullptr) {
  Pipeline p = Pipeline::from_string(pipeline_toml(connectivity, smooth), "test.toml", registry());
  options.connectivity = connectivity;
  auto assigner = greedy();
  Runner runner(p, r.grid, source, custom ? *custom : *assigner, options);
  r.status = runner.run(r.agents, r.starts, steps, seed, Deadline::never(), r.rec, r.stats);
}

Fleet rooms(const std::vector<Cell>& starts) {
  Fleet r;
  r.grid = read_movingai_map("tests/fixtures/run/rooms-14x6.map");
  for (std::size_t i = 0; i < starts.size(); ++i) {
    r.agents.push_back({int(i), 0.35});
    r.starts.push_back(r.grid.id(starts[i]));
  }
  return r;
}

Task task(const Grid& g, std::int64_t step, std::vector<Cell> errands) {
  Task t;
  t.release_step = step;
  for (Cell c : errands) t.errands.push_back(g.id(c));
  return t;
}

// The runner's own checks, before anything is written: sizes, cells on the
// map and free, distinct starts. A wrong input is an InputError and the
// observer sees nothing.
TEST(Runner, RefusesStartsThatDoNotFit) {
  Fleet base = rooms({{0, 0}, {13, 4}});
  ScriptedSource source({});
  const CellId wall = [&] {
    for (CellId c = 0; c < CellId(base.grid.size()); ++c)
      if (!base.grid.free(c)) return c;
    return kNoCell;
  }();
  ASSERT_NE(wall, kNoCell);
  struct Case {
    const char* what;
    std::vector<CellId> starts;
    const char* says;
  };
  const CellId size = CellId(base.grid.size());
  const std::vector<Case> cases = {
      {"one start for two agents", {base.starts[0]}, "2 agents but 1 starts"},
      {"three starts for two agents", {base.starts[0], base.starts[1], 5}, "2 agents but 3 starts"},
      {"a cell past the map", {base.starts[0], size}, "off the map"},
      {"a negative cell", {-3, base.starts[1]}, "off the map"},
      {"a far cell", {base.starts[0], 1 << 30}, "off the map"},
      {"a blocked cell", {base.starts[0], wall}, "blocked"},
      {"the same cell twice", {base.starts[1], base.starts[1]}, "two agents start on"},
  };
  for (const Case& c : cases) {
    Fleet r = rooms({{0, 0}, {13, 4}});
    r.starts = c.starts;
    run(r, source, RunnerOptions{}, 10);
    EXPECT_EQ(r.status.code, Code::InputError) << c.what;
    EXPECT_NE(r.status.message.find(c.says), std::string::npos) << c.what << ": " << r.status.message;
    EXPECT_TRUE(r.rec.raws.empty() && r.rec.steps.empty()) << c.what;
    EXPECT_EQ(r.stats.replans, 0) << c.what;
  }
}

TEST(Runner, TasksArrivingAtSteps0_7_13AreAllServed) {
  Fleet r = rooms({{0, 0}, {13, 4}, {6, 2}});
  ScriptedSource source({task(r.grid, 0, {{13, 0}}), task(r.grid, 7, {{0, 4}, {7, 0}}),
                         task(r.grid, 13, {{1, 2}})});
  RunnerOptions o;
  o.window = 4;
  o.replan_every = 3;
  run(r, source, o, 80);
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_EQ(r.stats.tasks_released, 3);
  EXPECT_EQ(r.rec.finished(), 3);
  EXPECT_EQ(r.stats.tasks_finished, 3);
  EXPECT_EQ(r.stats.errands_finished, 4);
  // Nothing is finished before it is released: the step-13 task is last.
  int seen = 0;
  for (const StepRecord& s : r.rec.steps) {
    if (s.step < 13) EXPECT_LE(seen + s.tasks_finished, 2);
    seen += s.tasks_finished;
  }
}

TEST(Runner, AnErrandUnderTheAgentWhenAssignedCounts) {
  // The agent stands on its task's first errand when it gets the task; a
  // task of one such errand is finished at once. Both count, at step 0.
  Fleet r = rooms({{0, 0}, {13, 4}});
  ScriptedSource source({task(r.grid, 0, {{0, 0}, {4, 0}}), task(r.grid, 0, {{13, 4}})});
  run(r, source, RunnerOptions{}, 20);
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_EQ(r.stats.errands_finished, 3);
  EXPECT_EQ(r.stats.tasks_finished, 2);
  ASSERT_FALSE(r.rec.steps.empty());
  EXPECT_EQ(r.rec.steps[0].tasks_finished, 1);
  EXPECT_EQ(r.rec.steps[0].errands_finished, 2);
  EXPECT_EQ(r.rec.steps[0].idle, 1) << "agent 1 finished its task; agent 0 is on its way";
}

TEST(Runner, ErrandsAreVisitedInOrder) {
  // The agent passes the last errand (7, 0) on its way to the first (13, 0):
  // the task ends only after it comes back.
  Fleet r = rooms({{0, 0}});
  ScriptedSource source({task(r.grid, 0, {{13, 0}, {13, 4}, {7, 0}})});
  RunnerOptions o;
  run(r, source, o, 60);
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  ASSERT_EQ(r.rec.finished(), 1);
  std::int64_t at_first = -1, at_second = -1, finished = -1;
  for (std::size_t k = 0; k < r.rec.positions.size(); ++k) {
    const CellId c = r.rec.positions[k][0];
    if (at_first < 0 && c == r.grid.id(13, 0)) at_first = std::int64_t(k);
    if (at_first >= 0 && at_second < 0 && c == r.grid.id(13, 4)) at_second = std::int64_t(k);
    if (r.rec.steps[k].tasks_finished) finished = std::int64_t(k);
  }
  ASSERT_GE(at_first, 0);
  ASSERT_GT(at_second, at_first);
  EXPECT_GT(finished, at_second);
  EXPECT_EQ(r.rec.positions[std::size_t(finished)][0], r.grid.id(7, 0));
}

// Every executed step is a legal move, every window starts where the last
// one ended on cell centres at its start time, and the whole run validates.
void check_run(const Fleet& r, int connectivity) {
  std::vector<Trajectory> whole(r.agents.size());
  for (std::size_t w = 0; w < r.rec.raws.size(); ++w) {
    const DiscretePlan& raw = r.rec.raws[w];
    if (w > 0) EXPECT_EQ(raw.configs.front(), r.rec.raws[w - 1].configs.back());
    else EXPECT_EQ(raw.configs.front(), r.starts);
    for (int k = 1; k <= raw.steps(); ++k)
      for (std::size_t i = 0; i < r.agents.size(); ++i)
        ASSERT_TRUE(adjacent_or_same(r.grid, raw.configs[k - 1][i], raw.configs[k][i], connectivity))
            << "window " << w << " step " << k << " agent " << i;
    for (std::size_t i = 0; i < r.agents.size(); ++i) {
      const auto& wp = r.rec.windows[w][i].waypoints;
      ASSERT_FALSE(wp.empty());
      const Vec2 start = cell_centre(r.grid, raw.configs.front()[i]);
      const Vec2 end = cell_centre(r.grid, raw.configs.back()[i]);
      EXPECT_EQ(wp.front().t, double(r.rec.first_steps[w]));
      EXPECT_EQ(wp.front().pos(), start);
      EXPECT_EQ(wp.back().pos(), end);
      EXPECT_LE(wp.back().t, double(r.rec.first_steps[w] + raw.steps()));
      auto& all = whole[i].waypoints;
      for (const Waypoint& p : wp)
        if (all.empty() || p.t > all.back().t) all.push_back(p);
    }
  }
  std::vector<double> radii;
  for (const Agent& a : r.agents) radii.push_back(a.radius);
  EXPECT_TRUE(validate(r.grid, whole, radii).ok());
}

Fleet busy_warehouse(std::uint64_t seed, int agents) {
  Fleet r;
  r.grid = read_movingai_map("maps/warehouse-20-40-10-2-1.map");
  std::vector<CellId> free;
  for (CellId c = 0; c < CellId(r.grid.size()); ++c)
    if (r.grid.free(c)) free.push_back(c);
  for (int i = 0; i < agents; ++i) {
    r.agents.push_back({i, 0.35});
    r.starts.push_back(free[(std::size_t(i) * 7919 + seed) % free.size()]);
  }
  return r;
}

std::shared_ptr<TaskSource> random_source(const Grid& g, std::size_t agents, std::uint64_t seed, double rate) {
  auto s = registry().create<TaskSource>("random");
  s->configure(Params::from_toml("rate = " + std::to_string(rate) + "\nerrands = 2\n"));
  s->start({&g, "", agents, seed});
  return s;
}

TEST(Runner, ExecutedRunIsLegalJoinsOnCellCentresAndValidates) {
  for (int connectivity : {8, 4}) {
    Fleet r = busy_warehouse(1, 60);
    auto source = random_source(r.grid, 60, 3, 2.0);
    RunnerOptions o;
    o.window = 6;
    o.replan_every = 4;
    run(r, *source, o, 60, connectivity);
    ASSERT_TRUE(r.status.ok()) << r.status.describe();
    EXPECT_GT(r.stats.tasks_finished, 0);
    EXPECT_GT(r.rec.raws.size(), 10u);
    check_run(r, connectivity);
  }
}

TEST(Runner, SameSeedSameRun) {
  std::vector<std::vector<CellId>> runs[2];
  for (auto& out : runs) {
    Fleet r = busy_warehouse(2, 40);
    auto source = random_source(r.grid, 40, 9, 1.5);
    run(r, *source, RunnerOptions{}, 50, 8, true, 5);
    ASSERT_TRUE(r.status.ok());
    out = r.rec.positions;
  }
  EXPECT_EQ(runs[0], runs[1]);
}

TEST(Runner, LorrPoolStaysAtRevealTimesTeam) {
  Fleet r;
  r.grid = read_movingai_map("maps/random-32-32-20.map");
  auto source = registry().create<TaskSource>("lorr");
  source->configure(Params::from_toml("file = \"maps/random_32_32_20.tasks\"\nreveal = 1.5\n"));
  std::vector<CellId> free;
  for (CellId c = 0; c < CellId(r.grid.size()); ++c)
    if (r.grid.free(c)) free.push_back(c);
  for (int i = 0; i < 20; ++i) {
    r.agents.push_back({i, 0.35});
    r.starts.push_back(free[std::size_t(i) * 37 % free.size()]);
  }
  ASSERT_TRUE(source->start({&r.grid, "", 20, 0}).ok());
  run(r, *source, RunnerOptions{}, 80, 8, false);
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_GT(r.stats.tasks_finished, 5);
  for (const StepRecord& s : r.rec.steps) EXPECT_EQ(s.open, 30u) << "step " << s.step;
}

TEST(Runner, LorrFileStartsOverWhenItRunsOut) {
  // Three tasks, a pool of two: after the file's end, task i is line i
  // modulo 3 (the LoRR start kit's rule); with repeat = false the pool shrinks.
  const Grid g = read_movingai_map("maps/random-32-32-20.map");
  std::vector<CellId> free;
  for (CellId c = 0; c < CellId(g.size()); ++c)
    if (g.free(c)) free.push_back(c);
  test_support::TempDir dir("taut_lorr_repeat");
  std::string text = "3\n";
  for (int k = 0; k < 3; ++k) text += std::to_string(free[std::size_t(k) * 11]) + "\n";
  const std::string file = dir.write("t.tasks", text);
  for (bool repeat : {true, false}) {
    auto source = registry().create<TaskSource>("lorr");
    source->configure(Params::from_toml("file = \"" + file + "\"\nreveal = 1.0\nrepeat = " +
                                        (repeat ? "true" : "false") + "\n"));
    ASSERT_TRUE(source->start({&g, "", 2, 0}).ok());
    std::vector<Task> out;
    ASSERT_TRUE(source->release(0, 0, 0, out).ok());
    ASSERT_TRUE(source->release(1, 2, 0, out).ok());
    ASSERT_TRUE(source->release(2, 2, 0, out).ok());
    std::vector<CellId> errands;
    for (const Task& t : out) errands.push_back(t.errands.at(0));
    if (repeat)
      EXPECT_EQ(errands, (std::vector<CellId>{free[0], free[11], free[22], free[0], free[11], free[22]}));
    else
      EXPECT_EQ(errands, (std::vector<CellId>{free[0], free[11], free[22]}));
  }
}

TEST(Runner, JammedAgentsDetourAndStillServeTheirTasks) {
  // escape_steps = 1: an agent that did not get closer in the last step
  // detours; detours are counted, tasks are still served and the run is
  // legal and collision-free. Off (0): no detour.
  for (int escape : {1, 0}) {
    Fleet r = busy_warehouse(4, 80);
    auto source = random_source(r.grid, 80, 6, 3.0);
    RunnerOptions o;
    o.escape_steps = escape;
    o.escape_for = 4;
    run(r, *source, o, 60);
    ASSERT_TRUE(r.status.ok()) << r.status.describe();
    EXPECT_GT(r.stats.tasks_finished, 10);
    if (escape > 0) EXPECT_GT(r.stats.escapes, 0);
    else EXPECT_EQ(r.stats.escapes, 0);
    check_run(r, 8);
  }
}

// Three waiting tasks for two idle agents (a backlog) on an open 9 x 3 grid:
// two start on A = (4, 1), one on B = (6, 1), two cells farther from both
// agents. Returns the assignment of the greedy assigner configured by `toml`.
std::vector<std::int32_t> assign_backlog(const std::string& toml) {
  const Grid g = parse_movingai_map("type octile\nheight 3\nwidth 9\nmap\n.........\n.........\n.........\n", "g.map");
  GridDistances d(g, 8, 1 << 20);
  const CellId a = g.id(4, 1), b = g.id(6, 1);
  std::vector<Task> tasks = {{0, 0, {a, g.id(0, 0)}}, {1, 0, {a, g.id(0, 2)}}, {2, 0, {b, g.id(8, 0)}}};
  AssignmentView v;
  v.grid = &g;
  v.positions = {g.id(3, 0), g.id(3, 2)};
  v.task_of = {-1, -1};
  v.busy = {0, 0};
  v.goals = {kNoCell, kNoCell};
  for (const Task& t : tasks) v.tasks.push_back(&t);
  v.agent_of = {-1, -1, -1};
  v.nearest_agent = [&](CellId c, const std::function<bool(std::int32_t)>& ok, double max) -> std::int32_t {
    const CellId at = d.nearest(c, [&](CellId x) {
      for (std::size_t i = 0; i < v.positions.size(); ++i)
        if (v.positions[i] == x && ok(std::int32_t(i))) return true;
      return false;
    }, float(max));
    for (std::size_t i = 0; i < v.positions.size(); ++i)
      if (v.positions[i] == at) return std::int32_t(i);
    return -1;
  };
  v.nearest_cell = [&](CellId from, const std::function<bool(CellId)>& ok, double max) {
    return d.nearest(from, ok, float(max));
  };
  auto assigner = registry().create<TaskAssigner>("greedy");
  assigner->configure(Params::from_toml(toml));
  std::vector<std::int32_t> agent_of;
  EXPECT_TRUE(assigner->assign(v, agent_of).ok());
  EXPECT_EQ(agent_of.size(), 3u);
  return agent_of;
}

TEST(GreedyAssigner, BacklogPrefersErrandCellsNoAgentIsHeadingFor) {
  // Agent 0 takes a task on A; agent 1, as near A as agent 0, takes B's
  // task, not A's second one.
  const std::vector<std::int32_t> agent_of = assign_backlog("");
  ASSERT_EQ(agent_of.size(), 3u);
  EXPECT_EQ(agent_of[2], 1) << "agent 1 should take the task on the cell nobody is heading for";
  EXPECT_TRUE(agent_of[0] == 0 || agent_of[1] == 0);
  EXPECT_FALSE(agent_of[0] == 1 || agent_of[1] == 1);
}

TEST(GreedyAssigner, WithoutBacklogNearestTheOldestTasksGoFirst) {
  const std::vector<std::int32_t> agent_of = assign_backlog("backlog_nearest = false\n");
  ASSERT_EQ(agent_of.size(), 3u);
  EXPECT_GE(agent_of[0], 0);
  EXPECT_GE(agent_of[1], 0);
  EXPECT_EQ(agent_of[2], -1) << "the newest task should wait";
}

TEST(Runner, IdleAgentOnAnErrandCellMovesAway) {
  // Agent 1 idles on (7, 2), the errand of agent 0's task; it leaves long
  // before agent 0 arrives (not only when pushed), and the task is served.
  Fleet r = rooms({{0, 4}, {7, 2}});
  ScriptedSource source({task(r.grid, 0, {{7, 2}})});
  RunnerOptions o;
  o.window = 2;
  o.replan_every = 1;
  AgentZero zero;
  run(r, source, o, 30, 8, true, 0, &zero);
  ASSERT_TRUE(r.status.ok());
  EXPECT_EQ(r.rec.finished(), 1);
  EXPECT_NE(r.rec.positions[1][1], r.grid.id(7, 2)) << "still on the errand cell after 2 steps";
  EXPECT_GT(r.stats.parking_moves, 0);
}

}  // namespace
}  // namespace taut
