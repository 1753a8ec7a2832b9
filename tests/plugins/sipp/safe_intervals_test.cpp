// Safe intervals of a resting disk and bad departures of a moving one, against
// hand-computed values and against a brute-force reference.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "contact.hpp"
#include "safe_intervals.hpp"

namespace taut::sipp {
namespace {

ObstaclePiece moving(double t0, double t1, Vec2 p0, Vec2 v, double r = 0.35, int agent = 1) {
  return {t0, t1, p0, v, r, agent};
}

TEST(SafeIntervals, ObstaclePassingThroughTheCell) {
  // Along y = 2 from x = 0 at t = 0 at unit speed; the cell is (5, 2).
  // |x - 5| < 0.7 for t in (4.3, 5.7).
  const auto s = safe_intervals({moving(0, 10, {0, 2}, {1, 0})}, {5, 2}, 0.35, 0.0, kForever);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s[0].lo, 0.0);
  EXPECT_NEAR(s[0].hi, 4.3, 1e-12);
  EXPECT_NEAR(s[1].lo, 5.7, 1e-12);
  EXPECT_EQ(s[1].hi, kForever);
}

TEST(SafeIntervals, ObstaclePassingAtAnOffset) {
  // Along y = 2.5: (t - 5)^2 + 0.25 < 0.49, so t in 5 -+ sqrt(0.24).
  const auto s = safe_intervals({moving(0, 10, {0, 2.5}, {1, 0})}, {5, 2}, 0.35, 1.0, 20.0);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s[0].lo, 1.0);
  EXPECT_NEAR(s[0].hi, 5 - std::sqrt(0.24), 1e-12);
  EXPECT_NEAR(s[1].lo, 5 + std::sqrt(0.24), 1e-12);
  EXPECT_DOUBLE_EQ(s[1].hi, 20.0);
}

TEST(SafeIntervals, RadiiAndMarginAddUp) {
  // r = 0.2 and 0.45, margin 0.05: R = 0.7 again.
  const auto s = safe_intervals({moving(0, 10, {0, 2}, {1, 0}, 0.45)}, {5, 2}, 0.2, 0.0, kForever, 0.05);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(s[0].hi, 4.3, 1e-12);
  EXPECT_NEAR(s[1].lo, 5.7, 1e-12);
}

TEST(SafeIntervals, RestingObstaclesAndOverlaps) {
  // One agent rests 0.6 away until t = 3, another passes during (4.3, 5.7),
  // a third during (5, 6.4): safe [3, 4.3] and [6.4, inf).
  const std::vector<ObstaclePiece> p{
      {-kForever, 3.0, {5.6, 2}, {0, 0}, 0.35, 1},
      moving(0, 10, {0, 2}, {1, 0}),
      moving(0, 10, {5 - 0.7 - 5, 2}, {1, 0}),  // x = t - 0.7: near 5 for t in (5, 6.4)
  };
  const auto s = safe_intervals(p, {5, 2}, 0.35, 0.0, kForever);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s[0].lo, 3.0);
  EXPECT_NEAR(s[0].hi, 4.3, 1e-12);
  EXPECT_NEAR(s[1].lo, 6.4, 1e-12);
  EXPECT_EQ(s[1].hi, kForever);
}

TEST(SafeIntervals, ObstacleForeverNearMeansNoSafeInterval) {
  const std::vector<ObstaclePiece> p{{2.0, kForever, {5.5, 2}, {0, 0}, 0.35, 1}};
  const auto s = safe_intervals(p, {5, 2}, 0.35, 0.0, kForever);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(s[0].lo, 0.0);
  EXPECT_DOUBLE_EQ(s[0].hi, 2.0);
}

TEST(BadDepartures, HeadOnMovingObstacle) {
  // Leave (0, 0) east at unit speed for 1; the obstacle comes west from (3, 0)
  // at unit speed. Offset 2 sigma + tau - 3 must reach (-0.7, 0.7):
  // tau in (0.3, 3.7).
  const auto b = bad_departures({0, 0}, {1, 0}, 1.0, 0.35, moving(0, 10, {3, 0}, {-1, 0}));
  ASSERT_TRUE(b);
  EXPECT_NEAR(b->lo, 0.3, 1e-12);
  EXPECT_NEAR(b->hi, 3.7, 1e-12);
}

TEST(BadDepartures, RestingObstacleBesideTheMove) {
  // Resting at (1, 0.5) during [2, 5]: contact for sigma in (1 - sqrt(0.24), 1],
  // so departures in (2 - 1, 5 - (1 - sqrt(0.24))).
  const auto b = bad_departures({0, 0}, {1, 0}, 1.0, 0.35, {2.0, 5.0, {1, 0.5}, {0, 0}, 0.35, 1});
  ASSERT_TRUE(b);
  EXPECT_NEAR(b->lo, 1.0, 1e-12);
  EXPECT_NEAR(b->hi, 5.0 - (1.0 - std::sqrt(0.24)), 1e-12);
}

TEST(BadDepartures, CrossingObstacle) {
  // Leave (0, 1) east for 1; the obstacle goes down column 1, at (1, t - 1).
  // Offset (sigma - 1, 2 - tau - sigma). For tau in [1, 3] the closest
  // approach is |tau - 1| / sqrt(2) (at sigma = (3 - tau) / 2); for tau < 1 it
  // is at arrival, 1 - tau. Contact below 0.7: tau in (0.3, 1 + 0.7 sqrt(2)).
  const auto b = bad_departures({0, 1}, {1, 0}, 1.0, 0.35, moving(0, 10, {1, -1}, {0, 1}));
  ASSERT_TRUE(b);
  EXPECT_NEAR(b->lo, 0.3, 1e-9);
  EXPECT_NEAR(b->hi, 1.0 + 0.7 * std::sqrt(2.0), 1e-9);
}

TEST(BadDepartures, FarObstacleGivesNothing) {
  EXPECT_FALSE(bad_departures({0, 0}, {1, 0}, 1.0, 0.35, moving(0, 10, {0, 5}, {1, 0})));
  EXPECT_FALSE(bad_departures({0, 0}, {1, 0}, 1.0, 0.35, {0, 10, {3, 0}, {0, 0}, 0.35, 1}));
}

// Reference: the closest approach over the motion for one departure time.
double closest(const Vec2& a, const Vec2& u, double d, double tau, const ObstaclePiece& o) {
  const double s = std::max(tau, o.t0), e = std::min(tau + d, o.t1);
  if (!(s <= e)) return kForever;
  const Vec2 mine = a + u * (s - tau);
  return piece_contact({mine - o.at(s), u - o.v, e - s}, 0.0).min_distance;
}

TEST(BadDepartures, MatchesBruteForceOnRandomMotions) {
  std::mt19937_64 rng(7);
  auto uni = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) / 9007199254740992.0;
  };
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const double d = trial % 2 ? 1.0 : std::sqrt(2.0);
    const Vec2 a(uni(-1, 1), uni(-1, 1));
    const Vec2 u = Vec2(uni(-1, 1), uni(-1, 1)).normalized() * (trial % 3 ? 1.0 : std::sqrt(2.0)) / d;
    const bool rest = trial % 5 == 0;
    const Vec2 v = rest ? Vec2(0, 0) : Vec2(uni(-1.4, 1.4), uni(-1.4, 1.4));
    const ObstaclePiece o{uni(0, 2), uni(2.2, 4), {uni(-2, 2), uni(-2, 2)}, v, uni(0.1, 0.49), 1};
    const double r = uni(0.1, 0.49);
    const double R = r + o.radius;
    const auto bad = bad_departures(a, u, d, r, o);
    for (double tau = -2.0; tau <= 5.0; tau += 0.01) {
      const double c = closest(a, u, d, tau, o);
      const bool in = bad && tau > bad->lo + 1e-7 && tau < bad->hi - 1e-7;
      const bool out = !bad || tau < bad->lo - 1e-7 || tau > bad->hi + 1e-7;
      if (in) {
        EXPECT_LT(c, R) << "trial " << trial << " tau " << tau;
        ++inside;
      } else if (out) {
        EXPECT_GE(c, R - 1e-9) << "trial " << trial << " tau " << tau;
        ++outside;
      }
    }
  }
  EXPECT_GT(inside, 1000);  // both sides were exercised
  EXPECT_GT(outside, 1000);
}

TEST(MergeIntervals, JoinsOverlappingAndTouching) {
  std::vector<Interval> v{{5, 6}, {1, 2}, {2, 3}, {2.5, 4}, {7, 8}};
  merge_intervals(v);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_DOUBLE_EQ(v[0].lo, 1);
  EXPECT_DOUBLE_EQ(v[0].hi, 4);
  EXPECT_DOUBLE_EQ(v[1].lo, 5);
  EXPECT_DOUBLE_EQ(v[2].hi, 8);
}

}  // namespace
}  // namespace taut::sipp
