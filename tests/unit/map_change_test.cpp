// Map changes during a run: a closed rectangle is never entered after its
// step and an agent inside it leaves (the exact floor check on the executed
// run), a change posted during the run, reopening, tasks that can no longer
// be served, the runner's distance tables, and delays. On a 13 x 5 map.
#include <gtest/gtest.h>

#include <thread>

#include "../common/execution_helpers.hpp"
#include "taut/core/floor_check.hpp"
#include "taut/runtime/grid_distances.hpp"

namespace taut {
namespace {

using namespace test_support;

const char* kHall =
    "type octile\nheight 5\nwidth 13\nmap\n"
    ".............\n.............\n.............\n.............\n.............\n";

FloorEvent rect(FloorEvent::Kind kind, std::int64_t step, int x, int y, int w, int h) {
  FloorEvent e;
  e.kind = kind;
  e.step = step;
  e.x = x, e.y = y, e.w = w, e.h = h;
  return e;
}

bool inside(const Grid& g, CellId c, const FloorEvent& e) {
  const int x = g.x_of(c), y = g.y_of(c);
  return x >= e.x && x < e.x + e.w && y >= e.y && y < e.y + e.h;
}

// Records the map changes as the runner applied them.
struct Changes : Recorder {
  std::vector<FloorEvent> applied;
  Runner* runner = nullptr;
  std::int64_t post_after = -1;
  FloorEvent to_post;
  void on_map_change(const FloorEvent& e) override { applied.push_back(e); }
  void on_step(const StepRecord& r) override {
    Recorder::on_step(r);
    if (r.step == post_after) std::thread([&] { runner->post(to_post); }).join();
  }
};

struct MapTrial : Trial {
  Changes changes;
  std::vector<FloorViolation> floor(double leave_within = 10.0) const {
    FloorCheckOptions o;
    o.leave_within = leave_within;
    return check_floor(grid, rec.joined(agents.size()), radii(), changes.applied, o);
  }
};

// Agents 0 and 1 cross the hall along rows 1 and 2 (straight through
// columns 5..7); agent 2 idles in the middle of them.
MapTrial crossing(const std::vector<FloorEvent>& events, std::int64_t steps, DelaySource* delays = nullptr,
                  Executor* executor = nullptr, std::int64_t post_after = -1, FloorEvent post = {}) {
  MapTrial r;
  static_cast<Trial&>(r) = fleet(kHall, {{0, 1}, {12, 2}, {6, 1}});
  ScriptedSource source({{0, 0, {r.grid.id(12, 1)}}, {1, 0, {r.grid.id(0, 2)}}});
  OwnTask assigner;
  Runner runner(pipeline(r.grid), r.grid, source, assigner, RunnerOptions{});
  runner.set_events(events);
  runner.set_delays(delays);
  runner.set_executor(executor);
  r.changes.runner = &runner;
  r.changes.post_after = post_after;
  r.changes.to_post = post;
  r.status = runner.run(r.agents, r.starts, steps, 0, Deadline::never(), r.changes, r.stats);
  r.rec = r.changes;
  return r;
}

TEST(MapChange, AClosedRectangleIsNeverEnteredAndAnAgentInsideLeaves) {
  const FloorEvent closed = rect(FloorEvent::Kind::Block, 3, 5, 0, 3, 4);  // row 4 stays open
  MapTrial r = crossing({closed}, 60);
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_TRUE(r.executed_valid());
  EXPECT_EQ(r.stats.map_changes, 1);
  ASSERT_EQ(r.changes.applied.size(), 1u);
  EXPECT_EQ(r.changes.applied[0].step, 3);
  const auto v = r.floor();
  EXPECT_TRUE(v.empty()) << "agent " << v[0].agent << " at t=" << v[0].time;
  // Agent 2 stood inside at step 3 and is out for good within 10 steps.
  for (std::size_t k = 3 + 10; k < r.rec.positions.size(); ++k) EXPECT_FALSE(inside(r.grid, r.rec.positions[k][2], closed)) << k;
  EXPECT_EQ(r.stats.tasks_finished, 2);  // both crossed, by row 4
  // The check has teeth: the same fleet without the closure runs through it.
  MapTrial open = crossing({}, 60);
  ASSERT_TRUE(open.status.ok()) << open.status.describe();
  open.changes.applied = {closed};
  EXPECT_FALSE(open.floor().empty());
}

TEST(MapChange, AClosurePostedDuringTheRunHoldsFromTheBoundaryItIsAppliedAt) {
  const FloorEvent closed = rect(FloorEvent::Kind::Block, 0, 5, 0, 3, 4);
  MapTrial r = crossing({}, 60, nullptr, nullptr, 0, closed);
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_EQ(r.stats.map_changes, 1);
  ASSERT_EQ(r.changes.applied.size(), 1u);
  EXPECT_GE(r.changes.applied[0].step, 1);
  EXPECT_LE(r.changes.applied[0].step, 1 + RunnerOptions{}.replan_every);
  const auto v = r.floor();
  EXPECT_TRUE(v.empty()) << "agent " << v[0].agent << " at t=" << v[0].time;
  EXPECT_TRUE(r.executed_valid());
  EXPECT_EQ(r.stats.tasks_finished, 2);
}

TEST(MapChange, ReopenedCellsAreUsedAgainAndAnErrandWaitsForThem) {
  // Agent 0's second errand (6, 1) is closed from step 0 to 20: once at
  // its first, it waits, then serves the second.
  MapTrial r;
  static_cast<Trial&>(r) = fleet(kHall, {{0, 1}});
  ScriptedSource source({{0, 0, {r.grid.id(2, 3), r.grid.id(6, 1)}}});
  OwnTask assigner;
  Runner runner(pipeline(r.grid), r.grid, source, assigner, RunnerOptions{});
  const std::vector<FloorEvent> events{rect(FloorEvent::Kind::Block, 0, 5, 0, 3, 4),
                                       rect(FloorEvent::Kind::Unblock, 20, 5, 0, 3, 4)};
  runner.set_events(events);
  r.status = runner.run(r.agents, r.starts, 60, 0, Deadline::never(), r.changes, r.stats);
  r.rec = r.changes;
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_EQ(r.stats.map_changes, 2);
  EXPECT_GT(r.stats.blocked_waits, 0);
  EXPECT_EQ(r.stats.unreachable_tasks, 0);
  EXPECT_EQ(r.stats.tasks_finished, 1);
  bool there = false;
  for (std::size_t k = 0; k < r.rec.positions.size(); ++k) {
    if (r.rec.positions[k][0] == r.grid.id(6, 1)) {
      EXPECT_GE(k, 20u);
      there = true;
    }
  }
  EXPECT_TRUE(there);
  EXPECT_TRUE(r.floor().empty());
}

TEST(MapChange, ATaskWhoseErrandsAreAllClosedIsReportedNotRetried) {
  MapTrial r;
  static_cast<Trial&>(r) = fleet(kHall, {{0, 1}, {0, 3}});
  ScriptedSource source({{0, 0, {r.grid.id(10, 1), r.grid.id(11, 2)}}, {1, 0, {r.grid.id(12, 4)}},
                         {2, 8, {r.grid.id(10, 2)}}});
  OwnTask assigner;
  Runner runner(pipeline(r.grid), r.grid, source, assigner, RunnerOptions{});
  runner.set_events({rect(FloorEvent::Kind::Block, 2, 10, 0, 2, 3)});
  r.status = runner.run(r.agents, r.starts, 60, 0, Deadline::never(), r.changes, r.stats);
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  // Task 0 (both errands closed) and task 2 (released onto a closed cell).
  EXPECT_EQ(r.stats.unreachable_tasks, 2);
  EXPECT_EQ(r.stats.tasks_finished, 1);
  EXPECT_EQ(r.stats.blocked_waits, 0);  // nobody waits for them
}

TEST(MapChange, RunnerTablesAreRebuiltOnlyForTargetsTheChangeTouches) {
  // Two halves split by column 6; a change on the right touches the right's table only.
  Grid g = parse_movingai_map(
      "type octile\nheight 5\nwidth 13\nmap\n"
      "......@......\n......@......\n......@......\n......@......\n......@......\n",
      "halves.map");
  Grid now = g;
  GridDistances d(now, 8, 1 << 24);
  d.table(g.id(1, 1));
  d.table(g.id(2, 3));
  d.table(g.id(10, 1));
  now.set_blocked(11, 3, true);
  EXPECT_EQ(d.forget({g.id(11, 3)}), 1u);
  d.table(g.id(1, 1));
  d.table(g.id(2, 3));
  EXPECT_EQ(d.tables_built(), 3u);  // the left ones were kept
  // Rebuilt on the changed map: no diagonal past the closed (11, 3).
  EXPECT_FLOAT_EQ(d.distance(g.id(11, 4), g.id(10, 1)), 4.0f);
}

TEST(MapChange, UnderDelaysTheRunStaysCollisionFreeAndNeverDeadlocks) {
  const std::vector<FloorEvent> events{rect(FloorEvent::Kind::Block, 4, 5, 0, 3, 4),
                                       rect(FloorEvent::Kind::Unblock, 30, 5, 0, 3, 4),
                                       rect(FloorEvent::Kind::Block, 41, 4, 1, 2, 4)};
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    RandomDelays delays(seed, 0.1, 4);
    Watched watched;
    MapTrial r = crossing(events, 80, &delays, &watched);
    ASSERT_TRUE(r.status.ok()) << seed << ": " << r.status.describe();
    EXPECT_GT(r.stats.delay_events, 0);
    EXPECT_EQ(watched.deadlocks, 0) << seed;
    EXPECT_TRUE(r.executed_valid()) << seed;
    EXPECT_EQ(r.stats.map_changes, 3);
    const auto v = r.floor();
    EXPECT_TRUE(v.empty()) << seed << ": agent " << v[0].agent << " at t=" << v[0].time;
  }
}

// The lowest-numbered free agent that is not busy takes each task.
class FirstFree : public TaskAssigner {
 public:
  Status assign(const AssignmentView& v, std::vector<std::int32_t>& agent_of) override {
    agent_of.assign(v.tasks.size(), -1);
    std::vector<std::uint8_t> taken(v.busy.begin(), v.busy.end());
    for (std::size_t j = 0; j < v.tasks.size(); ++j)
      for (std::size_t i = 0; i < taken.size(); ++i)
        if (!taken[i] && v.task_of[i] < 0) {
          agent_of[j] = std::int32_t(i);
          taken[i] = 1;
          break;
        }
    return Status::success();
  }
};

TEST(MapChange, UnderDelaysLaggingAgentsAreCutBeforeClosedCellsAndNothingDeadlocks) {
  // 10 agents on a 21 x 8 yard with two pillars; rectangles close and reopen
  // while delays make agents lag behind their committed steps. Nobody
  // enters a closed cell; an agent caught inside leaves within 30 steps (its
  // lag and its delays count). Across the seeds, cuts are made and few fail.
  const char* yard =
      "type octile\nheight 8\nwidth 21\nmap\n"
      ".....................\n.....................\n.....@........@......\n.....@........@......\n"
      ".....................\n.....................\n.....................\n.....................\n";
  std::vector<FloorEvent> events;
  for (std::int64_t s = 8; s < 150; s += 24) {
    events.push_back(rect(FloorEvent::Kind::Block, s, 8, 2, 3, 4));
    events.push_back(rect(FloorEvent::Kind::Block, s + 6, 16, 0, 2, 3));
    events.push_back(rect(FloorEvent::Kind::Unblock, s + 14, 8, 2, 3, 4));
    events.push_back(rect(FloorEvent::Kind::Unblock, s + 20, 16, 0, 2, 3));
  }
  std::int64_t cut = 0, missed = 0;
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    MapTrial r;
    static_cast<Trial&>(r) = fleet(yard, {{0, 0}, {2, 7}, {20, 0}, {20, 7}, {10, 0}, {10, 7}, {0, 4}, {20, 4}, {3, 3}, {17, 5}});
    std::vector<Task> tasks;
    std::uint64_t h = seed * 7919 + 1;
    for (int j = 0; j < 120; ++j) {
      CellId c = kNoCell;
      while (c == kNoCell || !r.grid.free(c)) {
        h = h * 6364136223846793005ull + 1442695040888963407ull;
        c = CellId((h >> 33) % r.grid.size());
      }
      tasks.push_back({j, j / 3, {c}});
    }
    ScriptedSource source(tasks);
    FirstFree assigner;
    RandomDelays delays(seed, 0.08, 5);
    Watched watched;
    Runner runner(pipeline(r.grid), r.grid, source, assigner, RunnerOptions{});
    runner.set_events(events);
    runner.set_delays(&delays);
    runner.set_executor(&watched);
    r.status = runner.run(r.agents, r.starts, 160, seed, Deadline::never(), r.changes, r.stats);
    r.rec = r.changes;
    ASSERT_TRUE(r.status.ok()) << seed << ": " << r.status.describe();
    EXPECT_EQ(watched.deadlocks, 0) << seed;
    EXPECT_TRUE(r.executed_valid()) << seed;
    EXPECT_GT(r.stats.tasks_finished, 20) << seed;
    // Exact unless an agent lagged on a smoothed segment onto a closed cell
    // (cuts_missed: the one exception runner.hpp states).
    const auto v = r.floor(30.0);
    if (r.stats.cuts_missed == 0)
      EXPECT_TRUE(v.empty()) << seed << ": agent " << v[0].agent << " kind " << int(v[0].kind) << " at t=" << v[0].time << " cell " << v[0].cell.x
                           << "," << v[0].cell.y << " missed " << r.stats.cuts_missed;
    cut += r.stats.cut_agents;
    missed += r.stats.cuts_missed;
  }
  EXPECT_GT(cut, 0);  // the delays did leave committed steps to cut
  EXPECT_LT(missed, cut);
}

}  // namespace
}  // namespace taut
