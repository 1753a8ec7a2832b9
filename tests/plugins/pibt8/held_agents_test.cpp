// Held agents (Query::held): windowed PIBT keeps them in their start cells
// every step and plans the others around them; LaCAM refuses them.
#include <gtest/gtest.h>

#include <string>

#include "pibt8.hpp"
#include "pibt8_test_util.hpp"
#include "taut/io/instance.hpp"
#include "taut/io/movingai.hpp"

namespace {

using namespace pibt8_test;
using taut::pibt8::Pibt8Generator;
using taut::pibt8::Pibt8Options;

void expect_held_in_place(const taut::Query& q, const taut::DiscretePlan& plan) {
  for (std::size_t i = 0; i < q.size(); ++i)
    if (q.is_held(i))
      for (int k = 0; k <= plan.steps(); ++k)
        ASSERT_EQ(plan.configs[std::size_t(k)][i], q.starts[i]) << "held agent " << i << " moved at step " << k;
}

// A 1-wide corridor with a bay: agent 0 stands in the corridor, agent 1 must
// pass its cell. Unheld, PIBT pushes agent 0 along; held, it never moves.
TEST(Pibt8HeldAgents, NeverMovesAHeldAgentInACorridor) {
  const taut::Grid g = grid_from_rows({"@@@@.@@@@@@",  //
                                       "...........",
                                       "@@@@@@@@@@@"});
  taut::Query q = query_of(g, {{{5, 1}, {9, 1}}, {{1, 1}, {10, 1}}}, 0.35);
  q.horizon = 12;
  Pibt8Generator gen{Pibt8Options{}};
  taut::Stats stats;

  taut::DiscretePlan free_plan;
  ASSERT_TRUE(gen.generate({g, q}, free_plan, taut::Deadline::never(), stats).ok());
  bool moved = false;
  for (const auto& c : free_plan.configs) moved |= c[0] != q.starts[0];
  EXPECT_TRUE(moved) << "the test needs agent 0 to move when it is not held";

  q.held = {1, 0};
  taut::DiscretePlan plan;
  const taut::Status st = gen.generate({g, q}, plan, taut::Deadline::never(), stats);
  ASSERT_TRUE(st.ok()) << st.describe();
  ASSERT_EQ(plan.steps(), q.horizon);
  expect_valid_plan(g, q, plan, 8, false);
  expect_held_in_place(q, plan);
  for (const auto& c : plan.configs) EXPECT_NE(c[1], q.starts[0]) << "agent 1 went through the held agent";
  EXPECT_EQ(stats.at("held_agents"), 1.0);
}

// Many agents on a non-square map, every third one held, with and without
// guidance: the held stay, the plan is valid and the others still move.
TEST(Pibt8HeldAgents, KeepsEveryThirdAgentInPlaceOnAWarehouse) {
  const taut::Grid g = taut::read_movingai_map(map_path("warehouse-20-40-10-2-1.map"));
  ASSERT_NE(g.width(), g.height());
  taut::Query q = taut::random_query(g, 300, 0.35, 11, 8);
  q.horizon = 20;
  q.held.assign(q.size(), 0);
  for (std::size_t i = 0; i < q.size(); i += 3) q.held[i] = 1;
  for (bool guidance : {false, true}) {
    Pibt8Options opt;
    opt.guidance = guidance;
    Pibt8Generator gen(opt);
    taut::DiscretePlan plan;
    taut::Stats stats;
    const taut::Status st = gen.generate({g, q}, plan, taut::Deadline::never(), stats);
    ASSERT_TRUE(st.ok()) << st.describe();
    expect_valid_plan(g, q, plan, 8, false);
    expect_held_in_place(q, plan);
    int moved = 0;
    for (std::size_t i = 0; i < q.size(); ++i) moved += !q.is_held(i) && plan.configs.back()[i] != q.starts[i];
    EXPECT_GT(moved, 100);
  }
}

TEST(Pibt8HeldAgents, LacamRefusesHeldAgentsNamingSearch) {
  const taut::Grid g = grid_from_rows({"......", "......", "......"});
  taut::Query q = query_of(g, {{{0, 0}, {5, 2}}, {{5, 0}, {0, 2}}}, 0.35);
  q.held = {0, 1};
  Pibt8Options opt;
  opt.search = taut::pibt8::Search::Lacam;
  Pibt8Generator gen(opt);
  taut::DiscretePlan plan;
  taut::Stats stats;
  const taut::Status st = gen.generate({g, q}, plan, taut::Deadline::never(), stats);
  EXPECT_EQ(st.code, taut::Code::ConfigError);
  EXPECT_NE(st.message.find("search"), std::string::npos) << st.message;
  q.held = {0, 0};  // no agent held: planned as before
  EXPECT_TRUE(gen.generate({g, q}, plan, taut::Deadline::never(), stats).ok());
}

}  // namespace
