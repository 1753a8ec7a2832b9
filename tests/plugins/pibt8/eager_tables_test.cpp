// eager_tables = true: every new table is completed as it is built, so a
// query with many goals holds 2 bytes per cell per table and no open
// searches; plans are the same as with lazy tables (the distances are exact
// either way).
#include <gtest/gtest.h>

#include "distance_cache.hpp"
#include "pibt8.hpp"
#include "pibt8_test_util.hpp"
#include "taut/io/instance.hpp"

namespace {

using namespace pibt8_test;

const taut::Grid& warehouse() {  // 321 x 123, one-wide aisles
  static const taut::Grid g = taut::read_movingai_map(map_path("warehouse-20-40-10-2-1.map"));
  return g;
}

// The cells of the 8 x 8 tiles covering the map, obstacles and the margin included.
std::size_t tiled_cells() {
  return std::size_t((warehouse().width() + 7) / 8) * ((warehouse().height() + 7) / 8) * 64;
}

TEST(Pibt8EagerTables, CompleteTablesAndTheSamePlanAsLazyOnes) {
  const taut::Query q = taut::random_query(warehouse(), 40, 0.35, 3, 8);
  taut::DiscretePlan plans[2];
  for (bool eager : {false, true}) {
    taut::pibt8::Pibt8Options opt;
    opt.search = taut::pibt8::Search::None;
    opt.eager_tables = eager;
    taut::pibt8::Pibt8Generator gen(opt);
    taut::Stats stats;
    ASSERT_TRUE(gen.generate({warehouse(), q}, plans[eager], taut::Deadline::never(), stats).ok());
    if (eager)  // every table complete and compacted: one value per cell of the map's 8 x 8 tiles
      EXPECT_EQ(gen.cache().bytes(), gen.cache().tables() * tiled_cells() * sizeof(std::uint16_t));
  }
  EXPECT_EQ(plans[0].configs, plans[1].configs);
  expect_valid_plan(warehouse(), q, plans[1], 8);
}

TEST(Pibt8EagerTables, TheBudgetCountsCompleteTablesPlusOneOpenSearchPerThread) {
  // 40 goals on 321 x 123 = 39,483 cells: eager on one thread, 40 complete
  // tables at 2 bytes per cell plus one open search (3.2 MB), refused in 3 MB;
  // lazy, only what the searches hold (far below 40 open searches at 5 bytes
  // per cell, 7.5 MB), so both fit in 4 MB.
  const taut::Query q = taut::random_query(warehouse(), 40, 0.35, 3, 8);
  taut::pibt8::Pibt8Options opt;
  opt.search = taut::pibt8::Search::None;
  opt.table_threads = 1;
  opt.eager_tables = true;
  opt.table_cache_mb = 3.0;
  taut::DiscretePlan plan;
  taut::Stats stats;
  taut::pibt8::Pibt8Generator cramped(opt);
  EXPECT_EQ(cramped.generate({warehouse(), q}, plan, taut::Deadline::never(), stats).code,
            taut::Code::OutOfMemory);
  opt.table_cache_mb = 4.0;
  for (bool eager : {true, false}) {
    opt.eager_tables = eager;
    taut::pibt8::Pibt8Generator gen(opt);
    ASSERT_TRUE(gen.generate({warehouse(), q}, plan, taut::Deadline::never(), stats).ok()) << eager;
    EXPECT_LE(gen.cache().bytes(), std::size_t(4.0 * 1048576));
    expect_valid_plan(warehouse(), q, plan, 8);
  }
}

}  // namespace
