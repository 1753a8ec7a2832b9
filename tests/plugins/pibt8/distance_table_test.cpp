// Distance tables against a reference octile Dijkstra in double precision,
// reachability, the uint32 fallback, and the cache across calls.
#include "distance_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <random>

#include "distance_cache.hpp"
#include "pibt8.hpp"
#include "pibt8_test_util.hpp"
#include "taut/io/instance.hpp"

namespace {

using namespace pibt8_test;
using taut::pibt8::DistanceTable;
using taut::pibt8::DistanceTableBuilder;
using taut::pibt8::GridMoves;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Textbook Dijkstra with a binary heap, real costs (1 and sqrt 2), moves
// tested directly on the grid.
std::vector<double> reference_distances(const taut::Grid& g, taut::CellId goal, int connectivity) {
  std::vector<double> d(g.size(), kInf);
  using Item = std::pair<double, taut::CellId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  d[goal] = 0.0;
  open.push({0.0, goal});
  while (!open.empty()) {
    const auto [dc, c] = open.top();
    open.pop();
    if (dc > d[c]) continue;
    for (int m = 1; m < (connectivity == 8 ? 9 : 5); ++m) {
      const auto [dx, dy] = taut::kMoves[m];
      if (!taut::move_allowed(g, g.x_of(c), g.y_of(c), dx, dy)) continue;
      const taut::CellId n = g.id(g.x_of(c) + dx, g.y_of(c) + dy);
      const double nd = dc + (dx != 0 && dy != 0 ? std::sqrt(2.0) : 1.0);
      if (nd < d[n]) {
        d[n] = nd;
        open.push({nd, n});
      }
    }
  }
  return d;
}

// Integer costs 29/41 underestimate sqrt(2) by 0.03 %: a table value/29 is
// at most the true distance and at least the true distance minus that error
// on each diagonal step (at most d / sqrt 2 of them).
void expect_matches_reference(const taut::Grid& g, const DistanceTable& t, taut::CellId goal,
                              int connectivity) {
  const std::vector<double> ref = reference_distances(g, goal, connectivity);
  const double per_diagonal = std::sqrt(2.0) - 41.0 / 29.0;
  long reachable = 0;
  for (taut::CellId c = 0; c < taut::CellId(g.size()); ++c) {
    if (ref[c] == kInf) {
      ASSERT_FALSE(t.reachable(c)) << "cell " << c;
      ASSERT_EQ(t.at(c), DistanceTable::kUnreachable);
      continue;
    }
    ++reachable;
    ASSERT_TRUE(t.reachable(c)) << "cell " << c;
    const double got = t.cells(c);
    ASSERT_LE(got, ref[c] + 1e-9) << "cell (" << g.x_of(c) << ", " << g.y_of(c) << ")";
    ASSERT_GE(got, ref[c] - per_diagonal * ref[c] / std::sqrt(2.0) - 1e-9)
        << "cell (" << g.x_of(c) << ", " << g.y_of(c) << ")";
    if (connectivity == 4) ASSERT_EQ(got, ref[c]);
  }
  EXPECT_GT(reachable, 1000);
}

TEST(Pibt8DistanceTable, EqualsReferenceOctileDijkstraOnANonSquareMap) {
  const taut::Grid g = taut::read_movingai_map(map_path("warehouse-20-40-10-2-1.map"));
  ASSERT_NE(g.width(), g.height());
  const taut::Query q = taut::random_query(g, 4, 0.35, 19, 8);
  for (int connectivity : {8, 4}) {
    const GridMoves moves(g, connectivity);
    DistanceTableBuilder builder;
    for (taut::CellId goal : q.goals) {
      const DistanceTable t = builder.build(moves, goal);
      EXPECT_EQ(t.goal(), goal);
      EXPECT_FALSE(t.wide());
      // 2 bytes per cell and 1 for the entering moves, plus the tiles'
      // expanded bits and pointers.
      EXPECT_GE(t.bytes(), 3 * g.size() / 2);
      EXPECT_LE(t.bytes(), g.size() * 7 / 2);
      EXPECT_EQ(t.at(goal), 0u);
      expect_matches_reference(g, t, goal, connectivity);
    }
  }
}

// The same integer costs over all eight moves with a binary heap: the table
// must agree exactly, which checks the canonical pruning of successors.
std::vector<std::uint32_t> integer_distances(const taut::Grid& g, taut::CellId goal,
                                             int connectivity = 8) {
  return integer_distances_to(g, goal, DistanceTable::kUnreachable, [&](int x, int y, int dx, int dy) {
    return (connectivity == 8 || dx == 0 || dy == 0) && taut::move_allowed(g, x, y, dx, dy);
  });
}

TEST(Pibt8DistanceTable, CanonicalSearchIsExactOnObstacleRichMaps) {
  for (const char* name : {"random-32-32-20.map", "warehouse-20-40-10-2-1.map"}) {
    const taut::Grid g = taut::read_movingai_map(map_path(name));
    const GridMoves moves(g, 8);
    DistanceTableBuilder builder;
    // Every 7th free cell as a goal: obstacles on every side of some goal.
    long goals = 0;
    for (taut::CellId goal = 0; goal < taut::CellId(g.size()); goal += 7) {
      if (!g.free(goal)) continue;
      if (++goals > 60) break;
      const DistanceTable t = builder.build(moves, goal);
      const std::vector<std::uint32_t> ref = integer_distances(g, goal);
      for (taut::CellId c = 0; c < taut::CellId(g.size()); ++c)
        ASSERT_EQ(t.at(c), ref[c])
            << name << " goal " << goal << " cell (" << g.x_of(c) << ", " << g.y_of(c) << ")";
    }
    EXPECT_GT(goals, 50);
  }
}

// A non-square grid with scattered obstacles: corners to cut everywhere.
taut::Grid scattered(int width, int height, double density, std::uint32_t seed) {
  taut::Grid g(width, height);
  std::mt19937 rng(seed);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (std::uniform_real_distribution<double>(0, 1)(rng) < density) g.set_blocked(x, y, true);
  return g;
}

// The lazy, goal-directed search (A* toward the first cell asked, resumed
// for later lookups) against a textbook Dijkstra over every legal move:
// every value, whatever the order of lookups, 8- and 4-connected.
TEST(Pibt8DistanceTable, GoalDirectedSearchEqualsPlainDijkstra) {
  const taut::Grid warehouse = taut::read_movingai_map(map_path("warehouse-20-40-10-2-1.map"));
  const taut::Grid grids[] = {warehouse, scattered(67, 29, 0.3, 4), scattered(29, 71, 0.15, 9)};
  std::mt19937 rng(11);
  for (const taut::Grid& g : grids) {
    ASSERT_NE(g.width(), g.height());
    std::vector<taut::CellId> cells;
    for (taut::CellId c = 0; c < taut::CellId(g.size()); ++c)
      if (g.free(c)) cells.push_back(c);
    for (int connectivity : {8, 4}) {
      const GridMoves moves(g, connectivity);
      for (int k = 0; k < 8; ++k) {
        const taut::CellId goal = cells[rng() % cells.size()];
        const taut::CellId start = cells[rng() % cells.size()];
        const std::vector<std::uint32_t> ref = integer_distances(g, goal, connectivity);
        const DistanceTable t(moves, goal);
        ASSERT_EQ(t.at(start), ref[start]) << "goal " << goal << " start " << start;
        if (ref[start] != DistanceTable::kUnreachable && ref[start] > 20 * 29)
          EXPECT_LT(t.expanded(), cells.size());  // the search stopped early
        // Cells near the start first (as PIBT asks), then anywhere.
        for (int q = 0; q < 300; ++q) {
          const int x = g.x_of(start) + int(rng() % 9) - 4, y = g.y_of(start) + int(rng() % 9) - 4;
          if (!g.free(x, y)) continue;
          ASSERT_EQ(t.at(g.id(x, y)), ref[g.id(x, y)]) << "goal " << goal << " cell " << g.id(x, y);
        }
        for (int q = 0; q < 300; ++q) {
          const taut::CellId c = cells[rng() % cells.size()];
          ASSERT_EQ(t.at(c), ref[c]) << "goal " << goal << " cell " << c;
        }
        for (taut::CellId c = 0; c < taut::CellId(g.size()); ++c)
          ASSERT_EQ(t.at(c), ref[c]) << "goal " << goal << " cell " << c << " c" << connectivity;
      }
    }
  }
}

TEST(Pibt8DistanceTable, UnreachableCellsAreMarked) {
  // (0, 0) is reachable from (1, 1) only by cutting a corner; the block on
  // the right is walled off; '@' cells are obstacles.
  const taut::Grid g = grid_from_rows({".@......@..", "@.......@..", "........@@@", "..........."});
  const taut::CellId goal = g.id(3, 3);
  for (int connectivity : {8, 4}) {
    const GridMoves moves(g, connectivity);  // outlives the table
    const DistanceTable t = DistanceTableBuilder().build(moves, goal);
    EXPECT_FALSE(t.reachable(g.id(0, 0)));
    EXPECT_FALSE(t.reachable(g.id(9, 0)));
    EXPECT_FALSE(t.reachable(g.id(10, 1)));
    EXPECT_FALSE(t.reachable(g.id(1, 0)));  // an obstacle
    EXPECT_TRUE(t.reachable(g.id(1, 1)));
    EXPECT_TRUE(t.reachable(g.id(10, 3)));
    // (3, 3) -> (1, 1): two diagonals, or four orthogonal steps.
    EXPECT_EQ(t.at(g.id(1, 1)), connectivity == 8 ? 82u : 116u);
  }
}

// A serpentine corridor long enough that distances exceed 16 bits.
taut::Grid serpentine(int width, int height) {
  taut::Grid g(width, height);
  for (int y = 1; y < height; y += 2) {
    for (int x = 0; x < width; ++x) g.set_blocked(x, y, true);
    g.set_blocked(((y / 2) % 2 == 0) ? width - 1 : 0, y, false);
  }
  return g;
}

TEST(Pibt8DistanceTable, FallsBackToUint32WhenDistancesExceed16Bits) {
  const taut::Grid g = serpentine(61, 101);
  const GridMoves moves(g, 8);
  const DistanceTable t = DistanceTableBuilder().build(moves, g.id(0, 0));
  ASSERT_TRUE(t.wide());
  // 4 bytes per cell and 1 for the entering moves, tiles rounded up to
  // whole chunks on this small map.
  EXPECT_GE(t.bytes(), 5 * g.size() / 2);
  EXPECT_LE(t.bytes(), 8 * g.size());
  EXPECT_GT(t.at(g.id(0, 100)), 0xFFFFu);
  expect_matches_reference(g, t, g.id(0, 0), 8);

  // PIBT reads wide tables too: two agents along the whole corridor.
  // The one ahead goes to the dead end, so neither has to pass the other.
  const taut::Query q = query_of(g, {{{0, 100}, {2, 0}}, {{60, 98}, {0, 0}}}, 0.35);
  taut::pibt8::Pibt8Generator gen;
  taut::DiscretePlan plan;
  taut::Stats stats;
  ASSERT_TRUE(gen.generate({g, q}, plan, taut::Deadline::never(), stats).ok());
  expect_valid_plan(g, q, plan, 8);
}

TEST(Pibt8DistanceCache, TablesAreReusedAcrossCallsAndRebuiltForANewGrid) {
  const taut::Grid g = taut::read_movingai_map(map_path("random-32-32-20.map"));
  const taut::Query first = taut::random_query(g, 30, 0.35, 1, 8);
  taut::pibt8::Pibt8Generator gen;
  taut::DiscretePlan plan;
  taut::Stats stats;
  ASSERT_TRUE(gen.generate({g, first}, plan, taut::Deadline::never(), stats).ok());
  EXPECT_EQ(stats.at("distance_tables"), 30);
  EXPECT_EQ(gen.cache().tables(), 30u);

  // Windowed planning: the agents start where they ended, ten get new goals.
  taut::Query next = first;
  next.starts = plan.configs.back();
  const taut::Query other = taut::random_query(g, 30, 0.35, 2, 8);
  std::size_t fresh = 0;
  for (std::size_t i = 0; i < 10; ++i) {
    const bool used =
        std::find(next.goals.begin(), next.goals.end(), other.goals[i]) != next.goals.end();
    if (used) continue;
    next.goals[i] = other.goals[i];
    ++fresh;
  }
  ASSERT_GT(fresh, 0u);
  ASSERT_TRUE(gen.generate({g, next}, plan, taut::Deadline::never(), stats).ok());
  EXPECT_EQ(stats.at("distance_tables"), double(fresh));
  EXPECT_EQ(stats.at("distance_tables_reused"), double(30 - fresh));
  expect_valid_plan(g, next, plan, 8);

  // The same map with one more obstacle: only the tables whose search came
  // near it are searched anew, the others are kept (table_update_test.cpp
  // checks that what is kept is exact).
  taut::Grid changed = g;
  for (taut::CellId c = 0; c < taut::CellId(g.size()); ++c) {
    const bool used = std::find(next.starts.begin(), next.starts.end(), c) != next.starts.end() ||
                      std::find(next.goals.begin(), next.goals.end(), c) != next.goals.end();
    if (g.free(c) && !used) {
      changed.set_blocked(g.x_of(c), g.y_of(c), true);
      break;
    }
  }
  ASSERT_TRUE(gen.generate({changed, next}, plan, taut::Deadline::never(), stats).ok());
  EXPECT_LE(stats.at("distance_tables"), stats.at("distance_tables_dropped"));
  EXPECT_LT(stats.at("distance_tables"), 30);
  EXPECT_EQ(stats.at("distance_tables") + stats.at("distance_tables_reused"), 30);
  expect_valid_plan(changed, next, plan, 8);
}

TEST(Pibt8DistanceCache, EvictsOnlyTablesNotInUse) {
  const taut::Grid g = taut::read_movingai_map(map_path("random-32-32-20.map"));
  taut::pibt8::Pibt8Options opt;
  // Room for one query's 20 open tables (estimated at 100 KB) and for
  // some 8 of the older queries' tables (about 3 KB each: 16 tiles), not
  // for all 60.
  opt.table_cache_mb = 0.12;
  taut::pibt8::Pibt8Generator gen(opt);
  taut::DiscretePlan plan;
  taut::Stats stats;
  for (std::uint64_t seed : {1, 2, 3}) {
    const taut::Query q = taut::random_query(g, 20, 0.35, seed, 8);
    ASSERT_TRUE(gen.generate({g, q}, plan, taut::Deadline::never(), stats).ok());
    EXPECT_GE(gen.cache().tables(), 20u);
    EXPECT_LT(gen.cache().tables(), 50u);  // older tables were dropped
    expect_valid_plan(g, q, plan, 8);

  }
}

}  // namespace
