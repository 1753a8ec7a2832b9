// Distance tables kept through map changes: after cells close or reopen,
// every table the cache keeps (untouched or repaired) equals a table
// searched afresh on the new map, with and without one-way corridors; a
// lazy table whose search never came near the change is kept as it is.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "distance_cache.hpp"
#include "distance_table.hpp"
#include "pibt8_test_util.hpp"
#include "taut/io/instance.hpp"

namespace {

using namespace pibt8_test;
using taut::CellId;
using taut::Grid;
using taut::pibt8::DistanceCache;
using taut::pibt8::DistanceTableBuilder;
using taut::pibt8::GridMoves;

// 321 x 123, full of one-wide aisles.
const Grid& warehouse() {
  static const Grid g = taut::read_movingai_map(map_path("warehouse-20-40-10-2-1.map"));
  return g;
}

std::vector<CellId> free_cells(const Grid& g) {
  std::vector<CellId> cells;
  for (CellId c = 0; c < CellId(g.size()); ++c)
    if (g.free(c)) cells.push_back(c);
  return cells;
}

// Closes `count` random free cells (and their right-hand neighbours).
Grid closed(const Grid& g, std::mt19937& rng, int count) {
  Grid h = g;
  const std::vector<CellId> cells = free_cells(g);
  for (int k = 0; k < count; ++k) {
    const CellId c = cells[rng() % cells.size()];
    h.set_blocked(g.x_of(c), g.y_of(c), true);
    if (g.free(g.x_of(c) + 1, g.y_of(c))) h.set_blocked(g.x_of(c) + 1, g.y_of(c), true);
  }
  return h;
}

void expect_exact(DistanceCache& cache, const Grid& now, const std::vector<CellId>& goals, int connectivity,
                  const taut::Lanes& lanes) {
  const GridMoves fresh_moves(now, connectivity, lanes);
  for (CellId goal : goals) {
    if (!now.free(goal)) continue;
    bool built = false;
    const auto& kept = cache.get(goal, built);
    if (built) continue;  // dropped and made anew: nothing to compare
    const auto fresh = DistanceTableBuilder().build(fresh_moves, goal);
    for (CellId c = 0; c < CellId(now.size()); ++c)
      if (now.free(c)) ASSERT_EQ(kept.at(c), fresh.at(c)) << "goal " << goal << " cell " << c;
  }
}

TEST(Pibt8TableUpdate, KeptTablesEqualFreshOnesAfterCellsCloseAndReopen) {
  std::mt19937 rng(11);
  const std::vector<CellId> cells = free_cells(warehouse());
  for (bool one_way : {false, true}) {
    taut::Lanes lanes = taut::Lanes::of(one_way, 0, 0);
    if (lanes.needs_fit()) lanes.fit(warehouse());
    for (int connectivity : {8, 4}) {
      DistanceCache cache;
      cache.attach(warehouse(), connectivity, lanes);
      std::vector<CellId> goals;
      for (int k = 0; k < 8; ++k) goals.push_back(cells[rng() % cells.size()]);
      for (CellId g : goals) {
        bool built = false;
        cache.get(g, built).complete();
      }
      const Grid shut = closed(warehouse(), rng, 3);
      cache.attach(shut, connectivity, lanes);
      if (cache.moves().cut_off() != taut::kNoCell) continue;  // lanes cut the map: refused upstream
      EXPECT_GT(cache.map_repaired(), 0u);
      expect_exact(cache, shut, goals, connectivity, lanes);
      for (CellId g : goals) {
        bool built = false;
        if (shut.free(g)) cache.get(g, built).complete();
      }
      cache.attach(warehouse(), connectivity, lanes);  // reopened
      expect_exact(cache, warehouse(), goals, connectivity, lanes);
    }
  }
}

TEST(Pibt8TableUpdate, ALazyTableThatNeverSearchedNearTheChangeIsKept) {
  const Grid& g = warehouse();
  DistanceCache cache;
  cache.attach(g, 8);
  // A goal in the top-left corner asked about a neighbour: its search stays there.
  CellId goal = taut::kNoCell, near = taut::kNoCell;
  for (CellId c = 0; c < CellId(g.size()) && near == taut::kNoCell; ++c)
    if (g.free(c) && g.x_of(c) < 20 && g.y_of(c) < 20) {
      if (goal == taut::kNoCell)
        goal = c;
      else if (g.free(g.x_of(goal) + 1, g.y_of(goal)))
        near = g.id(g.x_of(goal) + 1, g.y_of(goal));
    }
  ASSERT_NE(near, taut::kNoCell);
  bool built = false;
  EXPECT_EQ(cache.get(goal, built).at(near), 29u);
  Grid far = g;
  for (int x = g.width() - 30; x < g.width() - 20; ++x) far.set_blocked(x, g.height() - 5, true);
  cache.attach(far, 8);
  EXPECT_EQ(cache.map_kept(), 1u);
  EXPECT_EQ(cache.map_dropped(), 0u);
  cache.get(goal, built);
  EXPECT_FALSE(built);
}

TEST(Pibt8TableUpdate, AChangeOfManyCellsKeepsTablesStaleAndSearchesThemAgainABudgetAQuery) {
  const Grid& g = warehouse();
  const std::vector<CellId> cells = free_cells(g);
  DistanceCache cache;
  cache.attach(g, 8);
  std::vector<CellId> goals, starts;
  std::mt19937 rng(3);
  for (int k = 0; k < 6; ++k) {
    goals.push_back(cells[rng() % cells.size()]);
    starts.push_back(cells[rng() % cells.size()]);
  }
  for (CellId goal : goals) {
    bool built = false;
    cache.get(goal, built).complete();
  }
  Grid shut = g;  // a few hundred cells: every free cell of rows 60 and 61
  for (int y = 60; y <= 61; ++y)
    for (int x = 0; x < g.width(); ++x)
      if (!std::count(goals.begin(), goals.end(), g.id(x, y)) && !std::count(starts.begin(), starts.end(), g.id(x, y)))
        shut.set_blocked(x, y, true);
  cache.attach(shut, 8);
  EXPECT_EQ(cache.stale(), goals.size());
  EXPECT_EQ(cache.map_dropped(), 0u);
  // The query right after the change searches only what it cannot do
  // without (starts the stale tables do not reach); the next ones a budget.
  cache.begin_query();
  const std::size_t forced = cache.refresh_stale(goals, starts, 2);
  EXPECT_EQ(cache.stale(), goals.size() - forced);
  cache.begin_query();
  const std::size_t dropped = forced + cache.refresh_stale(goals, starts, 2);
  EXPECT_GE(dropped, std::min<std::size_t>(goals.size(), forced + 2));
  EXPECT_EQ(cache.stale(), goals.size() - dropped);
  // What is searched anew is exact on the new map.
  const GridMoves now(shut, 8);
  for (CellId goal : goals) {
    bool built = false;
    const auto& t = cache.get(goal, built);
    if (!built) continue;
    const auto fresh = DistanceTableBuilder().build(now, goal);
    for (CellId c = 0; c < CellId(shut.size()); c += 7) ASSERT_EQ(t.at(c), fresh.at(c));
  }
}

}  // namespace
