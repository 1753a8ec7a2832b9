// Soundness under stress: random small maps, radii anywhere in (0, 0.5),
// dense agents, both connectivities, plain PIBT and LaCAM, with and without
// waiting and clearing. Every plan must be legal and collision-free whether
// or not it reaches the goals.
#include <gtest/gtest.h>

#include <random>

#include "pibt8.hpp"
#include "pibt8_test_util.hpp"
#include "taut/io/instance.hpp"

namespace {

using namespace pibt8_test;

TEST(Pibt8Fuzz, EveryPlanIsLegalAndCollisionFree) {
  std::mt19937_64 rng(20240601);
  int plans = 0, solved = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const int w = 6 + int(rng() % 10), h = 5 + int(rng() % 8);
    taut::Grid grid(w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (rng() % 100 < 18) grid.set_blocked(x, y, true);
    const double radius = 0.05 + double(rng() % 1000) / 1000.0 * 0.44;
    const int connectivity = rng() % 2 ? 8 : 4;
    const int agents =
        std::max(2, int(double(grid.free_count()) * (0.1 + double(rng() % 40) / 100)));
    taut::Query query;
    try {
      query = taut::random_query(grid, agents, radius, rng(), connectivity);
    } catch (const taut::Error&) {
      continue;  // too few cells in the largest component
    }
    for (const auto search : {taut::pibt8::Search::None, taut::pibt8::Search::Lacam}) {
      taut::pibt8::Pibt8Options opt;
      opt.connectivity = connectivity;
      opt.search = search;
      opt.max_steps = search == taut::pibt8::Search::None ? 120 : 0;
      opt.max_nodes = 400;
      opt.waiting = rng() % 2;
      opt.clearing = rng() % 2;
      taut::pibt8::Pibt8Generator gen(opt);
      taut::DiscretePlan plan;
      taut::Stats stats;
      ASSERT_TRUE(gen.generate({grid, query}, plan, taut::Deadline::never(), stats).ok());
      SCOPED_TRACE("trial " + std::to_string(trial) + " r=" + std::to_string(radius) + " c" +
                   std::to_string(connectivity));
      expect_valid_plan(grid, query, plan, connectivity, /*require_goals=*/false);
      if (HasFailure()) return;
      ++plans;
      solved += plan.reached_goals;
    }
  }
  EXPECT_GT(plans, 150);
  EXPECT_GT(solved, plans / 2);  // the instances are not all hopeless
}

}  // namespace
