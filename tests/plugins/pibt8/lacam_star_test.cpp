// LaCAM* (anytime LaCAM, Okumura IJCAI 2023): never worse than the first
// solution, reaches the optimum of a tiny instance (found here independently
// by Dijkstra over joint configurations), every step legal and disk-safe,
// deterministic for a node budget, stats present.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <queue>

#include "distance_table.hpp"
#include "grid_moves.hpp"
#include "move_table.hpp"
#include "pibt8.hpp"
#include "pibt8_test_util.hpp"
#include "taut/io/instance.hpp"
#include "taut/io/movingai.hpp"

namespace {

using namespace pibt8_test;
using taut::CellId;
using taut::Configuration;
using taut::pibt8::Pibt8Generator;
using taut::pibt8::Pibt8Options;

// Dijkstra over joint configurations: every combination of legal moves with
// distinct targets whose every pair is disk-safe (MoveTable at 2r).
std::int64_t brute_force_optimum(const taut::Grid& g, const taut::Query& q) {
  const taut::pibt8::GridMoves moves(g, 8);
  const taut::pibt8::MoveTable table(2.0 * q.max_radius());
  const std::size_t n = q.size();
  std::map<Configuration, std::int64_t> best;
  using Item = std::pair<std::int64_t, Configuration>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  best[q.starts] = 0;
  open.push({0, q.starts});
  while (!open.empty()) {
    auto [d, c] = open.top();
    open.pop();
    if (d > best[c]) continue;
    if (c == q.goals) return d;
    std::vector<int> m(n, 0);  // the move of each agent, odometer order
    for (;;) {
      bool legal = true;
      Configuration next(n);
      std::int64_t cost = 0;
      for (std::size_t i = 0; i < n && legal; ++i) {
        legal = (moves.mask(c[i]) >> m[i]) & 1u;
        next[i] = moves.target(c[i], m[i]);
        if (!(c[i] == q.goals[i] && next[i] == q.goals[i]))
          cost += taut::pibt8::is_diagonal(m[i]) ? 41 : 29;
      }
      for (std::size_t i = 0; i < n && legal; ++i)
        for (std::size_t j = i + 1; j < n && legal; ++j) {
          const int dx = g.x_of(c[j]) - g.x_of(c[i]), dy = g.y_of(c[j]) - g.y_of(c[i]);
          if (next[i] == next[j]) legal = false;
          else if (std::abs(dx) <= 2 && std::abs(dy) <= 2)
            legal = !table.collide(taut::pibt8::MoveTable::offset_index(dx, dy), m[i], m[j]);
        }
      if (legal) {
        auto it = best.find(next);
        if (it == best.end() || d + cost < it->second) {
          best[next] = d + cost;
          open.push({d + cost, next});
        }
      }
      std::size_t k = 0;
      while (k < n && ++m[k] == taut::pibt8::kMoveCount) m[k++] = 0;
      if (k == n) break;
    }
  }
  return -1;
}

Pibt8Options anytime_options(std::int64_t nodes) {
  Pibt8Options opt;
  opt.anytime = true;
  opt.anytime_seconds = 0.0;  // the node budget alone ends the search
  opt.max_nodes = nodes;
  return opt;
}

// A 7 x 3 corridor with a side pocket: three agents must pass each other.
const std::vector<std::string> kPocket{
    ".......",
    "@.@@@.@",
    "@.@@@@@",
};

TEST(LacamStar, ReachesTheBruteForceOptimumWhereTheFirstSolutionIsWorse) {
  const taut::Grid grid = grid_from_rows(kPocket);
  const taut::Query q =
      query_of(grid, {{{0, 0}, {6, 0}}, {{6, 0}, {0, 0}}, {{1, 0}, {5, 1}}}, 0.35);
  const std::int64_t optimum = brute_force_optimum(grid, q);
  ASSERT_GT(optimum, 0);

  taut::DiscretePlan first, best;
  taut::Stats s1, s2;
  ASSERT_TRUE(Pibt8Generator().generate({grid, q}, first, taut::Deadline::never(), s1).ok());
  ASSERT_TRUE(Pibt8Generator(anytime_options(200000))
                  .generate({grid, q}, best, taut::Deadline::never(), s2)
                  .ok());
  expect_valid_plan(grid, q, first, 8);
  expect_valid_plan(grid, q, best, 8);
  EXPECT_GT(plan_cost(grid, q, first), optimum) << "the instance no longer tests improvement";
  EXPECT_EQ(plan_cost(grid, q, best), optimum);
  EXPECT_EQ(s2.at("lacam_cost"), optimum);
  EXPECT_LE(s2.at("lacam_cost_bound"), optimum);
  // LaCAM*'s first solution takes the cheapest parents known by then.
  EXPECT_LE(s2.at("lacam_first_cost"), plan_cost(grid, q, first));
  EXPECT_GT(s2.at("lacam_first_cost"), optimum);
  EXPECT_GT(s2.at("first_sum_of_costs"), 0);
  EXPECT_GT(s2.at("first_length"), 0);
  EXPECT_EQ(s2.at("raw_sum_of_costs"), plan_sum_of_costs(q, best));
  EXPECT_GE(s2.at("improvements"), 1);
  EXPECT_EQ(s2.at("lacam_optimal"), 1);  // searched out within the budget
  EXPECT_EQ(s1.count("lacam_cost"), 0u);  // the default search is unchanged
}

TEST(LacamStar, NeverWorseLegalAndDeterministicOnARealMap) {
  const taut::Grid grid = taut::read_movingai_map(map_path("random-32-32-20.map"));
  const taut::Query q = taut::random_query(grid, 60, 0.35, 5, 8);
  taut::DiscretePlan first, a, b;
  taut::Stats s0, sa, sb;
  ASSERT_TRUE(Pibt8Generator().generate({grid, q}, first, taut::Deadline::never(), s0).ok());
  ASSERT_TRUE(
      Pibt8Generator(anytime_options(4000)).generate({grid, q}, a, taut::Deadline::never(), sa).ok());
  ASSERT_TRUE(
      Pibt8Generator(anytime_options(4000)).generate({grid, q}, b, taut::Deadline::never(), sb).ok());
  expect_valid_plan(grid, q, a, 8);
  EXPECT_EQ(a.configs, b.configs);
  EXPECT_EQ(sa.at("lacam_cost"), sb.at("lacam_cost"));
  EXPECT_LE(sa.at("lacam_first_cost"), plan_cost(grid, q, first));
  EXPECT_LE(sa.at("lacam_cost"), sa.at("lacam_first_cost"));
  EXPECT_LE(plan_cost(grid, q, a), plan_cost(grid, q, first));
  EXPECT_EQ(sa.at("lacam_cost"), plan_cost(grid, q, a));
  EXPECT_EQ(sa.at("raw_sum_of_costs"), plan_sum_of_costs(q, a));
  // The first solution is timed within the search, before its improvements.
  EXPECT_LE(sa.at("first_solution_ms"), sa.at("pibt_ms"));
  EXPECT_LE(sa.at("lacam_cost_bound"), sa.at("lacam_cost"));
  EXPECT_GT(sa.at("lacam_cost_bound"), 0);
  EXPECT_EQ(sa.at("improvements") > 0, sa.at("lacam_cost") < sa.at("lacam_first_cost"));
}

TEST(LacamStar, CostsAndLengthsTellDiagonalsByCoordinatesOnATwoWideMap) {
  // On a 2 x 7 map a move from (1, y) to (0, y + 1) changes the cell id by
  // 1, as an orthogonal step does: costs and lengths must not be fooled. The
  // agent's only shortest way takes one such diagonal.
  const taut::Grid grid(2, 7);
  taut::Query q = query_of(grid, {{{1, 0}, {0, 6}}}, 0.35);
  taut::DiscretePlan plan;
  taut::Stats stats;
  ASSERT_TRUE(Pibt8Generator(anytime_options(20000)).generate({grid, q}, plan, taut::Deadline::never(), stats).ok());
  expect_valid_plan(grid, q, plan, 8);
  double length = 0.0;
  bool down_left = false;
  for (int k = 1; k <= plan.steps(); ++k)
    for (std::size_t i = 0; i < q.size(); ++i) {
      const CellId a = plan.configs[k - 1][i], b = plan.configs[k][i];
      const int dx = grid.x_of(b) - grid.x_of(a), dy = grid.y_of(b) - grid.y_of(a);
      length += (dx != 0 && dy != 0) ? std::sqrt(2.0) : (dx != 0 || dy != 0) ? 1.0 : 0.0;
      down_left = down_left || (dx != 0 && dy != 0 && std::abs(int(b) - int(a)) == 1);
    }
  ASSERT_TRUE(down_left) << "the plan no longer makes the move this test is about";
  EXPECT_EQ(stats.at("lacam_cost"), plan_cost(grid, q, plan));
  EXPECT_NEAR(stats.at("raw_length"), length, 1e-9);
}

TEST(LacamStar, ParametersAreReadAndChecked) {
  Pibt8Generator gen;
  ASSERT_TRUE(
      gen.configure(taut::Params::from_toml("anytime = true\nanytime_seconds = 2.5")).ok());
  EXPECT_TRUE(gen.options().anytime);
  EXPECT_EQ(gen.options().anytime_seconds, 2.5);
  try {
    gen.configure(taut::Params::from_toml("anytime_seconds = -1"));
    ADD_FAILURE() << "anytime_seconds = -1 was accepted";
  } catch (const taut::Error& e) {
    EXPECT_EQ(e.code(), taut::Code::ConfigError);
    EXPECT_NE(std::string(e.what()).find("anytime_seconds"), std::string::npos);
  }
  try {
    Pibt8Generator().configure(taut::Params::from_toml("anytime = true\nsearch = \"none\""));
    ADD_FAILURE() << "anytime without LaCAM was accepted";
  } catch (const taut::Error& e) {
    EXPECT_EQ(e.code(), taut::Code::ConfigError);
    EXPECT_NE(std::string(e.what()).find("anytime"), std::string::npos);
  }
}

}  // namespace
