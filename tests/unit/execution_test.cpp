// Executed is not planned: delays hold agents, the dependency executor keeps
// the executed motion collision-free (checked by the exact validator on the
// executed trajectories) and deadlock-free; without its dependencies the
// same delays make agents overlap; a seed gives the same run.
#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <thread>

#include "../common/io_helpers.hpp"
#include "../common/run_helpers.hpp"
#include "taut/core/validator.hpp"
#include "taut/io/movingai.hpp"
#include "taut/plugin/task_assigner.hpp"
#include "taut/runtime/dependency_executor.hpp"
#include "taut/runtime/lifelong_config.hpp"
#include "taut/runtime/runner.hpp"

namespace taut {
namespace {

using test_support::Recorder;
using test_support::registry;
using test_support::ScriptedSource;

// Delays at fixed steps.
class FixedDelays : public DelaySource {
 public:
  explicit FixedDelays(std::vector<DelayEvent> d) : d_(std::move(d)) {}
  void delays_at(std::int64_t step, const std::vector<std::uint8_t>& available, std::vector<DelayEvent>& out) override {
    for (const DelayEvent& e : d_)
      if (e.step == step && available[std::size_t(e.agent)]) out.push_back(e);
  }

 private:
  std::vector<DelayEvent> d_;
};

// Each available agent is delayed with probability p for 1..longest steps,
// from a hash of (seed, step, agent).
class RandomDelays : public DelaySource {
 public:
  RandomDelays(std::uint64_t seed, double p, int longest) : seed_(seed), p_(p), longest_(longest) {}
  void delays_at(std::int64_t step, const std::vector<std::uint8_t>& available, std::vector<DelayEvent>& out) override {
    for (std::size_t i = 0; i < available.size(); ++i) {
      if (!available[i]) continue;
      std::uint64_t h = (seed_ * 0x9E3779B97F4A7C15ull) ^ (std::uint64_t(step) * 0xBF58476D1CE4E5B9ull) ^
                        (std::uint64_t(i) * 0x94D049BB133111EBull);
      h ^= h >> 31;
      h *= 0xD6E8FEB86659FD93ull;
      h ^= h >> 32;
      if (double(h % 1000000) / 1e6 < p_)
        out.push_back({step, std::int32_t(i), std::int32_t(1 + (h >> 40) % std::uint64_t(longest_))});
    }
  }

 private:
  std::uint64_t seed_;
  double p_;
  int longest_;
};

// The dependency executor, watched: a step where nobody is delayed, someone
// has a committed step left and nobody moves is a deadlock.
class Watched : public Executor {
 public:
  explicit Watched(bool enforce = true) : inner_(enforce) {}
  void start(std::size_t n) override { inner_.start(n); }
  void commit(const CommittedWindow& w) override {
    inner_.commit(w);
    end_ = w.first_step + w.steps;
  }
  void advance(std::int64_t step, const std::vector<std::int64_t>& progress, const std::vector<std::uint8_t>& held,
               std::vector<std::uint8_t>& go) override {
    inner_.advance(step, progress, held, go);
    bool left = false, delayed = false, moved = false;
    for (std::size_t i = 0; i < go.size(); ++i) {
      left |= progress[i] < end_;
      delayed |= held[i] != 0;
      moved |= go[i] != 0;
    }
    if (left && !delayed && !moved) ++deadlocks;
  }
  int deadlocks = 0;
  DependencyExecutor inner_;

 private:
  std::int64_t end_ = 0;
};

// Task j (in release order) to agent j while it is free.
class OwnTask : public TaskAssigner {
 public:
  Status assign(const AssignmentView& v, std::vector<std::int32_t>& agent_of) override {
    agent_of.assign(v.tasks.size(), -1);
    for (std::size_t j = 0; j < v.tasks.size(); ++j)
      if (v.tasks[j]->id < std::int64_t(v.busy.size()) && !v.busy[std::size_t(v.tasks[j]->id)])
        agent_of[j] = std::int32_t(v.tasks[j]->id);
    return Status::success();
  }
};

struct Trial {
  Grid grid;
  std::vector<Agent> agents;
  std::vector<CellId> starts;
  Recorder rec;
  RunStats stats;
  Status status;
  std::vector<double> radii() const {
    std::vector<double> r;
    for (const Agent& a : agents) r.push_back(a.radius);
    return r;
  }
  bool executed_valid() const { return validate(grid, rec.joined(agents.size()), radii()).ok(); }
};

const char* kCorridor =
    "type octile\nheight 3\nwidth 14\nmap\n@@@@@@@@@@@@@@\n..............\n@@@@@@@@@@@@@@\n";

// Eleven agents on a ring of 18 cells round a 5 x 2 block, random tasks on
// the ring, random delays of 1..4 steps.
const char* kRing = "type octile\nheight 4\nwidth 7\nmap\n.......\n.@@@@@.\n.@@@@@.\n.......\n";

Trial fleet(const std::string& map, const std::vector<Cell>& starts, double radius = 0.35) {
  Trial r;
  r.grid = parse_movingai_map(map, map == kCorridor ? "corridor.map" : "ring.map");
  for (std::size_t i = 0; i < starts.size(); ++i) {
    r.agents.push_back({int(i), radius});
    r.starts.push_back(r.grid.id(starts[i]));
  }
  return r;
}

// One pipeline per map (its stages may keep tables of the map between runs).
Pipeline& pipeline(const Grid& g) {
  static std::map<std::string, Pipeline> by_map;
  const std::string key = g.name + ":" + std::to_string(g.width()) + "x" + std::to_string(g.height());
  auto it = by_map.find(key);
  if (it == by_map.end())
    it = by_map.emplace(key, Pipeline::from_string(test_support::pipeline_toml(8, true), "test.toml", registry()))
             .first;
  return it->second;
}

void execute(Trial& r, TaskSource& source, TaskAssigner& assigner, DelaySource* delays, Executor* executor,
             RunnerOptions o, std::int64_t steps, std::uint64_t seed = 0) {
  Runner runner(pipeline(r.grid), r.grid, source, assigner, o);
  runner.set_delays(delays);
  runner.set_executor(executor);
  r.status = runner.run(r.agents, r.starts, steps, seed, Deadline::never(), r.rec, r.stats);
}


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

Trial warehouse(std::uint64_t seed, DelaySource* delays, Executor* executor, bool check) {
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
  // The same delays without the dependencies: overlaps.
  RandomDelays delays(7, 0.05, 6);
  Watched unsafe(false);
  Trial r = warehouse(1, &delays, &unsafe, false);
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

}  // namespace
}  // namespace taut

namespace taut {
namespace {

// The lowest-numbered free agent that is not busy takes each task.
class FirstFree : public TaskAssigner {
 public:
  Status assign(const AssignmentView& v, std::vector<std::int32_t>& agent_of) override {
    agent_of.assign(v.tasks.size(), -1);
    std::vector<std::uint8_t> taken(v.busy.begin(), v.busy.end());
    for (std::size_t j = 0; j < v.tasks.size(); ++j)
      for (std::size_t i = 0; i < taken.size(); ++i)
        if (!taken[i]) {
          agent_of[j] = std::int32_t(i);
          taken[i] = 1;
          break;
        }
    return Status::success();
  }
};

const char* kYard = "type octile\nheight 4\nwidth 11\nmap\n...........\n...........\n...........\n...........\n";

Trial breakdown(std::int32_t duration, std::vector<Task> extra) {
  Trial r = fleet(kYard, {{0, 0}, {0, 3}});
  std::vector<Task> tasks = {{0, 0, {r.grid.id(10, 1)}}};
  for (Task& t : extra) tasks.push_back(t);
  ScriptedSource source(tasks);
  FirstFree assigner;
  Pipeline p = Pipeline::from_string(test_support::pipeline_toml(8, true), "test.toml", registry());
  Runner runner(p, r.grid, source, assigner, RunnerOptions{});
  FloorEvent fail;
  fail.kind = FloorEvent::Kind::Fail;
  fail.step = 2;
  fail.agent = 0;
  fail.duration = duration;
  runner.set_events({fail});
  r.status = runner.run(r.agents, r.starts, 60, 0, Deadline::never(), r.rec, r.stats);
  return r;
}

TEST(Execution, ABrokenDownAgentsTaskIsReassignedAndFinishedByAnother) {
  Trial r = breakdown(-1, {});
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_EQ(r.stats.breakdowns, 1);
  EXPECT_EQ(r.stats.tasks_finished, 1);
  EXPECT_TRUE(r.executed_valid());
  // Agent 1 reached the errand; agent 0 stopped within a window of its
  // breakdown and never moved again.
  bool reached = false;
  for (const auto& p : r.rec.positions) reached |= p[1] == r.grid.id(10, 1);
  EXPECT_TRUE(reached);
  const CellId stopped = r.rec.positions[2 + 5][0];
  EXPECT_NE(stopped, r.grid.id(10, 1));
  for (std::size_t k = 2 + 5; k < r.rec.positions.size(); ++k) EXPECT_EQ(r.rec.positions[k][0], stopped) << k;
}

TEST(Execution, AnAgentRejoinsWhenItRecovers) {
  // Down for 10 steps from step 2; a task released at step 30 goes to the
  // lowest-numbered free agent: agent 0 again, which serves it.
  Trial probe = fleet(kYard, {{0, 0}});
  Task later{0, 30, {probe.grid.id(5, 3)}};
  Trial r = breakdown(10, {later});
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_EQ(r.stats.breakdowns, 1);
  EXPECT_EQ(r.stats.tasks_finished, 2);
  bool back = false;
  for (const auto& p : r.rec.positions) back |= p[0] == r.grid.id(5, 3);
  EXPECT_TRUE(back);
  EXPECT_TRUE(r.executed_valid());
}

// Posts a breakdown of agent 0 from another thread after step 1.
struct Poster : Recorder {
  Runner* runner = nullptr;
  void on_step(const StepRecord& r) override {
    Recorder::on_step(r);
    if (r.step != 1) return;
    FloorEvent fail;
    fail.kind = FloorEvent::Kind::Fail;
    fail.agent = 0;
    std::thread([&] { runner->post(fail); }).join();
  }
};

TEST(Execution, ABreakdownPostedDuringTheRunIsAppliedAtTheNextStep) {
  Trial r = fleet(kYard, {{0, 0}, {0, 3}});
  ScriptedSource source({{0, 0, {r.grid.id(10, 1)}}});
  FirstFree assigner;
  Pipeline p = Pipeline::from_string(test_support::pipeline_toml(8, true), "test.toml", registry());
  Runner runner(p, r.grid, source, assigner, RunnerOptions{});
  Poster poster;
  poster.runner = &runner;
  r.status = runner.run(r.agents, r.starts, 60, 0, Deadline::never(), poster, r.stats);
  ASSERT_TRUE(r.status.ok()) << r.status.describe();
  EXPECT_EQ(r.stats.breakdowns, 1);
  EXPECT_EQ(r.stats.tasks_finished, 1);
  bool reached = false;
  for (const auto& q : poster.positions) reached |= q[1] == r.grid.id(10, 1);
  EXPECT_TRUE(reached) << "agent 1 should serve the broken-down agent's task";
  r.rec = poster;
  EXPECT_TRUE(r.executed_valid());
}

TEST(Execution, ABreakdownOfAnAgentThatDoesNotExistIsAnInputError) {
  Trial r = fleet(kYard, {{0, 0}});
  ScriptedSource source({});
  FirstFree assigner;
  Pipeline p = Pipeline::from_string(test_support::pipeline_toml(8, true), "test.toml", registry());
  Runner runner(p, r.grid, source, assigner, RunnerOptions{});
  FloorEvent fail;
  fail.kind = FloorEvent::Kind::Fail;
  fail.step = 1;
  fail.agent = 4;
  fail.line = 7;
  runner.set_events({fail});
  r.status = runner.run(r.agents, r.starts, 10, 0, Deadline::never(), r.rec, r.stats);
  EXPECT_EQ(r.status.code, Code::InputError);
  EXPECT_NE(r.status.message.find("line 7"), std::string::npos) << r.status.message;
}

}  // namespace
}  // namespace taut

namespace taut {
namespace {

TEST(Execution, RunnerKeysOfTheExecutionLayer) {
  test_support::TempDir dir("taut_exec_keys");
  auto config = [&](const std::string& runner) {
    return dir.write("c.toml", "[runner]\n" + runner + "[tasks]\ntype = \"random\"\n[assigner]\ntype = \"greedy\"\n" +
                                   test_support::pipeline_toml(8, false));
  };
  const LifelongConfig c =
      load_lifelong_config(config("max_lag = 3\nhold_laggards = false\nreplan_after_delay = true\n"), registry());
  EXPECT_EQ(c.runner.max_lag, 3);
  EXPECT_FALSE(c.runner.hold_laggards);
  EXPECT_TRUE(c.runner.replan_after_delay);
  for (const char* bad : {"max_lag = -1\n", "max_lag = 4294967296\n"}) {
    try {
      load_lifelong_config(config(bad), registry());
      ADD_FAILURE() << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), Code::ConfigError) << bad;
      EXPECT_NE(std::string(e.what()).find("max_lag"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace taut
