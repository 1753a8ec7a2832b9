// pibt8 on the test maps: legal moves, goals reached, no collision at the
// configured radius, in 8- and 4-connected mode.
#include <gtest/gtest.h>

#include <algorithm>

#include <tuple>

#include "pibt8.hpp"
#include "pibt8_test_util.hpp"
#include "taut/io/instance.hpp"
#include "taut/io/movingai.hpp"

namespace {

using namespace pibt8_test;
using taut::pibt8::Pibt8Generator;
using taut::pibt8::Pibt8Options;

struct Instance {
  const char* map;
  const char* scenario;
};
constexpr Instance kWarehouse{"warehouse-20-40-10-2-1.map", "warehouse-20-40-10-2-1-random-3.scen"};
constexpr Instance kRandom{"random-32-32-20.map", "random-32-32-20-random-1.scen"};

// (instance, radius, connectivity, from scenario or random_query)
using PlanCase = std::tuple<Instance, double, int, bool>;

class Pibt8Plans : public ::testing::TestWithParam<PlanCase> {};

TEST_P(Pibt8Plans, LegalCollisionFreeAndComplete) {
  const auto [inst, radius, connectivity, from_scenario] = GetParam();
  const taut::Grid grid = taut::read_movingai_map(map_path(inst.map));
  const taut::Query query =
      from_scenario ? taut::query_from_scenario(grid, taut::read_scenario(map_path(inst.scenario)),
                                                200, radius)
                    : taut::random_query(grid, 200, radius, 7, connectivity);
  Pibt8Options opt;
  opt.connectivity = connectivity;
  Pibt8Generator gen(opt);
  taut::DiscretePlan plan;
  taut::Stats stats;
  const taut::Status st = gen.generate({grid, query}, plan, taut::Deadline::never(), stats);
  ASSERT_TRUE(st.ok()) << st.describe();
  const MoveCounts counts = expect_valid_plan(grid, query, plan, connectivity);
  EXPECT_GT(counts.orthogonal, 0);
  // Unless the 8-connected search stalled and fell back to 4-connected
  // moves (FallsBackToFourConnectedMovesAfterItsBudget): at r = 0.45 on
  // random-32-32-20 it does.
  if (connectivity == 8 && stats.at("fallback_connectivity") == 0) EXPECT_GT(counts.diagonal, 0);
  if (radius < 0.4) EXPECT_EQ(stats.at("fallback_connectivity"), 0);
  EXPECT_EQ(stats.at("pibt_steps"), plan.steps());
  EXPECT_EQ(stats.at("distance_tables"), 200);
}

std::string plan_case_name(const ::testing::TestParamInfo<PlanCase>& info) {
  const auto [inst, radius, connectivity, from_scenario] = info.param;
  std::string s = std::string(inst.map).substr(0, std::string(inst.map).find('-'));
  s += "_r" + std::to_string(int(radius * 100 + 0.5));
  s += "_c" + std::to_string(connectivity);
  s += from_scenario ? "_scenario" : "_random";
  return s;
}

INSTANTIATE_TEST_SUITE_P(Maps, Pibt8Plans,
                         ::testing::Combine(::testing::Values(kWarehouse, kRandom),
                                            ::testing::Values(0.35, 0.45), ::testing::Values(8, 4),
                                            ::testing::Bool()),
                         plan_case_name);

// Plain PIBT (no search) on the same instances: it may livelock before every
// agent is home, but every step is legal and collision-free.
class Pibt8PlainSteps : public ::testing::TestWithParam<PlanCase> {};

TEST_P(Pibt8PlainSteps, LegalAndCollisionFree) {
  const auto [inst, radius, connectivity, from_scenario] = GetParam();
  const taut::Grid grid = taut::read_movingai_map(map_path(inst.map));
  const taut::Query query =
      taut::query_from_scenario(grid, taut::read_scenario(map_path(inst.scenario)), 200, radius);
  Pibt8Options opt;
  opt.connectivity = connectivity;
  opt.search = taut::pibt8::Search::None;
  opt.max_steps = 300;
  Pibt8Generator gen(opt);
  taut::DiscretePlan plan;
  taut::Stats stats;
  ASSERT_TRUE(gen.generate({grid, query}, plan, taut::Deadline::never(), stats).ok());
  EXPECT_GT(plan.steps(), 10);
  const MoveCounts counts = expect_valid_plan(grid, query, plan, connectivity, false);
  // Unless the 8-connected search stalled and fell back to 4-connected
  // moves (FallsBackToFourConnectedMovesAfterItsBudget): at r = 0.45 on
  // random-32-32-20 it does.
  if (connectivity == 8 && stats.at("fallback_connectivity") == 0) EXPECT_GT(counts.diagonal, 0);
  if (radius < 0.4) EXPECT_EQ(stats.at("fallback_connectivity"), 0);
}

INSTANTIATE_TEST_SUITE_P(Maps, Pibt8PlainSteps,
                         ::testing::Combine(::testing::Values(kWarehouse, kRandom),
                                            ::testing::Values(0.35, 0.45), ::testing::Values(8, 4),
                                            ::testing::Values(true)),
                         plan_case_name);

// Two agents that must swap in a one-wide corridor whose only passing place
// is the aisle above: PIBT pushes them back and forth forever, LaCAM finds
// the way round (without PIBT's swap, which solves this at once: swap_test).
TEST(Pibt8Search, LacamSolvesACorridorSwapThatPlainPibtCannot) {
  const taut::Grid grid = grid_from_rows({"......", "@.@@@@", "@.@@@@", "......"});
  for (double radius : {0.35, 0.45}) {
    for (int connectivity : {8, 4}) {
      const taut::Query q = query_of(grid, {{{1, 1}, {1, 2}}, {{1, 2}, {1, 1}}}, radius);
      Pibt8Options opt;
      opt.connectivity = connectivity;
      opt.max_steps = 200;
      opt.swap = false;
      opt.search = taut::pibt8::Search::None;
      taut::DiscretePlan plan;
      taut::Stats stats;
      ASSERT_TRUE(
          Pibt8Generator(opt).generate({grid, q}, plan, taut::Deadline::never(), stats).ok());
      EXPECT_EQ(plan.steps(), 200);
      EXPECT_FALSE(plan.reached_goals);
      expect_valid_plan(grid, q, plan, connectivity, false);

      opt.search = taut::pibt8::Search::Lacam;
      ASSERT_TRUE(
          Pibt8Generator(opt).generate({grid, q}, plan, taut::Deadline::never(), stats).ok());
      EXPECT_GT(stats.at("lacam_revisits"), 0);
      expect_valid_plan(grid, q, plan, connectivity);
    }
  }
}

taut::Query random_instance(const taut::Grid& grid, int agents, std::uint64_t seed) {
  return taut::random_query(grid, agents, 0.35, seed, 8);
}

TEST(Pibt8Determinism, SameSeedGivesTheSamePlan) {
  const taut::Grid grid = taut::read_movingai_map(map_path(kRandom.map));
  const taut::Query query = random_instance(grid, 120, 3);
  taut::DiscretePlan a, b;
  taut::Stats stats;
  Pibt8Generator g1, g2;
  ASSERT_TRUE(g1.generate({grid, query}, a, taut::Deadline::never(), stats).ok());
  ASSERT_TRUE(g2.generate({grid, query}, b, taut::Deadline::never(), stats).ok());
  EXPECT_EQ(a.configs, b.configs);
  // The same object again (its tables now cached) plans the same.
  taut::DiscretePlan c;
  ASSERT_TRUE(g1.generate({grid, query}, c, taut::Deadline::never(), stats).ok());
  EXPECT_EQ(a.configs, c.configs);
}

TEST(Pibt8Determinism, DifferentSeedsBreakTiesDifferently) {
  const taut::Grid grid = taut::read_movingai_map(map_path(kRandom.map));
  taut::Query query = random_instance(grid, 120, 3);
  auto plan_with = [&](std::int64_t param_seed, std::uint64_t query_seed) {
    Pibt8Options opt;
    opt.seed = param_seed;
    Pibt8Generator gen(opt);
    taut::Query q = query;
    q.seed = query_seed;
    taut::DiscretePlan plan;
    taut::Stats stats;
    EXPECT_TRUE(gen.generate({grid, q}, plan, taut::Deadline::never(), stats).ok());
    expect_valid_plan(grid, q, plan, 8);
    return plan.configs;
  };
  const auto base = plan_with(0, 0);
  EXPECT_NE(base, plan_with(1, 0));
  EXPECT_NE(base, plan_with(0, 1));
  EXPECT_NE(plan_with(1, 0), plan_with(2, 0));
}

TEST(Pibt8Limits, TinyStepCapStopsBeforeTheGoals) {
  const taut::Grid grid = taut::read_movingai_map(map_path(kWarehouse.map));
  const taut::Query query = random_instance(grid, 50, 11);
  for (const char* search : {"none", "lacam"}) {
    Pibt8Generator gen;
    ASSERT_TRUE(gen.configure(taut::Params::from_toml(std::string("max_steps = 3\nsearch = \"") +
                                                      search + "\""))
                    .ok());
    taut::DiscretePlan plan;
    taut::Stats stats;
    const taut::Status st = gen.generate({grid, query}, plan, taut::Deadline::never(), stats);
    ASSERT_TRUE(st.ok()) << st.describe();
    // Plain PIBT plans exactly the cap; LaCAM stops when its path reaches
    // it and returns the best configuration seen, no deeper.
    if (std::string(search) == "none") EXPECT_EQ(plan.steps(), 3);
    EXPECT_LE(plan.steps(), 3) << search;
    EXPECT_FALSE(plan.reached_goals);
    expect_valid_plan(grid, query, plan, 8, /*require_goals=*/false);
  }
}

TEST(Pibt8Limits, LacamNodeCapStopsTheSearch) {
  const taut::Grid grid = taut::read_movingai_map(map_path(kWarehouse.map));
  const taut::Query query = random_instance(grid, 50, 11);
  Pibt8Options opt;
  opt.max_nodes = 5;
  Pibt8Generator gen(opt);
  taut::DiscretePlan plan;
  taut::Stats stats;
  ASSERT_TRUE(gen.generate({grid, query}, plan, taut::Deadline::never(), stats).ok());
  EXPECT_EQ(stats.at("lacam_nodes"), 5);
  EXPECT_LE(plan.steps(), 4);
  EXPECT_FALSE(plan.reached_goals);
  expect_valid_plan(grid, query, plan, 8, false);
}

// A stalled 8-connected search starts again with 4-connected moves: the plan
// is then complete, legal and collision-free with orthogonal moves only.
TEST(Pibt8Search, FallsBackToFourConnectedMovesAfterItsBudget) {
  const taut::Grid grid = taut::read_movingai_map(map_path(kWarehouse.map));
  const taut::Query query = random_instance(grid, 50, 11);
  for (std::int64_t budget : {std::int64_t(0), std::int64_t(50)}) {
    Pibt8Options opt;
    opt.fallback_steps = budget;  // 50 agents: one PIBT call
    Pibt8Generator gen(opt);
    taut::DiscretePlan plan;
    taut::Stats stats;
    ASSERT_TRUE(gen.generate({grid, query}, plan, taut::Deadline::never(), stats).ok());
    if (budget == 0) {
      EXPECT_EQ(stats.at("fallback_connectivity"), 0);
      EXPECT_GT(expect_valid_plan(grid, query, plan, 8).diagonal, 0);
    } else {
      EXPECT_EQ(stats.at("fallback_connectivity"), 4);
      EXPECT_EQ(expect_valid_plan(grid, query, plan, 4).diagonal, 0);
    }
  }
}

TEST(Pibt8Limits, DefaultStepCapGrowsWithTheMapAndTheDistances) {
  const taut::Grid grid(30, 20);
  Pibt8Generator gen;
  EXPECT_EQ(gen.step_cap(grid, 0.0), 8 * 50);
  EXPECT_EQ(gen.step_cap(grid, 100.5), 8 * 50 + 4 * 101);
  Pibt8Options opt;
  opt.max_steps = 17;
  EXPECT_EQ(Pibt8Generator(opt).step_cap(grid, 100.5), 17);
}

TEST(Pibt8Limits, HorizonPlansExactlyThatManySteps) {
  const taut::Grid grid = taut::read_movingai_map(map_path(kWarehouse.map));
  // Far goals: five steps do not reach them.
  const taut::Query far = random_instance(grid, 40, 5);
  taut::Query q = far;
  q.horizon = 5;
  Pibt8Generator gen;
  taut::DiscretePlan plan;
  taut::Stats stats;
  ASSERT_TRUE(gen.generate({grid, q}, plan, taut::Deadline::never(), stats).ok());
  EXPECT_EQ(plan.steps(), 5);
  EXPECT_FALSE(plan.reached_goals);
  expect_valid_plan(grid, q, plan, 8, false);

  // Goals one step away: still five steps, and every agent ends at its goal.
  const taut::Grid open = grid_from_rows({"..........", "..........", ".........."});
  taut::Query near = query_of(open, {{{1, 1}, {2, 1}}, {{6, 0}, {6, 1}}}, 0.35);
  near.horizon = 5;
  ASSERT_TRUE(gen.generate({open, near}, plan, taut::Deadline::never(), stats).ok());
  EXPECT_EQ(plan.steps(), 5);
  EXPECT_TRUE(plan.reached_goals);
  expect_valid_plan(open, near, plan, 8);
}

TEST(Pibt8Limits, ExpiredDeadlineIsATimeout) {
  const taut::Grid grid = taut::read_movingai_map(map_path(kRandom.map));
  const taut::Query query = random_instance(grid, 30, 2);
  Pibt8Generator gen;
  taut::DiscretePlan plan;
  taut::Stats stats;
  taut::Status st = gen.generate({grid, query}, plan, taut::Deadline::in_seconds(-1.0), stats);
  EXPECT_EQ(st.code, taut::Code::Timeout) << st.describe();
  ASSERT_FALSE(plan.configs.empty());
  EXPECT_EQ(plan.configs.front(), query.starts);
  EXPECT_FALSE(plan.reached_goals);

  // With the tables cached the deadline is noticed in the stepping loop.
  ASSERT_TRUE(gen.generate({grid, query}, plan, taut::Deadline::never(), stats).ok());
  st = gen.generate({grid, query}, plan, taut::Deadline::in_seconds(-1.0), stats);
  EXPECT_EQ(st.code, taut::Code::Timeout);
  EXPECT_EQ(plan.steps(), 0);

  std::atomic<bool> cancel{true};
  st = gen.generate({grid, query}, plan,
                    taut::Deadline(taut::Deadline::Clock::time_point::max(), &cancel), stats);
  EXPECT_EQ(st.code, taut::Code::Cancelled);
}

TEST(Pibt8Errors, UnreachableGoalNamesTheAgent) {
  // Two rooms; the right one is reachable from the left only by cutting the
  // corner at (2, 1)/(3, 2), which is not a legal move.
  const taut::Grid grid = grid_from_rows({"...@...", "...@...", "..@....", "..@...."});
  taut::Query q = query_of(grid, {{{0, 0}, {1, 3}}, {{0, 1}, {6, 0}}}, 0.35);
  q.agents[1].id = 42;
  Pibt8Generator gen;
  taut::DiscretePlan plan;
  taut::Stats stats;
  const taut::Status st = gen.generate({grid, q}, plan, taut::Deadline::never(), stats);
  EXPECT_EQ(st.code, taut::Code::NoSolution);
  EXPECT_NE(st.message.find("agent 42"), std::string::npos) << st.message;
  EXPECT_NE(st.message.find("(6, 0)"), std::string::npos) << st.message;
}

TEST(Pibt8Errors, BadQueryIsAnInputError) {
  const taut::Grid grid = grid_from_rows({".....", "....."});
  const taut::Query q = query_of(grid, {{{0, 0}, {4, 1}}, {{0, 0}, {3, 1}}}, 0.35);
  Pibt8Generator gen;
  taut::DiscretePlan plan;
  taut::Stats stats;
  EXPECT_EQ(gen.generate({grid, q}, plan, taut::Deadline::never(), stats).code,
            taut::Code::InputError);
}

TEST(Pibt8Errors, EmptyQueryIsSolvedAtOnce) {
  const taut::Grid grid = grid_from_rows({".....", "....."});
  Pibt8Generator gen;
  taut::DiscretePlan plan;
  taut::Stats stats;
  ASSERT_TRUE(gen.generate({grid, taut::Query{}}, plan, taut::Deadline::never(), stats).ok());
  EXPECT_EQ(plan.configs.size(), 1u);
  EXPECT_TRUE(plan.reached_goals);
}

void expect_config_error(const std::string& toml, const std::string& key) {
  Pibt8Generator gen;
  try {
    gen.configure(taut::Params::from_toml(toml));
    ADD_FAILURE() << toml << " was accepted";
  } catch (const taut::Error& e) {
    EXPECT_EQ(e.code(), taut::Code::ConfigError) << e.what();
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}

TEST(Pibt8Params, BadValuesAreConfigErrorsNamingTheKey) {
  expect_config_error("connectivity = 6", "connectivity");
  expect_config_error("max_steps = -1", "max_steps");
  expect_config_error("table_cache_mb = -2.0", "table_cache_mb");
  expect_config_error("seed = \"x\"", "seed");
  expect_config_error("search = \"bfs\"", "search");
  expect_config_error("max_nodes = -1", "max_nodes");
  expect_config_error("search_mb = 0", "search_mb");
  expect_config_error("clearing = 1", "clearing");
  expect_config_error("fallback_steps = -1", "fallback_steps");
  // The soft lane cost's bands (the hard lanes are the problem's).
  expect_config_error("guidance_lane_rows = 0", "guidance_lane_rows");
  expect_config_error("guidance_lane_columns = -3", "guidance_lane_columns");
}

TEST(Pibt8Params, MemoryBudgetsAreFiniteAndThreadsAreNotNarrowed) {
  for (const std::string v : {"inf", "-inf", "nan", "1e300"}) {
    expect_config_error("table_cache_mb = " + v, "table_cache_mb: must be a number of MB in [0, ");
    expect_config_error("search_mb = " + v, "search_mb: must be a number of MB in [0, ");
  }
  // 2^32 + 1 would be one thread as a 32-bit int.
  expect_config_error("table_threads = 4294967297", "table_threads: must be in [0, 4096]");
}

TEST(Pibt8Params, GuidanceLaneBandsAreReadAndHardLanesAreNot) {
  Pibt8Generator gen;
  const taut::Params p = taut::Params::from_toml(
      "guidance_lane_rows = 2\nguidance_lane_columns = 4\none_way_corridors = true\nlane_rows = 0");
  ASSERT_TRUE(gen.configure(p).ok());
  EXPECT_EQ(gen.options().guide.lane_rows, 2);
  EXPECT_EQ(gen.options().guide.lane_columns, 4);
  // The pipeline refuses what is left unread, naming [pipeline].
  const auto unread = p.unread_keys();
  EXPECT_NE(std::find(unread.begin(), unread.end(), "one_way_corridors"), unread.end());
  EXPECT_NE(std::find(unread.begin(), unread.end(), "lane_rows"), unread.end());
}

TEST(Pibt8Params, GoodValuesAreRead) {
  Pibt8Generator gen;
  const taut::Params p = taut::Params::from_toml(
      "connectivity = 4\nmax_steps = 99\nseed = -5\ntable_cache_mb = 8\nsearch = \"none\"\n"
      "max_nodes = 7\nsearch_mb = 64\nclearing = false\nfallback_steps = 12");
  ASSERT_TRUE(gen.configure(p).ok());
  EXPECT_EQ(gen.options().connectivity, 4);
  EXPECT_EQ(gen.options().search, taut::pibt8::Search::None);
  EXPECT_EQ(gen.options().max_nodes, 7);
  EXPECT_EQ(gen.options().search_mb, 64.0);
  EXPECT_FALSE(gen.options().clearing);
  EXPECT_EQ(gen.options().fallback_steps, 12);
  EXPECT_EQ(gen.options().max_steps, 99);
  EXPECT_EQ(gen.options().seed, -5);
  EXPECT_EQ(gen.options().table_cache_mb, 8.0);
  EXPECT_TRUE(p.unread_keys().empty());
}

}  // namespace
