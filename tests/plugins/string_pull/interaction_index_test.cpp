// The per-step spatial hash of agents: nearest-agent distances and the
// critical-region test of a swept disk, against brute force (all pairs, cell
// by cell) on non-square maps with clustered and spread-out agents.
#include "interaction_index.hpp"

#include <gtest/gtest.h>

#include <random>

#include "common/random_trajectories.hpp"
#include "plan_builders.hpp"

namespace {

using namespace string_pull_test;
using taut::string_pull::InteractionIndex;
using taut::segment_box_distance;

TEST(InteractionIndex, SegmentBoxDistanceByHand) {
  const Vec2 lo(1.5, 1.5), hi(4.5, 4.5);
  EXPECT_DOUBLE_EQ(segment_box_distance({0, 0}, {6, 6}, lo, hi), 0.0);        // through it
  EXPECT_DOUBLE_EQ(segment_box_distance({0, 0}, {6, 0}, lo, hi), 1.5);        // parallel to an edge
  EXPECT_DOUBLE_EQ(segment_box_distance({0, 0}, {1, 1}, lo, hi), std::sqrt(0.5));  // endpoint to corner
  EXPECT_NEAR(segment_box_distance({0, 3}, {3, 0}, lo, hi), 0.0, 1e-15);       // touches the corner
  EXPECT_NEAR(segment_box_distance({0, 6}, {6, 5}, lo, hi), 4.5 / std::sqrt(37.0), 1e-12);   // below it
  EXPECT_NEAR(segment_box_distance({0, 0}, {6, 1}, lo, hi), 4.5 / std::sqrt(37.0), 1e-12);  // corner to line
}

TEST(InteractionIndex, NearestMatchesBruteForce) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    // Wide maps (several buckets across) with a dense cluster and stragglers.
    const Grid g = taut::test_support::random_grid(41 + int(seed % 3) * 9, 19 + int(seed % 4) * 5, 0.1, seed);
    const int agents = 12 + int(seed * 7 % 40);
    const DiscretePlan plan = plan_from_walks(g, taut::test_support::random_walks(g, agents, 20, seed));
    const InteractionIndex index(g, plan);
    for (int s = 0; s <= plan.steps(); ++s)
      for (std::size_t i = 0; i < plan.agents(); ++i) {
        int best = InteractionIndex::kNearCap;
        for (std::size_t j = 0; j < plan.agents(); ++j)
          if (j != i) best = std::min(best, chebyshev(g, plan, s, i, j));
        ASSERT_EQ(index.nearest(s, int(i)), best) << "seed " << seed << " step " << s << " agent " << i;
        ASSERT_EQ(index.interacting(s, int(i)), best <= 2);
      }
  }
}

TEST(InteractionIndex, ClearMatchesBruteForce) {
  std::mt19937_64 rng(7);
  int blocked = 0, tests = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Grid g(37, 23);
    const DiscretePlan plan = plan_from_walks(g, taut::test_support::random_walks(g, 60, 12, seed));
    for (int hops : {1, 2}) {
      const InteractionIndex index(g, plan, 2, hops);
      std::uniform_real_distribution<double> px(0.0, 36.0), py(0.0, 22.0), step(-1.0, 1.0);
      for (int k = 0; k < 1000; ++k) {
        const int s = int(rng() % plan.steps());
        const std::size_t agent = rng() % plan.agents();
        // Segments near the agent's own cell (as pulled strings are) and anywhere.
        Vec2 a = k % 2 ? Vec2(px(rng), py(rng))
                       : taut::cell_centre(g, plan.configs[s][agent]) + Vec2(3 * step(rng), 3 * step(rng));
        Vec2 b = a + Vec2(step(rng), step(rng));
        const double r = k % 3 ? 0.35 : 0.45;
        const bool expect = !enters_critical_region(g, plan, agent, s, a, b, r, hops);
        ASSERT_EQ(index.clear(int(agent), s, a, b, r), expect)
            << "seed " << seed << " step " << s << " agent " << agent << " (" << a.transpose() << ") -> ("
            << b.transpose() << ")";
        blocked += !expect;
        ++tests;
      }
    }
  }
  EXPECT_GT(blocked, tests / 10);
  EXPECT_LT(blocked, tests * 9 / 10);
}

}  // namespace
