// GridMoves' masks against the grid's own move rule (taut::move_allowed), on
// non-square maps with random obstacles and obstacles on every border.
#include "grid_moves.hpp"

#include <gtest/gtest.h>

#include <random>

namespace {

using taut::pibt8::GridMoves;

taut::Grid random_grid(int width, int height, double density, unsigned seed) {
  taut::Grid g(width, height);
  std::mt19937 rng(seed);
  std::bernoulli_distribution blocked(density);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) g.set_blocked(x, y, blocked(rng));
  return g;
}

void expect_masks_match(const taut::Grid& g, int connectivity) {
  const GridMoves moves(g, connectivity);
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const taut::CellId c = g.id(x, y);
      if (g.blocked(x, y)) {
        ASSERT_EQ(moves.mask(c), 0) << "(" << x << ", " << y << ")";
        continue;
      }
      std::uint16_t want = 1, around = 0;
      for (int m = 1; m < 9; ++m) {
        const auto [dx, dy] = taut::kMoves[m];
        if (g.blocked(x + dx, y + dy)) around |= std::uint16_t(1u << m);
        if ((connectivity == 8 || m < 5) && taut::move_allowed(g, x, y, dx, dy)) {
          want |= std::uint16_t(1u << m);
          ASSERT_EQ(moves.target(c, m), g.id(x + dx, y + dy));
        }
      }
      ASSERT_EQ(moves.mask(c), want) << "(" << x << ", " << y << ") " << connectivity;
      ASSERT_EQ(moves.blocked_around(c), around) << "(" << x << ", " << y << ")";
    }
  }
}

TEST(Pibt8GridMoves, MasksEqualTheGridsMoveRuleOnNonSquareMaps) {
  for (unsigned seed = 0; seed < 4; ++seed) {
    const taut::Grid wide = random_grid(37, 11, 0.3, seed);
    const taut::Grid tall = random_grid(5, 23, 0.45, seed + 10);
    for (int connectivity : {4, 8}) {
      expect_masks_match(wide, connectivity);
      expect_masks_match(tall, connectivity);
    }
  }
}

TEST(Pibt8GridMoves, SlotsAreDistinctAndTiled) {
  const taut::Grid g = random_grid(19, 13, 0.0, 1);
  const GridMoves moves(g, 8);
  EXPECT_EQ(moves.tiles(), 3u * 2u);
  std::vector<bool> seen(moves.tiles() * 64, false);
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) {
      const std::uint32_t s = moves.slot(g.id(x, y));
      ASSERT_LT(s, seen.size());
      ASSERT_FALSE(seen[s]);
      seen[s] = true;
      EXPECT_EQ(s >> 6, std::uint32_t((y / 8) * 3 + x / 8));
    }
}

}  // namespace
