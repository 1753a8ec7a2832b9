// The any-angle lower bound: straight lines when visible, hand-computed
// detours on non-square maps, the map border and diagonal gaps, and a
// brute-force reference (every grid vertex, Dijkstra) on small random maps.
#include "taut/core/any_angle_bound.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "common/random_trajectories.hpp"
#include "taut/core/moves.hpp"
#include "taut/core/status.hpp"

namespace {

using taut::Grid;
constexpr double kInf = std::numeric_limits<double>::infinity();

Grid with_blocked(int w, int h, std::initializer_list<taut::Cell> cells) {
  Grid g(w, h);
  for (auto c : cells) g.set_blocked(c.x, c.y, true);
  return g;
}

double bound(const Grid& g, int sx, int sy, int gx, int gy) {
  return taut::any_angle_distance(g, g.id(sx, sy), g.id(gx, gy));
}

// ---- Brute-force reference --------------------------------------------------
// Points in doubled coordinates (plan x -> 2x + 1): centres odd, vertices even.
struct P {
  std::int64_t x, y;
};

// Visibility by a different method than the library's: split the segment at
// every crossing of a grid line (exact rational parameters), then classify
// the midpoint of every piece. A piece strictly inside a cell must not be in a
// blocked one; a piece lying on a grid line must not have blocked cells (or
// the outside of the map) on both sides.
bool reference_visible(const Grid& g, P a, P b) {
  const std::int64_t dx = b.x - a.x, dy = b.y - a.y;
  if (dx == 0 && dy == 0) return true;
  struct Frac {
    std::int64_t n, d;  // d > 0
  };
  std::vector<Frac> ts{{0, 1}, {1, 1}};
  auto add_crossings = [&](std::int64_t from, std::int64_t delta) {
    if (delta == 0) return;
    const std::int64_t lo = std::min(from, from + delta), hi = std::max(from, from + delta);
    for (std::int64_t line = lo + 1; line < hi; ++line)
      if (line % 2 == 0) {
        Frac f{line - from, delta};
        if (f.d < 0) f = {-f.n, -f.d};
        ts.push_back(f);
      }
  };
  add_crossings(a.x, dx);
  add_crossings(a.y, dy);
  std::sort(ts.begin(), ts.end(), [](Frac p, Frac q) { return p.n * q.d < q.n * p.d; });
  auto floor_div = [](std::int64_t n, std::int64_t d) {
    return n >= 0 ? n / d : -((-n + d - 1) / d);
  };
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    const Frac p = ts[i], q = ts[i + 1];
    if (p.n * q.d == q.n * p.d) continue;  // the same breakpoint twice
    // Midpoint parameter t = (p + q) / 2 = num / den.
    const std::int64_t num = p.n * q.d + q.n * p.d, den = 2 * p.d * q.d;
    const std::int64_t mx_num = a.x * den + num * dx, my_num = a.y * den + num * dy;
    const bool on_vline = dx == 0 && a.x % 2 == 0;
    const bool on_hline = dy == 0 && a.y % 2 == 0;
    const int kx = static_cast<int>(floor_div(mx_num, 2 * den));
    const int ky = static_cast<int>(floor_div(my_num, 2 * den));
    if (on_vline) {
      const int m = static_cast<int>(a.x / 2);
      if (g.blocked(m - 1, ky) && g.blocked(m, ky)) return false;
    } else if (on_hline) {
      const int n = static_cast<int>(a.y / 2);
      if (g.blocked(kx, n - 1) && g.blocked(kx, n)) return false;
    } else if (g.blocked(kx, ky)) {
      return false;
    }
  }
  return true;
}

// Dijkstra over start, goal and every grid vertex, all pairs tested.
double reference_distance(const Grid& g, taut::CellId s, taut::CellId t) {
  std::vector<P> nodes{{2 * g.x_of(s) + 1, 2 * g.y_of(s) + 1}, {2 * g.x_of(t) + 1, 2 * g.y_of(t) + 1}};
  for (int n = 0; n <= g.height(); ++n)
    for (int m = 0; m <= g.width(); ++m) nodes.push_back({2 * m, 2 * n});
  const std::size_t V = nodes.size();
  std::vector<double> d(V, kInf);
  std::vector<char> done(V, 0);
  d[0] = 0.0;
  for (;;) {
    std::size_t u = V;
    for (std::size_t i = 0; i < V; ++i)
      if (!done[i] && d[i] < kInf && (u == V || d[i] < d[u])) u = i;
    if (u == V) return kInf;
    if (u == 1) return d[1] / 2.0;
    done[u] = 1;
    for (std::size_t v = 0; v < V; ++v) {
      if (done[v]) continue;
      const double len = std::hypot(double(nodes[v].x - nodes[u].x), double(nodes[v].y - nodes[u].y));
      if (d[u] + len < d[v] && reference_visible(g, nodes[u], nodes[v])) d[v] = d[u] + len;
    }
  }
}

// Shortest 8-connected grid path (no corner cutting), octile costs.
double grid_distance(const Grid& g, taut::CellId s, taut::CellId t) {
  std::vector<double> d(g.size(), kInf);
  std::vector<char> done(g.size(), 0);
  d[s] = 0.0;
  for (;;) {
    taut::CellId u = -1;
    for (taut::CellId i = 0; i < static_cast<taut::CellId>(g.size()); ++i)
      if (!done[i] && d[i] < kInf && (u < 0 || d[i] < d[u])) u = i;
    if (u < 0) return kInf;
    if (u == t) return d[t];
    done[u] = 1;
    for (std::size_t k = 1; k < taut::kMoves.size(); ++k) {
      const auto [dx, dy] = taut::kMoves[k];
      if (!taut::move_allowed(g, g.x_of(u), g.y_of(u), dx, dy)) continue;
      const taut::CellId v = g.id(g.x_of(u) + dx, g.y_of(u) + dy);
      d[v] = std::min(d[v], d[u] + std::hypot(dx, dy));
    }
  }
}

// ---- Hand-computed cases ----------------------------------------------------

TEST(AnyAngleBound, StraightLineWhenNothingIsInTheWay) {
  const Grid open(9, 5);
  EXPECT_DOUBLE_EQ(bound(open, 0, 0, 8, 4), std::hypot(8.0, 4.0));
  EXPECT_DOUBLE_EQ(bound(open, 8, 0, 0, 3), std::hypot(8.0, 3.0));
  EXPECT_DOUBLE_EQ(bound(open, 3, 2, 3, 2), 0.0);
  // A pillar at (4, 2) does not block lines that pass it, even ones that
  // graze its corner or run along its edge.
  const Grid pillar = with_blocked(9, 5, {{4, 2}});
  EXPECT_DOUBLE_EQ(bound(pillar, 0, 0, 8, 1), std::hypot(8.0, 1.0));
  EXPECT_DOUBLE_EQ(bound(pillar, 3, 0, 6, 3), std::hypot(3.0, 3.0));  // touches the corner (4.5, 1.5)
  EXPECT_DOUBLE_EQ(bound(pillar, 0, 1, 8, 1), 8.0);                   // half a cell above it
  // Through the pillar's centre: not a straight line any more.
  EXPECT_GT(bound(pillar, 2, 0, 6, 4), std::hypot(4.0, 4.0) + 1e-3);
}

TEST(AnyAngleBound, DetoursAroundAWallOnANonSquareMap) {
  // 9 x 5, a wall in column 4 from the top border down to row 2.
  const Grid g = with_blocked(9, 5, {{4, 0}, {4, 1}, {4, 2}});
  // Around both bottom corners (3.5, 2.5) and (4.5, 2.5).
  EXPECT_NEAR(bound(g, 1, 1, 7, 1), 2.0 * std::hypot(2.5, 1.5) + 1.0, 1e-12);
  // One bend at (3.5, 2.5): the second leg passes below the wall.
  EXPECT_NEAR(bound(g, 1, 1, 7, 4), std::hypot(2.5, 1.5) + std::hypot(3.5, 1.5), 1e-12);
  // Symmetric in start and goal.
  EXPECT_NEAR(bound(g, 7, 4, 1, 1), bound(g, 1, 1, 7, 4), 1e-12);
}

TEST(AnyAngleBound, TheMapBorderIsAnObstacle) {
  // The wall leaves only row 4 open: the path must dip to the corners at
  // y = 3.5, and a full-height wall disconnects the map.
  const Grid g = with_blocked(9, 5, {{4, 0}, {4, 1}, {4, 2}, {4, 3}});
  EXPECT_NEAR(bound(g, 1, 1, 7, 1), 2.0 * std::hypot(2.5, 2.5) + 1.0, 1e-12);
  const Grid cut = with_blocked(9, 5, {{4, 0}, {4, 1}, {4, 2}, {4, 3}, {4, 4}});
  EXPECT_EQ(bound(cut, 1, 1, 7, 1), kInf);
  // A wall against the right border: no way round the right side.
  const Grid right = with_blocked(6, 4, {{3, 1}, {4, 1}, {5, 1}});
  EXPECT_NEAR(bound(right, 4, 0, 4, 3), std::hypot(1.5, 0.5) + 1.0 + std::hypot(1.5, 1.5), 1e-12);
}

TEST(AnyAngleBound, NoShortcutBetweenCellsSharingAnEdge) {
  // 4 x 3: (1, 1) and (2, 1) blocked. Their shared edge x = 1.5 is inside the
  // obstacle; the path goes round either end: sqrt(.5) + 1 + sqrt(2.5).
  const Grid g = with_blocked(4, 3, {{1, 1}, {2, 1}});
  EXPECT_NEAR(bound(g, 1, 0, 2, 2), std::sqrt(0.5) + 1.0 + std::sqrt(2.5), 1e-12);
}

TEST(AnyAngleBound, APointPassesBetweenDiagonallyTouchingCells) {
  // The grid cannot cut this corner, a point can: the bound stays below every
  // trajectory (for every radius), so it takes the gap.
  const Grid g = with_blocked(2, 2, {{1, 0}, {0, 1}});
  EXPECT_NEAR(bound(g, 0, 0, 1, 1), std::sqrt(2.0), 1e-12);
  EXPECT_EQ(grid_distance(g, g.id(0, 0), g.id(1, 1)), kInf);
}

TEST(AnyAngleBound, SumsOverAQueryAndRejectsBadCells) {
  const Grid g = with_blocked(9, 5, {{4, 0}, {4, 1}, {4, 2}});
  taut::Query q;
  q.agents = {{0, 0.35}, {1, 0.35}};
  q.starts = {g.id(1, 1), g.id(0, 4)};
  q.goals = {g.id(7, 1), g.id(8, 4)};
  taut::AnyAngleBound b(g);
  EXPECT_NEAR(b.sum(q), 2.0 * std::hypot(2.5, 1.5) + 1.0 + 8.0, 1e-12);
  EXPECT_NEAR(taut::any_angle_lower_bound(g, q), b.sum(q), 1e-12);
  EXPECT_EQ(b.corners(), 2u);
  try {
    b.distance(g.id(4, 1), g.id(0, 0));
    ADD_FAILURE() << "a blocked start was accepted";
  } catch (const taut::Error& e) {
    EXPECT_EQ(e.code(), taut::Code::InputError);
  }
  EXPECT_THROW(b.distance(g.id(0, 0), -3), taut::Error);
}

// ---- Against the brute-force reference ---------------------------------------

TEST(AnyAngleBound, MatchesBruteForceOnSmallRandomMaps) {
  int finite = 0, detours = 0;
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    const int w = 5 + static_cast<int>(seed % 7), h = 4 + static_cast<int>((seed * 5) % 6);
    const Grid g = taut::test_support::random_grid(w, h, 0.15 + 0.02 * (seed % 8), seed);
    std::vector<taut::CellId> free;
    for (taut::CellId c = 0; c < static_cast<taut::CellId>(g.size()); ++c)
      if (g.free(c)) free.push_back(c);
    if (free.size() < 2) continue;
    taut::AnyAngleBound b(g);  // one object: later queries use cached edges
    std::mt19937_64 rng(seed);
    for (int k = 0; k < 6; ++k) {
      const taut::CellId s = free[rng() % free.size()], t = free[rng() % free.size()];
      const double expect = reference_distance(g, s, t);
      const double got = b.distance(s, t);
      if (expect == kInf) {
        EXPECT_EQ(got, kInf) << "seed " << seed << " " << s << " -> " << t;
        continue;
      }
      ++finite;
      EXPECT_NEAR(got, expect, 1e-9) << "seed " << seed << " map " << w << "x" << h << " " << s << " -> "
                                     << t;
      const double straight = std::hypot(g.x_of(t) - g.x_of(s), g.y_of(t) - g.y_of(s));
      EXPECT_GE(got, straight - 1e-12);
      detours += got > straight + 1e-9;
      // Never above a grid path, which is one of the paths it minimises over.
      EXPECT_LE(got, grid_distance(g, s, t) + 1e-9);
    }
  }
  EXPECT_GT(finite, 60);
  EXPECT_GT(detours, 20);  // the maps are obstructed enough to test detours
}

}  // namespace
