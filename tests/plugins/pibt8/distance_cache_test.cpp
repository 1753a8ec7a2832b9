// Lazy distance tables against eager ones, and the cache's limits: the
// deadline, exceptions on worker threads, the CPU affinity, the byte budget.
#include <gtest/gtest.h>
#include <sched.h>

#include <atomic>
#include <new>
#include <random>

#include "distance_cache.hpp"
#include "distance_table.hpp"
#include "pibt8.hpp"
#include "pibt8_test_util.hpp"
#include "taut/io/instance.hpp"

namespace {

using namespace pibt8_test;
using taut::pibt8::DistanceCache;
using taut::pibt8::DistanceTable;
using taut::pibt8::DistanceTableBuilder;
using taut::pibt8::GridMoves;

// The warehouse map is 321 x 123: not square, and full of one-wide aisles.
const taut::Grid& warehouse() {
  static const taut::Grid g = taut::read_movingai_map(map_path("warehouse-20-40-10-2-1.map"));
  return g;
}

std::vector<taut::CellId> free_cells(const taut::Grid& g) {
  std::vector<taut::CellId> cells;
  for (taut::CellId c = 0; c < taut::CellId(g.size()); ++c)
    if (!g.blocked(g.x_of(c), g.y_of(c))) cells.push_back(c);
  return cells;
}

TEST(Pibt8LazyTable, EqualsTheEagerTableWhateverTheOrderOfLookups) {
  const std::vector<taut::CellId> cells = free_cells(warehouse());
  std::mt19937 rng(5);
  for (int connectivity : {8, 4}) {
    const GridMoves moves(warehouse(), connectivity);
    for (int k = 0; k < 6; ++k) {
      const taut::CellId goal = cells[rng() % cells.size()];
      const DistanceTable eager = DistanceTableBuilder().build(moves, goal);
      const DistanceTable lazy(moves, goal);
      EXPECT_EQ(lazy.at(goal), 0u);
      for (int q = 0; q < 200; ++q) {
        const taut::CellId c = cells[rng() % cells.size()];
        ASSERT_EQ(lazy.at(c), eager.at(c)) << "goal " << goal << " cell " << c;
      }
      for (taut::CellId c = 0; c < taut::CellId(moves.size()); ++c)
        ASSERT_EQ(lazy.at(c), eager.at(c)) << "goal " << goal << " cell " << c;
      EXPECT_TRUE(lazy.is_complete());
    }
  }
}

TEST(Pibt8LazyTable, AShortTripSearchesOnlyNearTheGoal) {
  const GridMoves moves(warehouse(), 8);
  const taut::CellId goal = warehouse().id(10, 1);
  const DistanceTable lazy(moves, goal);
  EXPECT_EQ(lazy.at(warehouse().id(13, 1)), 3 * taut::pibt8::kOrthogonalCost);
  EXPECT_FALSE(lazy.is_complete());
  const DistanceTable eager = DistanceTableBuilder().build(moves, goal);
  EXPECT_EQ(lazy.at(warehouse().id(300, 100)), eager.at(warehouse().id(300, 100)));
}

// Goals spread over the map, one agent each, starts far from the goals.
void spread_query(std::vector<taut::CellId>& goals, std::vector<taut::CellId>& starts, int n) {
  const std::vector<taut::CellId> cells = free_cells(warehouse());
  for (int i = 0; i < n; ++i) {
    goals.push_back(cells[std::size_t(i) * 97 % cells.size()]);
    starts.push_back(cells[(std::size_t(i) * 97 + cells.size() / 2) % cells.size()]);
  }
}

TEST(Pibt8DistanceCache, PrefetchStopsAtTheDeadline) {
  std::vector<taut::CellId> goals, starts;
  spread_query(goals, starts, 64);
  for (unsigned threads : {1u, 2u}) {
    DistanceCache cache;
    cache.attach(warehouse(), 8);
    cache.begin_query();
    const taut::Deadline past = taut::Deadline::in_seconds(0.0);
    const taut::Status st = cache.prefetch(goals, starts, threads, past);
    EXPECT_EQ(st.code, taut::Code::Timeout) << st.message;
    // Each table stopped within a few thousand cells of its goal.
    std::size_t complete = 0;
    for (taut::CellId g : goals) {
      bool built = false;
      complete += cache.get(g, built).is_complete();
    }
    EXPECT_EQ(complete, 0u);
  }
}

TEST(Pibt8DistanceCache, PrefetchStopsWhenCancelled) {
  std::vector<taut::CellId> goals, starts;
  spread_query(goals, starts, 64);
  std::atomic<bool> cancel{false};
  DistanceCache cache;
  cache.attach(warehouse(), 8);
  cache.begin_query();
  std::atomic<int> searched{0};
  cache.before_search = [&](taut::CellId) {
    if (++searched == 3) cancel = true;
  };
  const taut::Status st =
      cache.prefetch(goals, starts, 2, taut::Deadline(taut::Deadline::Clock::time_point::max(), &cancel));
  EXPECT_EQ(st.code, taut::Code::Cancelled) << st.message;
  EXPECT_LT(searched.load(), 64);
}

TEST(Pibt8DistanceCache, OutOfMemoryOnAWorkerThreadIsAStatus) {
  std::vector<taut::CellId> goals, starts;
  spread_query(goals, starts, 64);
  for (unsigned threads : {1u, 2u, 4u}) {
    DistanceCache cache;
    cache.attach(warehouse(), 8);
    cache.begin_query();
    std::atomic<int> searched{0};
    cache.before_search = [&](taut::CellId) {
      if (++searched == 20) throw std::bad_alloc();
    };
    const taut::Status st =
        cache.prefetch(goals, starts, threads, taut::Deadline::never());
    EXPECT_EQ(st.code, taut::Code::OutOfMemory) << st.message;
    EXPECT_NE(st.message.find("distance tables"), std::string::npos);
  }
}

TEST(Pibt8DistanceCache, DefaultThreadCountFollowsTheCpuAffinity) {
  cpu_set_t saved;
  ASSERT_EQ(sched_getaffinity(0, sizeof(saved), &saved), 0);
  int first = 0;
  while (!CPU_ISSET(first, &saved)) ++first;
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(first, &one);
  ASSERT_EQ(sched_setaffinity(0, sizeof(one), &one), 0);
  const unsigned pinned = taut::pibt8::available_cpus();
  ASSERT_EQ(sched_setaffinity(0, sizeof(saved), &saved), 0);
  EXPECT_EQ(pinned, 1u);
  EXPECT_EQ(taut::pibt8::available_cpus(), unsigned(CPU_COUNT(&saved)));
}

TEST(Pibt8DistanceCache, AQueryWhoseTablesCannotFitIsRefusedUpFront) {
  const taut::Query q = taut::random_query(warehouse(), 40, 0.35, 3, 8);
  taut::pibt8::Pibt8Options opt;
  // 40 open tables of 39,483 cells are estimated at 40 * 5 * 39,483 bytes
  // = 7.5 MB.
  opt.table_cache_mb = 6.0;
  taut::pibt8::Pibt8Generator gen(opt);
  taut::DiscretePlan plan;
  taut::Stats stats;
  const taut::Status st = gen.generate({warehouse(), q}, plan, taut::Deadline::never(), stats);
  EXPECT_EQ(st.code, taut::Code::OutOfMemory);
  EXPECT_NE(st.message.find("table_cache_mb = 6"), std::string::npos) << st.message;
  EXPECT_EQ(gen.cache().tables(), 0u);
  opt.table_cache_mb = 8.0;
  taut::pibt8::Pibt8Generator roomy(opt);
  ASSERT_TRUE(roomy.generate({warehouse(), q}, plan, taut::Deadline::never(), stats).ok());
  EXPECT_LE(roomy.cache().bytes(), std::size_t(8.0 * 1048576));
  expect_valid_plan(warehouse(), q, plan, 8);
}

}  // namespace
