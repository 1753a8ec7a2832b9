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
  for (unsigned threads : {1u, 2u}) {
    std::atomic<bool> cancel{true};
    DistanceCache cache;
    cache.attach(warehouse(), 8);
    cache.begin_query();
    const taut::Status st =
        cache.prefetch(goals, starts, threads, taut::Deadline(taut::Deadline::Clock::time_point::max(), &cancel));
    EXPECT_EQ(st.code, taut::Code::Cancelled) << st.message;
    std::size_t expanded = 0;
    for (const taut::CellId g : goals) {
      bool built = false;
      expanded += cache.get(g, built).expanded();
    }
    EXPECT_EQ(expanded, 0u);  // no table was searched
  }
}

TEST(Pibt8DistanceCache, RelieveDropsOldTablesThenForgetsTheBiggestSearches) {
  std::vector<taut::CellId> goals, starts;
  spread_query(goals, starts, 64);
  DistanceCache cache;
  cache.attach(warehouse(), 8);
  cache.begin_query();
  ASSERT_TRUE(cache.prefetch(goals, starts, 1, taut::Deadline::never()).ok());
  const std::size_t held = cache.bytes();
  std::vector<std::uint32_t> before;
  for (std::size_t i = 0; i < goals.size(); ++i) {
    bool built = false;
    before.push_back(cache.get(goals[i], built).at(starts[i]));
  }
  EXPECT_TRUE(cache.relieve(held));  // within the budget: nothing to do
  EXPECT_EQ(cache.resets(), 0u);
  EXPECT_TRUE(cache.relieve(held / 2));
  EXPECT_GT(cache.resets(), 0u);
  EXPECT_LE(cache.bytes(), held / 4);
  // Searched again when asked, to the same values.
  for (std::size_t i = 0; i < goals.size(); ++i) {
    bool built = false;
    EXPECT_EQ(cache.get(goals[i], built).at(starts[i]), before[i]) << i;
    EXPECT_FALSE(built);
  }
  // Grown past a budget it was just reset to: the working set does not fit.
  EXPECT_FALSE(cache.relieve(held / 64));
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

// The budget holds what the tables hold, not what they might: on a 1500 x
// 700 open map 300 agents' open tables might each reach 5 bytes a cell (1.5
// GB together), yet searched only where the agents go they fit in 256 MB.
// A budget below what one table holds before it searches refuses the query.
TEST(Pibt8DistanceCache, TheBudgetIsOnWhatTheTablesHoldNotOnTheWorstCase) {
  const taut::Grid open(1500, 700);
  const taut::Query q = taut::random_query(open, 300, 0.35, 4, 8);
  taut::pibt8::Pibt8Options opt;
  opt.search = taut::pibt8::Search::None;
  opt.table_cache_mb = 256.0;
  ASSERT_GT(300.0 * 5 * open.size(), 5 * opt.table_cache_mb * 1048576) << "the worst case no longer dwarfs the budget";
  taut::pibt8::Pibt8Generator gen(opt);
  taut::DiscretePlan plan;
  taut::Stats stats;
  const taut::Status st = gen.generate({open, q}, plan, taut::Deadline::never(), stats);
  ASSERT_TRUE(st.ok()) << st.describe();
  EXPECT_TRUE(plan.reached_goals);
  EXPECT_LE(gen.cache().bytes(), std::size_t(opt.table_cache_mb * 1048576));
  expect_valid_plan(open, q, plan, 8);

  opt.table_cache_mb = 0.02;  // 20 KB: one table's tile index alone takes 32 KB here
  taut::pibt8::Pibt8Generator tiny(opt);
  const taut::Status refused = tiny.generate({open, q}, plan, taut::Deadline::never(), stats);
  EXPECT_EQ(refused.code, taut::Code::OutOfMemory) << refused.describe();
  EXPECT_NE(refused.message.find("table_cache_mb = 0"), std::string::npos) << refused.message;
  EXPECT_EQ(tiny.cache().tables(), 0u);
}

// Under pressure the tables are searched again, not refused: a budget that
// holds what this query's tables hold after one step but not all they grow
// to while planning gives the same plan as a roomy one.
TEST(Pibt8DistanceCache, UnderPressureTablesAreSearchedAgainToTheSamePlan) {
  // 1,200 agents: crowds push agents off their ways, so the tables grow
  // after the first step (about 30 MB then, 35 MB at the end).
  const taut::Query q = taut::random_query(warehouse(), 1200, 0.35, 5, 8);
  taut::pibt8::Pibt8Options opt;
  opt.search = taut::pibt8::Search::None;
  taut::DiscretePlan want, got;
  taut::Stats stats;
  opt.max_steps = 1;
  ASSERT_TRUE(taut::pibt8::Pibt8Generator(opt).generate({warehouse(), q}, got, taut::Deadline::never(), stats).ok());
  const double first_step_mb = stats.at("distance_table_mb");
  opt.max_steps = 0;
  ASSERT_TRUE(taut::pibt8::Pibt8Generator(opt).generate({warehouse(), q}, want, taut::Deadline::never(), stats).ok());
  const double peak_mb = stats.at("distance_table_mb");
  EXPECT_EQ(stats.at("distance_table_resets"), 0.0);
  ASSERT_GT(peak_mb, 1.1 * first_step_mb) << "the plan no longer grows its tables after its first step";
  opt.table_cache_mb = (first_step_mb + peak_mb) / 2;
  taut::pibt8::Pibt8Generator tight(opt);
  const taut::Status st = tight.generate({warehouse(), q}, got, taut::Deadline::never(), stats);
  ASSERT_TRUE(st.ok()) << st.describe();
  EXPECT_GT(stats.at("distance_table_resets"), 0.0);
  EXPECT_EQ(got.configs, want.configs);
}

}  // namespace
