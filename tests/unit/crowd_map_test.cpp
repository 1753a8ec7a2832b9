// CrowdMap: the share of occupied free cells in the square around each cell,
// checked against counting by hand on a non-square map with obstacles.
#include "taut/core/crowd_map.hpp"

#include <gtest/gtest.h>

#include <random>

namespace {

using taut::CellId;

float brute(const taut::Grid& g, const std::vector<CellId>& at, CellId c, int r) {
  int taken = 0, free = 0;
  for (int y = g.y_of(c) - r; y <= g.y_of(c) + r; ++y)
    for (int x = g.x_of(c) - r; x <= g.x_of(c) + r; ++x) {
      if (!g.in_bounds(x, y) || !g.free(x, y)) continue;
      ++free;
      taken += std::count(at.begin(), at.end(), g.id(x, y)) > 0;
    }
  return float(taken) / float(free);
}

TEST(CrowdMap, SharesMatchCountingOnANonSquareMapWithObstacles) {
  taut::Grid g(13, 7);
  std::mt19937 rng(3);
  for (int k = 0; k < 20; ++k) g.set_blocked(int(rng() % 13), int(rng() % 7), true);
  std::vector<CellId> at;
  for (CellId c = 0; c < CellId(g.size()); ++c)
    if (g.free(c) && rng() % 3 == 0) at.push_back(c);
  for (int r : {0, 1, 2, 5}) {
    taut::CrowdMap m;
    m.measure(g, at, r);
    for (CellId c = 0; c < CellId(g.size()); ++c) {
      if (!g.free(c)) {
        EXPECT_EQ(m.share(c), 0.0f);
        continue;
      }
      EXPECT_FLOAT_EQ(m.share(c), brute(g, at, c, r)) << "cell " << c << " radius " << r;
    }
  }
}

TEST(CrowdMap, APackedSquareIsOneAndAnEmptyMapZero) {
  taut::Grid g(9, 4);
  std::vector<CellId> at;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) at.push_back(g.id(x, y));
  taut::CrowdMap m;
  m.measure(g, at, 1);
  EXPECT_FLOAT_EQ(m.share(g.id(1, 1)), 1.0f);
  EXPECT_FLOAT_EQ(m.share(g.id(0, 0)), 1.0f);  // clipped at the border: 4 of 4
  EXPECT_FLOAT_EQ(m.share(g.id(3, 1)), 3.0f / 9.0f);
  EXPECT_FLOAT_EQ(m.share(g.id(8, 3)), 0.0f);
  m.measure(g, {}, 2);
  EXPECT_FLOAT_EQ(m.share(g.id(1, 1)), 0.0f);
}

}  // namespace
