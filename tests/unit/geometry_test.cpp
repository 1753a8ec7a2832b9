// Disk-disk and disk-obstacle geometry against hand-computed values and
// brute-force references, on non-square grids.
#include "taut/core/geometry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "common/random_trajectories.hpp"

namespace taut {
namespace {

// ---------------------------------------------------------- piece_contact

TEST(PieceContact, HeadOnPassHandComputed) {
  // w(tau) = (-2 + 4 tau, 0.5): minimum 0.5 at tau = 0.5; |w| = 1 when
  // (4 tau - 2)^2 = 0.75.
  const PieceContact pc = piece_contact({{-2.0, 0.5}, {4.0, 0.0}, 1.0}, 1.0);
  EXPECT_NEAR(pc.min_distance, 0.5, 1e-12);
  EXPECT_NEAR(pc.tau_min, 0.5, 1e-12);
  ASSERT_TRUE(pc.first_contact.has_value());
  EXPECT_NEAR(*pc.first_contact, (2.0 - std::sqrt(0.75)) / 4.0, 1e-12);
  // Same motion, contact distance below the minimum: no contact.
  EXPECT_FALSE(piece_contact({{-2.0, 0.5}, {4.0, 0.0}, 1.0}, 0.5).first_contact.has_value());
  EXPECT_FALSE(piece_contact({{-2.0, 0.5}, {4.0, 0.0}, 1.0}, 0.4).first_contact.has_value());
}

TEST(PieceContact, OverlappingAtTheStart) {
  const PieceContact pc = piece_contact({{0.3, 0.0}, {1.0, 0.0}, 2.0}, 0.7);
  ASSERT_TRUE(pc.first_contact.has_value());
  EXPECT_EQ(*pc.first_contact, 0.0);
  EXPECT_NEAR(pc.min_distance, 0.3, 1e-12);  // moving apart: minimum at tau = 0
  EXPECT_EQ(pc.tau_min, 0.0);
}

TEST(PieceContact, MinimumClampedToTheEnd) {
  // Approaching, but the piece ends first: minimum at tau = T.
  const PieceContact pc = piece_contact({{-3.0, 0.2}, {1.0, 0.0}, 1.0}, 1.0);
  EXPECT_NEAR(pc.tau_min, 1.0, 1e-12);
  EXPECT_NEAR(pc.min_distance, std::sqrt(4.04), 1e-12);
  EXPECT_FALSE(pc.first_contact.has_value());
  // Longer piece: contact at tau = 3 - sqrt(1 - 0.04).
  const PieceContact longer = piece_contact({{-3.0, 0.2}, {1.0, 0.0}, 5.0}, 1.0);
  ASSERT_TRUE(longer.first_contact.has_value());
  EXPECT_NEAR(*longer.first_contact, 3.0 - std::sqrt(0.96), 1e-12);
  EXPECT_NEAR(longer.tau_min, 3.0, 1e-12);
  EXPECT_NEAR(longer.min_distance, 0.2, 1e-12);
}

TEST(PieceContact, ZeroRelativeVelocity) {
  const PieceContact in = piece_contact({{0.3, 0.4}, {0.0, 0.0}, 3.0}, 0.6);
  EXPECT_NEAR(in.min_distance, 0.5, 1e-12);
  ASSERT_TRUE(in.first_contact.has_value());
  EXPECT_EQ(*in.first_contact, 0.0);
  EXPECT_FALSE(piece_contact({{0.3, 0.4}, {0.0, 0.0}, 3.0}, 0.5).first_contact.has_value());
}

TEST(PieceContact, NonPositiveContactDistanceNeverTouches) {
  EXPECT_FALSE(piece_contact({{0.0, 0.0}, {0.0, 0.0}, 1.0}, 0.0).first_contact.has_value());
  EXPECT_FALSE(piece_contact({{1e-7, 0.0}, {-1.0, 0.0}, 1.0}, -1e-6).first_contact.has_value());
  EXPECT_FALSE(unsafe_interval({{1e-7, 0.0}, {0.0, 0.0}, 1.0}, -1e-6).has_value());
  EXPECT_FALSE(unsafe_interval({{1e-7, 0.0}, {-1.0, 0.0}, 1.0}, -1e-6).has_value());
}

TEST(PieceContact, MatchesDenseSampling) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0), dur(0.1, 3.0), rad(0.1, 1.0);
  for (int k = 0; k < 300; ++k) {
    const RelativeMotion m{{u(rng), u(rng)}, {u(rng), u(rng)}, dur(rng)};
    const double R = rad(rng);
    const PieceContact pc = piece_contact(m, R);
    double best = INFINITY, first = INFINITY;
    const int n = 20000;
    for (int s = 0; s <= n; ++s) {
      const double tau = m.duration * s / n;
      const double d = (m.w0 + tau * m.v).norm();
      best = std::min(best, d);
      if (d < R && tau < first) first = tau;
    }
    const double step = m.duration / n * m.v.norm();
    EXPECT_LE(pc.min_distance, best + 1e-12);
    EXPECT_GE(pc.min_distance, best - step);
    EXPECT_NEAR((m.w0 + pc.tau_min * m.v).norm(), pc.min_distance, 1e-12);
    if (std::isfinite(first)) {
      ASSERT_TRUE(pc.first_contact.has_value()) << k;
      EXPECT_LE(*pc.first_contact, first + 1e-12);
      EXPECT_GE(*pc.first_contact, first - m.duration / n - 1e-12);
    }
    if (pc.first_contact && pc.min_distance < R - step) EXPECT_TRUE(std::isfinite(first)) << k;
  }
}

// -------------------------------------------------------- unsafe_interval

TEST(UnsafeInterval, HandComputed) {
  const double lo = (2.0 - std::sqrt(0.75)) / 4.0, hi = (2.0 + std::sqrt(0.75)) / 4.0;
  const auto full = unsafe_interval({{-2.0, 0.5}, {4.0, 0.0}, 1.0}, 1.0);
  ASSERT_TRUE(full.has_value());
  EXPECT_NEAR(full->lo, lo, 1e-12);
  EXPECT_NEAR(full->hi, hi, 1e-12);
  // Cut at the end of a shorter piece.
  const auto cut = unsafe_interval({{-2.0, 0.5}, {4.0, 0.0}, 0.5}, 1.0);
  ASSERT_TRUE(cut.has_value());
  EXPECT_NEAR(cut->lo, lo, 1e-12);
  EXPECT_NEAR(cut->hi, 0.5, 1e-12);
  // Starting inside: from 0 until |0.2 + tau| = 1.
  const auto inside = unsafe_interval({{0.2, 0.0}, {1.0, 0.0}, 2.0}, 1.0);
  ASSERT_TRUE(inside.has_value());
  EXPECT_NEAR(inside->lo, 0.0, 1e-12);
  EXPECT_NEAR(inside->hi, 0.8, 1e-12);
  // The pass happens after the piece ends.
  EXPECT_FALSE(unsafe_interval({{-2.0, 0.5}, {4.0, 0.0}, 0.2}, 1.0).has_value());
  // Tangent: distance reaches R only at one instant (open disks).
  EXPECT_FALSE(unsafe_interval({{-2.0, 1.0}, {4.0, 0.0}, 1.0}, 1.0).has_value());
  // Static.
  const auto still = unsafe_interval({{0.3, 0.0}, {0.0, 0.0}, 4.0}, 1.0);
  ASSERT_TRUE(still.has_value());
  EXPECT_NEAR(still->lo, 0.0, 1e-12);
  EXPECT_NEAR(still->hi, 4.0, 1e-12);
  EXPECT_FALSE(unsafe_interval({{3.0, 0.0}, {0.0, 0.0}, 4.0}, 1.0).has_value());
}

TEST(UnsafeInterval, AgreesWithPieceContact) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-2.0, 2.0), dur(0.1, 3.0), rad(0.1, 1.0);
  int hits = 0;
  for (int k = 0; k < 2000; ++k) {
    const RelativeMotion m{{u(rng), u(rng)}, {u(rng), u(rng)}, dur(rng)};
    const double R = rad(rng);
    const auto iv = unsafe_interval(m, R);
    const PieceContact pc = piece_contact(m, R);
    ASSERT_EQ(iv.has_value(), pc.first_contact.has_value()) << k;
    if (!iv) continue;
    ++hits;
    EXPECT_NEAR(iv->lo, *pc.first_contact, 1e-9);
    EXPECT_LE(iv->lo, pc.tau_min + 1e-12);
    EXPECT_GE(iv->hi, pc.tau_min - 1e-12);
    // Inside the interval the distance is below R, at its open ends it is R
    // (or the interval meets the piece's ends).
    EXPECT_LT((m.w0 + 0.5 * (iv->lo + iv->hi) * m.v).norm(), R);
    if (iv->lo > 0) EXPECT_NEAR((m.w0 + iv->lo * m.v).norm(), R, 1e-9);
    if (iv->hi < m.duration) EXPECT_NEAR((m.w0 + iv->hi * m.v).norm(), R, 1e-9);
  }
  EXPECT_GT(hits, 200);
}

// -------------------------------------------------- segment_cell_distance

TEST(SegmentCellDistance, MeetsCornerSide) {
  // Cell (0,0) covers [-0.5, 0.5]^2.
  EXPECT_EQ(segment_cell_distance({-1, 0.2}, {1, 0.3}, 0, 0), 0.0);     // crosses
  EXPECT_EQ(segment_cell_distance({0.1, 0.1}, {0.2, 0.2}, 0, 0), 0.0);  // inside
  EXPECT_EQ(segment_cell_distance({0.5, 0.5}, {1.5, 1.5}, 0, 0), 0.0);  // touches a corner
  EXPECT_EQ(segment_cell_distance({0.5, -2}, {0.5, 2}, 0, 0), 0.0);     // runs along a side
  // Corner case: the line x + y = 1.5 passes the corner (0.5, 0.5) at 0.5 / sqrt(2).
  EXPECT_NEAR(segment_cell_distance({1.5, 0}, {0, 1.5}, 0, 0), 0.5 / std::sqrt(2.0), 1e-12);
  // Side case: parallel to the right side at 0.7.
  EXPECT_NEAR(segment_cell_distance({1.2, -2}, {1.2, 2}, 0, 0), 0.7, 1e-12);
  // Endpoint cases: to a side and to a corner.
  EXPECT_NEAR(segment_cell_distance({2, 0}, {3, 0}, 0, 0), 1.5, 1e-12);
  EXPECT_NEAR(segment_cell_distance({1.5, 1.5}, {3, 3}, 0, 0), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(segment_cell_distance({0.9, 0.9}, {0.9, 0.9}, 0, 0), 0.4 * std::sqrt(2.0), 1e-12);
  // Off the origin, x and y not interchangeable: cell (5,1) covers [4.5,5.5] x [0.5,1.5].
  EXPECT_NEAR(segment_cell_distance({3, 1}, {4, 1}, 5, 1), 0.5, 1e-12);
  EXPECT_NEAR(segment_cell_distance({3, 1}, {4, 1}, 1, 5), std::hypot(1.5, 3.5), 1e-12);
  EXPECT_NEAR(segment_cell_distance({5, 3}, {6, 3}, 5, 1), 1.5, 1e-12);
}

// Distance from the square of (cx, cy) to sampled points of the segment.
double sampled_cell_distance(const Vec2& a, const Vec2& b, int cx, int cy, int n) {
  double best = INFINITY;
  for (int s = 0; s <= n; ++s) {
    const Vec2 p = a + (b - a) * (double(s) / n);
    const double dx = std::max(std::abs(p.x() - cx) - 0.5, 0.0);
    const double dy = std::max(std::abs(p.y() - cy) - 0.5, 0.0);
    best = std::min(best, std::hypot(dx, dy));
  }
  return best;
}

TEST(SegmentCellDistance, MatchesSampling) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int k = 0; k < 2000; ++k) {
    const Vec2 a(u(rng), u(rng)), b(u(rng), u(rng));
    const int n = 4000;
    const double exact = segment_cell_distance(a, b, 1, 0);
    const double sampled = sampled_cell_distance(a, b, 1, 0, n);
    EXPECT_LE(exact, sampled + 1e-12);
    EXPECT_GE(exact, sampled - (b - a).norm() / n - 1e-12);
  }
}

// ------------------------------------------- segment_clear and clearance

// The reference: distance to every blocked cell and to the border.
double brute_distance(const Grid& g, const Vec2& a, const Vec2& b) {
  double best = INFINITY;
  for (const Vec2& p : {a, b})
    best = std::min(
        {best, p.x() + 0.5, g.width() - 0.5 - p.x(), p.y() + 0.5, g.height() - 0.5 - p.y()});
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x)
      if (g.blocked(x, y)) best = std::min(best, segment_cell_distance(a, b, x, y));
  return best;
}

Grid seven_by_four() {
  Grid g(7, 4);
  g.set_blocked(5, 1, true);
  g.set_blocked(2, 3, true);
  return g;
}

TEST(SegmentClear, RadiusOnNonSquareGrid) {
  const Grid g = seven_by_four();
  // 0.4 from (5,1), horizontally and vertically.
  for (const auto& [a, b] : {std::pair<Vec2, Vec2>{{3, 1.9}, {6, 1.9}}, {{4.1, 0}, {4.1, 3}}}) {
    EXPECT_TRUE(segment_clear(g, a, b, 0.35));
    EXPECT_FALSE(segment_clear(g, a, b, 0.45));
    EXPECT_NEAR(segment_clearance(g, a, b, 0.35), 0.05, 1e-12);
    EXPECT_NEAR(segment_clearance(g, a, b, 0.45), -0.05, 1e-12);
  }
  // Through the blocked cells, at their true (column, row).
  EXPECT_FALSE(segment_clear(g, {3, 1}, {6, 1}, 0.35));
  EXPECT_FALSE(segment_clear(g, {2, 1}, {2, 3}, 0.35));  // reaches (2,3)
  EXPECT_TRUE(segment_clear(g, {3, 2}, {3, 2}, 0.35));   // (3,2) is free
  EXPECT_TRUE(segment_clear(g, {1, 0}, {1, 3}, 0.45));   // column 1 is free
  // A diagonal ending in a blocked cell.
  EXPECT_FALSE(segment_clear(g, {4, 2}, {5, 1}, 0.35));
  // Diagonal cutting the corner of (5,1): (4,1) -> (5,2) passes (4.5, 1.5).
  EXPECT_FALSE(segment_clear(g, {4, 1}, {5, 2}, 0.1));
  // Border: row 0 is 0.5 from the top, a point at y = -0.1 only 0.4.
  EXPECT_TRUE(segment_clear(g, {0, 0}, {4, 0}, 0.45));
  EXPECT_TRUE(segment_clear(g, {0, -0.1}, {1, 0}, 0.35));
  EXPECT_FALSE(segment_clear(g, {0, -0.1}, {1, 0}, 0.45));
  EXPECT_NEAR(segment_clearance(g, {0, -0.1}, {1, 0}, 0.45), -0.05, 1e-12);
  // Bottom-right corner area: x = 6, y = 3 are the last column and row.
  EXPECT_TRUE(segment_clear(g, {6, 3}, {6, 2}, 0.45));
  EXPECT_FALSE(segment_clear(g, {6, 3}, {6.2, 3}, 0.35));
  EXPECT_FALSE(segment_clear(g, {-3, 1}, {-2, 1}, 0.35));  // outside entirely
}

TEST(SegmentClear, MatchesBruteForceOnRandomNonSquareGrid) {
  const Grid g = test_support::random_grid(13, 7, 0.25, 10);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ux(-0.7, 12.7), uy(-0.7, 6.7), len(0.0, 4.0), ang(0, 6.3);
  int clear = 0, blocked = 0;
  for (int k = 0; k < 4000; ++k) {
    const Vec2 a(ux(rng), uy(rng));
    const double l = len(rng), th = ang(rng);
    const Vec2 b = a + l * Vec2(std::cos(th), std::sin(th));
    for (const double r : {0.35, 0.45}) {
      const double d = brute_distance(g, a, b);
      const bool expect = d >= r - kContactTolerance;
      ASSERT_EQ(segment_clear(g, a, b, r), expect) << k << " r=" << r;
      (expect ? clear : blocked)++;
      const double c = segment_clearance(g, a, b, r);
      if (d <= r + 1.0)
        EXPECT_NEAR(c, d - r, 1e-12) << k;
      else
        EXPECT_GE(c, 1.0 - 1e-12) << k;
    }
  }
  EXPECT_GT(clear, 500);
  EXPECT_GT(blocked, 500);
}

}  // namespace
}  // namespace taut
