// PIBT's swap operation: two agents that must pass each other in a one-wide
// aisle. Without swap PIBT pushes them back and forth for ever and LaCAM
// needs many configurations; with swap the one that can back out into the
// open does so, pulling the other after it.
#include <gtest/gtest.h>

#include "pibt8.hpp"
#include "pibt8_test_util.hpp"

namespace {

using namespace pibt8_test;
using taut::pibt8::Pibt8Generator;
using taut::pibt8::Pibt8Options;
using taut::pibt8::Search;

// An 11 x 7 map: open rows at the top and the bottom joined by a one-wide
// aisle at x = 1. Agent 0 starts at the top of the aisle and must reach its
// bottom; agent 1 starts at the bottom and must reach the top; agent 2 waits
// at its goal beside the aisle's mouth.
const taut::Grid& aisle() {
  static const taut::Grid g = grid_from_rows({"...........",  //
                                              "@.@@@@@@@@@",  //
                                              "@.@@@@@@@@@",  //
                                              "@.@@@@@@@@@",  //
                                              "@.@@@@@@@@@",  //
                                              "@.@@@@@@@@@",  //
                                              "..........."});
  return g;
}
taut::Query aisle_query(double radius) {
  return query_of(aisle(), {{{1, 1}, {1, 5}}, {{1, 5}, {1, 1}}, {{4, 0}, {4, 0}}}, radius);
}

taut::Status run(const Pibt8Options& opt, const taut::Query& q, taut::DiscretePlan& plan,
                 taut::Stats& stats) {
  return Pibt8Generator(opt).generate({aisle(), q}, plan, taut::Deadline::never(), stats);
}

TEST(Pibt8Swap, PlainPibtPassesInTheAisleOnlyWithSwap) {
  for (int connectivity : {8, 4}) {
    const taut::Query q = aisle_query(0.35);
    Pibt8Options opt;
    opt.connectivity = connectivity;
    opt.search = Search::None;
    opt.max_steps = 100;
    taut::DiscretePlan plan;
    taut::Stats stats;
    opt.swap = false;
    ASSERT_TRUE(run(opt, q, plan, stats).ok());
    EXPECT_FALSE(plan.reached_goals) << connectivity;
    expect_valid_plan(aisle(), q, plan, connectivity, false);

    opt.swap = true;
    ASSERT_TRUE(run(opt, q, plan, stats).ok());
    EXPECT_TRUE(plan.reached_goals) << connectivity;
    EXPECT_LE(plan.steps(), 20);
    expect_valid_plan(aisle(), q, plan, connectivity);
  }
}

// (For r > 0.354 a pulled agent cannot follow round a corner, so there swap
// only acts on straight passages; this aisle turns at both ends.)
TEST(Pibt8Swap, LacamWithSwapNeedsFarFewerConfigurations) {
  for (double radius : {0.3, 0.35}) {
    for (int connectivity : {8, 4}) {
      const taut::Query q = aisle_query(radius);
      Pibt8Options opt;
      opt.connectivity = connectivity;
      opt.max_nodes = 30;
      taut::DiscretePlan plan;
      taut::Stats stats;
      opt.swap = false;
      ASSERT_TRUE(run(opt, q, plan, stats).ok());
      EXPECT_FALSE(plan.reached_goals) << radius << " " << connectivity;
      expect_valid_plan(aisle(), q, plan, connectivity, false);

      opt.swap = true;
      ASSERT_TRUE(run(opt, q, plan, stats).ok());
      EXPECT_TRUE(plan.reached_goals) << radius << " " << connectivity;
      EXPECT_LT(stats.at("lacam_nodes"), 30);
      expect_valid_plan(aisle(), q, plan, connectivity);
    }
  }
}

}  // namespace
