// Disk inflation: exact cell counts for one obstacle, and agreement with a
// brute-force disk test on random non-square grids.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <random>

#include "inflation.hpp"
#include "taut/core/status.hpp"

namespace taut::octomap_slice {
namespace {

struct World {
  Grid grid;
  std::vector<CellState> states;
};

World single_obstacle(int w, int h, int x, int y) {
  World world{Grid(w, h), std::vector<CellState>(static_cast<std::size_t>(w) * h, CellState::Free)};
  world.states[world.grid.id(x, y)] = CellState::Occupied;
  world.grid.set_blocked(x, y, true);
  return world;
}

TEST(OctomapSliceInflation, DiskOfRadiusTwo) {
  // dx^2 + dy^2 <= 4: 4 at distance 1, 4 at sqrt 2, 4 at distance 2.
  World w = single_obstacle(9, 7, 4, 3);
  EXPECT_EQ(inflate_obstacles(w.grid, w.states, 2.0), 12u);
  EXPECT_EQ(w.grid.size() - w.grid.free_count(), 13u);
  EXPECT_TRUE(w.grid.blocked(6, 3));
  EXPECT_TRUE(w.grid.blocked(5, 4));
  EXPECT_FALSE(w.grid.blocked(6, 4));  // sqrt 5 > 2
}

TEST(OctomapSliceInflation, DiskOfRadiusTwoPointThree) {
  World w = single_obstacle(9, 7, 4, 3);  // adds the 8 cells at sqrt 5
  EXPECT_EQ(inflate_obstacles(w.grid, w.states, 2.3), 20u);
  EXPECT_TRUE(w.grid.blocked(6, 4));
  EXPECT_FALSE(w.grid.blocked(6, 5));  // sqrt 8
}

TEST(OctomapSliceInflation, ZeroRadiusChangesNothing) {
  World w = single_obstacle(5, 3, 1, 1);
  EXPECT_EQ(inflate_obstacles(w.grid, w.states, 0.0), 0u);
  EXPECT_EQ(w.grid.free_count(), 14u);
}

TEST(OctomapSliceInflation, InflatedUnknownCellsBecomeKnownAndBlocked) {
  World w = single_obstacle(5, 3, 0, 0);
  w.states[w.grid.id(1, 0)] = CellState::Unknown;
  w.grid.set_unknown(1, 0, true);
  w.states[w.grid.id(4, 2)] = CellState::Unknown;
  w.grid.set_unknown(4, 2, true);
  EXPECT_EQ(inflate_obstacles(w.grid, w.states, 1.0), 2u);
  EXPECT_TRUE(w.grid.blocked(1, 0));
  EXPECT_FALSE(w.grid.unknown(1, 0));
  EXPECT_TRUE(w.grid.unknown(4, 2));  // out of reach: stays unknown
}

TEST(OctomapSliceInflation, MatchesBruteForceOnRandomGrids) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const int w = 13 + trial % 7, h = 9 + trial % 5;
    World world{Grid(w, h), std::vector<CellState>(static_cast<std::size_t>(w) * h, CellState::Free)};
    std::bernoulli_distribution occupied(trial % 2 ? 0.3 : 0.08);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (occupied(rng)) {
          world.states[world.grid.id(x, y)] = CellState::Occupied;
          world.grid.set_blocked(x, y, true);
        }
    const double radius = 0.5 + 0.37 * trial;
    const std::size_t got = inflate_obstacles(world.grid, world.states, radius);
    std::size_t expected = 0;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        if (world.states[world.grid.id(x, y)] == CellState::Occupied) continue;
        bool near = false;
        for (int oy = 0; oy < h && !near; ++oy)
          for (int ox = 0; ox < w && !near; ++ox)
            near = world.states[world.grid.id(ox, oy)] == CellState::Occupied &&
                   (ox - x) * (ox - x) + (oy - y) * (oy - y) <= radius * radius;
        expected += near ? 1 : 0;
        EXPECT_EQ(world.grid.blocked(x, y), near) << "trial " << trial << " cell " << x << "," << y;
      }
    }
    EXPECT_EQ(got, expected) << "trial " << trial;
  }
}

TEST(OctomapSliceInflation, HonoursTheDeadlineAndTheCancelFlag) {
  World w = single_obstacle(300, 200, 10, 10);
  const Deadline past = Deadline::in_seconds(-1.0);
  try {
    inflate_obstacles(w.grid, w.states, 5.0, past);
    ADD_FAILURE() << "the deadline was ignored";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Code::Timeout);
  }
  std::atomic<bool> cancel{true};
  try {
    inflate_obstacles(w.grid, w.states, 5.0, Deadline::in_seconds(600, &cancel));
    ADD_FAILURE() << "the cancel flag was ignored";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Code::Cancelled);
  }
}

TEST(OctomapSliceInflation, ARadiusBeyondTheGridBlocksEveryCell) {
  for (double radius : {1e6, 1e300}) {
    World w = single_obstacle(37, 11, 36, 0);  // a corner: the far corner is sqrt(36^2 + 10^2) away
    EXPECT_EQ(inflate_obstacles(w.grid, w.states, radius), 37u * 11u - 1u);
    EXPECT_EQ(w.grid.free_count(), 0u);
  }
  World w = single_obstacle(37, 11, 36, 0);
  inflate_obstacles(w.grid, w.states, std::sqrt(36.0 * 36 + 10 * 10) - 1e-3);
  EXPECT_EQ(w.grid.free_count(), 1u);  // all but the far corner
  EXPECT_TRUE(w.grid.free(0, 10));
}

}  // namespace
}  // namespace taut::octomap_slice
