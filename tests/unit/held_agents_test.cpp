// Held agents (Query::held): a pipeline window keeps them in place and refuses
// a stage that moves one, naming it; the runner holds the agents that lag or
// are delayed, so the others plan around them instead of waiting on their
// stale plans.
#include <gtest/gtest.h>

#include <algorithm>

#include "../common/execution_helpers.hpp"
#include "taut/io/instance.hpp"
#include "taut/io/movingai.hpp"

namespace taut {
namespace {

using namespace test_support;

const std::string kMocks = std::string("[pipeline]\nplugin_path = [\"") + TAUT_MOCK_PLUGIN_DIR + "\"]\n";

// Agent 0 crosses a 9 x 4 map; agent 1 stands on its goal.
Query two_agents(const Grid& g) {
  Query q;
  q.agents = {{0, 0.35}, {1, 0.35}};
  q.starts = {g.id(0, 0), g.id(4, 3)};
  q.goals = {g.id(8, 0), g.id(4, 3)};
  q.horizon = 8;
  return q;
}

TEST(PipelineHeld, AGeneratorThatMovesAHeldAgentIsAPluginErrorNamingIt) {
  const Grid g(9, 4);
  Pipeline p = Pipeline::from_string(kMocks + "stages = [\"gen\"]\n[gen]\ntype = \"mock_line\"\n", "t.toml", registry());
  Query q = two_agents(g);
  q.held = {0, 1};
  EXPECT_TRUE(p.run_window(g, q, 4, Deadline::never()).status.ok());
  q.held = {1, 0};  // the line generator walks agent 0 anyway
  const PipelineResult r = p.run_window(g, q, 4, Deadline::never());
  EXPECT_EQ(r.status.code, Code::PluginError) << r.status.describe();
  EXPECT_EQ(r.status.stage, "gen");
  EXPECT_NE(r.status.message.find("held"), std::string::npos) << r.status.message;
  EXPECT_FALSE(r.solved);
}

TEST(PipelineHeld, ASmootherThatMovesAHeldAgentIsAPluginErrorNamingIt) {
  const Grid g(9, 4);
  Pipeline p = Pipeline::from_string(kMocks + "stages = [\"gen\", \"fidget\"]\n[gen]\ntype = \"mock_line\"\n"
                                              "[fidget]\ntype = \"mock_fidget\"\n",
                                     "t.toml", registry());
  Query q = two_agents(g);
  EXPECT_TRUE(p.run_window(g, q, 4, Deadline::never()).status.ok());  // agent 1 may step aside
  q.held = {0, 1};
  const PipelineResult r = p.run_window(g, q, 4, Deadline::never());
  EXPECT_EQ(r.status.code, Code::PluginError) << r.status.describe();
  EXPECT_EQ(r.status.stage, "fidget");
  EXPECT_NE(r.status.message.find("agent 1 is held"), std::string::npos) << r.status.message;
}

// pibt8, string_pull (its greedy and exact pulls) and sipp on a window with
// every fourth agent held: a stationary raw path stays stationary throughout.
TEST(PipelineHeld, AWindowOfTheRealStagesKeepsHeldAgentsInPlace) {
  const Grid g = read_movingai_map(std::string(TAUT_SOURCE_DIR) + "/maps/warehouse-20-40-10-2-1.map");
  Query q = random_query(g, 200, 0.35, 5, 8);
  q.horizon = 10;
  q.held.assign(q.size(), 0);
  for (std::size_t i = 0; i < q.size(); i += 4) q.held[i] = 1;
  for (const char* exact : {"false", "true"}) {
    std::string toml = pipeline_toml(8, true);
    const std::string smoother = "[smoother]\ntype = \"string_pull\"\n";
    toml.replace(toml.find(smoother), smoother.size(), smoother + "exact = " + exact + "\n");
    Pipeline p = Pipeline::from_string(toml, "t.toml", registry());
    const PipelineResult r = p.run_window(g, q, 6, Deadline::never());
    ASSERT_TRUE(r.status.ok()) << r.status.describe();
    ASSERT_TRUE(r.solved);
    int moved = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      const Vec2 s = cell_centre(g, q.starts[i]);
      for (const Waypoint& w : r.trajectories[i].waypoints) {
        if (q.is_held(i)) EXPECT_LT((w.pos() - s).norm(), 1e-9) << "exact " << exact << ": held agent " << i;
        moved += !q.is_held(i) && (w.pos() - s).norm() > 0.5;
      }
    }
    EXPECT_GT(moved, 100);
  }
}

TEST(PipelineHeld, ABadHeldVectorIsAnInputError) {
  const Grid g(9, 4);
  Pipeline p = Pipeline::from_string(kMocks + "stages = [\"gen\"]\n[gen]\ntype = \"mock_line\"\n", "t.toml", registry());
  Query q = two_agents(g);
  q.held = {1};
  EXPECT_EQ(p.run_window(g, q, 4, Deadline::never()).status.code, Code::InputError);
}

// A two-lane corridor: idle agent 1 stands at (7, 1), delayed for 15 steps
// from step 0; agent 0 comes from (2, 1) heading for (12, 1), through its
// cell. Planned like the others, the delayed agent is pushed along in plan
// and the other waits on those stale steps; held, it is passed on row 2.
Trial passing(bool around) {
  Trial r = fleet("type octile\nheight 4\nwidth 14\nmap\n@@@@@@@@@@@@@@\n..............\n"
                  "..............\n@@@@@@@@@@@@@@\n",
                  {{2, 1}, {7, 1}});
  ScriptedSource source({Task{0, 0, {r.grid.id(12, 1)}}});
  OwnTask assigner;
  FixedDelays delays({{0, 1, 15}});
  RunnerOptions o;
  o.park_idle = false;
  o.replan_every = 1;  // the plan after step 0 knows of the delay
  o.plan_around_held = around;
  execute(r, source, assigner, &delays, nullptr, o, 30);
  return r;
}

TEST(ExecutionHeld, TheFollowerPassesADelayedLeaderInsteadOfWaitingOnIt) {
  const Trial held = passing(true), pushed = passing(false);
  for (const Trial* r : {&held, &pushed}) {
    ASSERT_TRUE(r->status.ok()) << r->status.describe();
    EXPECT_EQ(r->stats.tasks_finished, 1);
    EXPECT_TRUE(r->executed_valid());
    EXPECT_EQ(r->stats.delayed_agent_steps, 15);
  }
  EXPECT_GT(pushed.stats.dependency_waits, 5);
  EXPECT_LT(held.stats.dependency_waits, pushed.stats.dependency_waits);
  bool passed = false;
  for (std::size_t k = 0; k < 15; ++k)
    passed |= held.grid.x_of(held.rec.positions[k][0]) > held.grid.x_of(held.rec.positions[k][1]);
  EXPECT_TRUE(passed) << "the other agent should pass the delayed one while it is delayed";
  auto arrival = [](const Trial& r) {
    for (std::size_t k = 0; k < r.rec.positions.size(); ++k)
      if (r.rec.positions[k][0] == r.grid.id(12, 1)) return k;
    return r.rec.positions.size();
  };
  EXPECT_LT(arrival(held), arrival(pushed));
}

// The same corridor, but the delayed agent is moving: agent 1 leads from
// (5, 1) to (13, 1), agent 0 follows two cells behind to (12, 1), and the
// leader is delayed for 12 steps from step 2, in the middle of a committed
// step. Its plan ends a cell ahead of where it stands; the cell it has not
// left yet is reserved, so the follower passes it instead of moving up
// behind it and waiting there (what it does with the reservation off, i.e.
// hold_laggards = false: the leader is then planned like the others).
TEST(ExecutionHeld, TheCellsALaggardHasNotLeftAreReserved) {
  std::int64_t waits[2], arrival[2];
  for (bool reserve : {false, true}) {
    Trial r = fleet("type octile\nheight 4\nwidth 14\nmap\n@@@@@@@@@@@@@@\n..............\n"
                    "..............\n@@@@@@@@@@@@@@\n",
                    {{3, 1}, {5, 1}});
    ScriptedSource source({Task{0, 0, {r.grid.id(12, 1)}}, Task{1, 0, {r.grid.id(13, 1)}}});
    OwnTask assigner;
    FixedDelays delays({{2, 1, 12}});
    RunnerOptions o;
    o.replan_every = 1;
    o.hold_laggards = reserve;
    execute(r, source, assigner, &delays, nullptr, o, 40);
    ASSERT_TRUE(r.status.ok()) << r.status.describe();
    EXPECT_EQ(r.stats.tasks_finished, 2);
    EXPECT_TRUE(r.executed_valid());
    waits[reserve] = r.stats.dependency_waits;
    arrival[reserve] = std::int64_t(r.rec.positions.size());
    for (std::size_t k = 0; k < r.rec.positions.size(); ++k)
      if (r.rec.positions[k][0] == r.grid.id(12, 1)) {
        arrival[reserve] = std::int64_t(k);
        break;
      }
  }
  EXPECT_GT(waits[0], 5);
  EXPECT_LT(waits[1], waits[0]);
  EXPECT_LT(arrival[1], arrival[0]);
}

// Random delays on a warehouse: with the laggards and the delayed held, the
// fleet waits on others less and finishes more, for a fixed seed.
TEST(ExecutionHeld, HoldingLaggardsAndDelayedAgentsCutsDependencyWaits) {
  const Grid g = read_movingai_map(std::string(TAUT_SOURCE_DIR) + "/maps/warehouse-20-40-10-2-1.map");
  const Query q = random_query(g, 500, 0.35, 3, 8);
  std::int64_t waits[2], finished[2];
  for (bool around : {false, true}) {
    Trial r;
    r.grid = g;
    r.agents = q.agents;
    r.starts = q.starts;
    RandomDelays delays(7, 0.03, 2);
    auto source = registry().create<TaskSource>("random");
    source->configure(Params::from_toml("rate = 6.0\nerrands = 2\n"));
    source->start({&r.grid, "", r.agents.size(), 1});
    auto assigner = registry().create<TaskAssigner>("greedy");
    assigner->configure(Params());
    RunnerOptions o;
    o.plan_around_held = around;
    execute(r, *source, *assigner, &delays, nullptr, o, 200, 1);
    ASSERT_TRUE(r.status.ok()) << r.status.describe();
    EXPECT_GT(r.stats.delay_events, 100);
    waits[around] = r.stats.dependency_waits;
    finished[around] = r.stats.tasks_finished;
  }
  EXPECT_LT(waits[1], waits[0]);
  EXPECT_GT(finished[1], finished[0]);
}

}  // namespace
}  // namespace taut
