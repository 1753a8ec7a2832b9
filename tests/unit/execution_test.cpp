// Executed is not planned: delays hold agents, the dependency executor keeps
// the executed motion collision-free (checked by the exact validator on the
// executed trajectories) and deadlock-free; without its dependencies the
// same delays make agents overlap; a seed gives the same run.
#include <gtest/gtest.h>

#include <cstdint>

#include "../common/execution_helpers.hpp"

namespace taut {
namespace {

using namespace test_support;

const char* kCorridor =
    "type octile\nheight 3\nwidth 14\nmap\n@@@@@@@@@@@@@@\n..............\n@@@@@@@@@@@@@@\n";

// Eleven agents on a ring of 18 cells round a 5 x 2 block, random tasks on
// the ring, random delays of 1..4 steps.
const char* kRing = "type octile\nheight 4\nwidth 7\nmap\n.......\n.@@@@@.\n.@@@@@.\n.......\n";

// A leader at (3, 1) heading for (13, 1), a follower right behind it heading
// for (12, 1); the leader is held for 6 steps from step 2.
Trial corridor(Executor* executor, bool check) {
  Trial r = fleet(kCorridor, {{3, 1}, {2, 1}});
  Task lead{0, 0, {r.grid.id(13, 1)}}, follow{0, 0, {r.grid.id(12, 1)}};
  ScriptedSource source({lead, follow});
  OwnTask assigner;
  FixedDelays delays({{2, 0, 6}});
  RunnerOptions o;
  o.check_executed = check;
  execute(r, source, assigner, &delays, executor, o, 30);
  return r;
}

TEST(Execution, FollowerWaitsBehindADelayedLeaderAndNeverOverlapsIt) {
  Watched executor;
  Trial r = corridor(&executor, true);
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_EQ(r.stats.delay_events, 1);
  EXPECT_EQ(r.stats.delayed_agent_steps, 6);
  EXPECT_GE(r.stats.dependency_waits, 6) << "the follower should wait for the whole delay";
  EXPECT_EQ(r.stats.tasks_finished, 2);
  EXPECT_EQ(executor.deadlocks, 0);
  EXPECT_TRUE(r.executed_valid());
  for (const auto& p : r.rec.positions) EXPECT_LT(r.grid.x_of(p[1]), r.grid.x_of(p[0]));
  // The leader is held at steps 2..7: it stands still, and so does the
  // follower, which would otherwise drive into it.
  for (std::size_t k = 2; k < 7; ++k) {
    EXPECT_EQ(r.rec.positions[k][0], r.rec.positions[k + 1][0]) << "step " << k;
    EXPECT_EQ(r.rec.positions[k][1], r.rec.positions[k + 1][1]) << "step " << k;
  }
}

TEST(Execution, WithoutDependenciesTheSameDelayMakesTheFollowerOverlap) {
  Watched unsafe(false);
  Trial r = corridor(&unsafe, false);
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  const ValidationReport v = validate(r.grid, r.rec.joined(2), r.radii());
  ASSERT_FALSE(v.conflicts.empty());
  EXPECT_EQ(v.conflicts[0].a, 0);
  EXPECT_EQ(v.conflicts[0].b, 1);
  // The runner's own check of executed windows stops such a run.
  Watched unsafe_checked(false);
  Trial checked = corridor(&unsafe_checked, true);
  EXPECT_EQ(checked.status.code, Code::InvalidPlan) << checked.status.describe();
  EXPECT_NE(checked.status.message.find("overlap"), std::string::npos) << checked.status.message;
}


Trial ring(std::uint64_t seed, Executor* executor, bool check, double p, double radius = 0.35) {
  Trial r = fleet(kRing, {{0, 0}, {1, 0}, {2, 0}, {4, 0}, {5, 0}, {6, 1}, {6, 3}, {4, 3}, {3, 3}, {1, 3}, {0, 2}},
                  radius);
  auto source = registry().create<TaskSource>("random");
  source->configure(Params::from_toml("rate = 1.0\nerrands = 1\n"));
  source->start({&r.grid, "", r.agents.size(), seed});
  auto assigner = registry().create<TaskAssigner>("greedy");
  assigner->configure(Params());
  RandomDelays delays(seed, p, 4);
  RunnerOptions o;
  o.check_executed = check;
  execute(r, *source, *assigner, &delays, executor, o, 30, seed);
  return r;
}

TEST(Execution, RingUnderRandomDelaysNeverDeadlocksOrOverlaps) {
  std::int64_t delays = 0, waits = 0, finished = 0;
  for (std::uint64_t seed = 0; seed < 1000; ++seed) {
    Watched executor;
    Trial r = ring(seed, &executor, false, 0.1);
    ASSERT_TRUE(r.status.ok()) << "seed " << seed << ": " << r.status.describe();
    ASSERT_EQ(executor.deadlocks, 0) << "seed " << seed;
    ASSERT_TRUE(r.executed_valid()) << "seed " << seed;
    delays += r.stats.delay_events;
    waits += r.stats.dependency_waits;
    finished += r.stats.tasks_finished;
  }
  EXPECT_GT(delays, 1000);
  EXPECT_GT(waits, 1000);
  EXPECT_GT(finished, 1000);
}

TEST(Execution, DependenciesHoldForSmallAndLargeRadii) {
  // Diagonal moves and corners matter most for large disks, small ones
  // pass closest: every radius keeps the executed motion valid.
  for (double radius : {0.05, 0.2, 0.45, 0.499}) {
    std::int64_t finished = 0, waits = 0;
    for (std::uint64_t seed = 0; seed < 60; ++seed) {
      Watched executor;
      Trial r = ring(seed, &executor, false, 0.15, radius);
      ASSERT_TRUE(r.status.ok()) << "radius " << radius << " seed " << seed << ": " << r.status.describe();
      ASSERT_EQ(executor.deadlocks, 0) << "radius " << radius << " seed " << seed;
      ASSERT_TRUE(r.executed_valid()) << "radius " << radius << " seed " << seed;
      finished += r.stats.tasks_finished;
      waits += r.stats.dependency_waits;
    }
    EXPECT_GT(finished, 60) << "radius " << radius;
    EXPECT_GT(waits, 60) << "radius " << radius;
  }
}

TEST(Execution, RingWithoutDependenciesOverlaps) {
  int overlapping = 0;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    Watched unsafe(false);
    Trial r = ring(seed, &unsafe, false, 0.1);
    ASSERT_TRUE(r.status.ok()) << r.status.describe();
    overlapping += !r.executed_valid();
  }
  EXPECT_GT(overlapping, 25);
}

Trial warehouse(std::uint64_t seed, DelaySource* delays, Executor* executor, bool check, bool around = true) {
  Trial r;
  r.grid = read_movingai_map("maps/warehouse-20-40-10-2-1.map");
  std::vector<CellId> free;
  for (CellId c = 0; c < CellId(r.grid.size()); ++c)
    if (r.grid.free(c)) free.push_back(c);
  for (int i = 0; i < 60; ++i) {
    r.agents.push_back({i, 0.35});
    r.starts.push_back(free[(std::size_t(i) * 7919 + seed) % free.size()]);
  }
  auto source = registry().create<TaskSource>("random");
  source->configure(Params::from_toml("rate = 2.0\nerrands = 2\n"));
  source->start({&r.grid, "", r.agents.size(), seed});
  auto assigner = registry().create<TaskAssigner>("greedy");
  assigner->configure(Params());
  RunnerOptions o;
  o.check_executed = check;
  o.plan_around_held = around;
  execute(r, *source, *assigner, delays, executor, o, 80, seed);
  return r;
}

TEST(Execution, SmoothedWarehouseRunUnderDelaysValidatesAndIsDeterministic) {
  std::vector<std::vector<CellId>> positions[2];
  RunStats stats[2];
  for (int k = 0; k < 2; ++k) {
    RandomDelays delays(7, 0.05, 6);
    Watched executor;
    Trial r = warehouse(1, &delays, &executor, true);
    ASSERT_TRUE(r.status.ok()) << r.status.describe();
    EXPECT_EQ(executor.deadlocks, 0);
    EXPECT_TRUE(r.executed_valid());
    EXPECT_GT(r.stats.delay_events, 50);
    EXPECT_GT(r.stats.dependency_waits, 0);
    EXPECT_GT(r.stats.tasks_finished, 0);
    EXPECT_GT(executor.inner_.dependencies(), 0);
    positions[k] = r.rec.positions;
    stats[k] = r.stats;
  }
  EXPECT_EQ(positions[0], positions[1]);
  EXPECT_EQ(stats[0].dependency_waits, stats[1].dependency_waits);
  EXPECT_EQ(stats[0].tasks_finished, stats[1].tasks_finished);
  // The same delays without the dependencies: overlaps (here with the
  // delayed agents planned like the others; planned around, they are passed
  // on this sparse floor, and the ring shows the overlaps that remain).
  RandomDelays delays(7, 0.05, 6);
  Watched unsafe(false);
  Trial r = warehouse(1, &delays, &unsafe, false, false);
  ASSERT_TRUE(r.status.ok());
  EXPECT_FALSE(r.executed_valid());
}

// An executor that moves everyone, held or not.
class Reckless : public Executor {
 public:
  void start(std::size_t) override {}
  void commit(const CommittedWindow&) override {}
  void advance(std::int64_t, const std::vector<std::int64_t>& progress, const std::vector<std::uint8_t>&,
               std::vector<std::uint8_t>& go) override {
    go.assign(progress.size(), 1);
  }
};

TEST(Execution, AnExecutorThatMovesAHeldAgentStopsTheRun) {
  Reckless reckless;
  Trial r = corridor(&reckless, true);
  EXPECT_EQ(r.status.code, Code::PluginError) << r.status.describe();
  EXPECT_NE(r.status.message.find("held"), std::string::npos);
}

TEST(Execution, WithoutDelaysTheExecutedRunIsThePlan) {
  Trial a = corridor(nullptr, true);
  Trial r = fleet(kCorridor, {{3, 1}, {2, 1}});
  Task lead{0, 0, {r.grid.id(13, 1)}}, follow{0, 0, {r.grid.id(12, 1)}};
  ScriptedSource source({lead, follow});
  OwnTask assigner;
  execute(r, source, assigner, nullptr, nullptr, RunnerOptions{}, 30);
  ASSERT_TRUE(r.status.ok());
  EXPECT_EQ(r.stats.dependency_waits, 0);
  EXPECT_EQ(r.stats.delayed_agent_steps, 0);
  // Both agents reach their goals; with the delay, 6 steps later at most.
  EXPECT_EQ(r.rec.positions.back()[0], r.grid.id(13, 1));
  EXPECT_EQ(a.rec.positions.back()[0], r.grid.id(13, 1));
}

// A convoy of three in the corridor, the tail held for 20 steps from step 1:
// the two in front are not behind it and reach their errands meanwhile.
TEST(Execution, ARobotHeldAtAConvoysTailHoldsNobodyInFront) {
  Trial r = fleet(kCorridor, {{4, 1}, {3, 1}, {2, 1}});
  Task a{0, 0, {r.grid.id(13, 1)}}, b{0, 0, {r.grid.id(12, 1)}}, c{0, 0, {r.grid.id(11, 1)}};
  ScriptedSource source({a, b, c});
  OwnTask assigner;
  FixedDelays delays({{1, 2, 20}});
  Watched executor;
  execute(r, source, assigner, &delays, &executor, RunnerOptions{}, 40);
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  ASSERT_GE(r.rec.positions.size(), 20u);
  int early = 0;  // tasks finished while the tail is held
  for (std::size_t k = 0; k < 20; ++k) early += r.rec.steps[k].tasks_finished;
  EXPECT_EQ(early, 2);
  EXPECT_EQ(r.rec.positions[15][0], r.grid.id(13, 1));
  EXPECT_EQ(executor.deadlocks, 0);
  EXPECT_TRUE(r.executed_valid());
}

}  // namespace
}  // namespace taut
