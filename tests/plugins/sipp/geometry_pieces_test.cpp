// The exact pair test over time windows, the trajectory index and the moving
// obstacle view: checked against the framework's check_pair and against
// dense sampling used only as an oracle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "common/random_trajectories.hpp"
#include "contact.hpp"
#include "moving_obstacles.hpp"
#include "safe_intervals.hpp"
#include "taut/core/validator.hpp"
#include "taut/core/trajectory_index.hpp"

namespace taut::sipp {
namespace {

using test_support::MotionOptions;
using test_support::random_motions;

TEST(FirstContact, AgreesWithTheFrameworkPairTest) {
  MotionOptions o;
  o.x_hi = 6.0;
  o.y_hi = 3.0;  // crowded, so many pairs touch
  const auto tr = random_motions(40, o, 11);
  int hits = 0;
  for (std::size_t i = 0; i < tr.size(); ++i)
    for (std::size_t j = i + 1; j < tr.size(); ++j) {
      const auto ref = check_pair(tr[i], tr[j], 0.35, 0.3);
      const auto mine = first_contact(tr[i], tr[j], 0.65);
      ASSERT_EQ(ref.has_value(), mine.has_value()) << i << "," << j;
      if (ref) {
        EXPECT_NEAR(ref->first_contact, *mine, 1e-9) << i << "," << j;
        ++hits;
      }
    }
  EXPECT_GT(hits, 20);
}

TEST(FirstContact, RespectsTheWindow) {
  // Head-on along y = 0, closest at t = 5; each rests before 0 and after 10.
  const Trajectory a{{{0, 0, 0}, {10, 10, 0}}};
  const Trajectory b{{{0, 10, 0}, {10, 0, 0}}};
  const auto all = first_contact(a, b, 0.7);
  ASSERT_TRUE(all);
  EXPECT_NEAR(*all, 5.0 - 0.35 + kContactTolerance / 2, 1e-6);
  EXPECT_FALSE(first_contact(a, b, 0.7, 0.0, 4.5));
  EXPECT_FALSE(first_contact(a, b, 0.7, 5.5, kForever));
  const auto late = first_contact(a, b, 0.7, 5.0, 6.0);
  ASSERT_TRUE(late);
  EXPECT_DOUBLE_EQ(*late, 5.0);
  EXPECT_NEAR(min_distance(a, b), 0.0, 1e-12);
  EXPECT_NEAR(min_distance(a, b, 0.0, 4.0), 2.0, 1e-12);
  // Resting after the end: a parks at (10, 0), c arrives next to it later.
  const Trajectory c{{{20, 10.5, 5}, {30, 10.5, 0}}};
  const auto parked = first_contact(a, c, 0.7);
  ASSERT_TRUE(parked);
  EXPECT_GT(*parked, 29.0);
}

// Agents whose position comes within `margin` of the box during [from, to],
// by sampling every 0.01 time units (an oracle for the superset property).
std::set<int> near_by_sampling(const std::vector<Trajectory>& tr, Vec2 lo, Vec2 hi, double margin,
                               double from, double to) {
  std::set<int> out;
  for (int i = 0; i < static_cast<int>(tr.size()); ++i)
    for (double t = from; t <= to; t += 0.01) {
      const Vec2 p = tr[i].at(t);
      const Vec2 q = p.cwiseMax(lo).cwiseMin(hi);
      if ((p - q).norm() <= margin) {
        out.insert(i);
        break;
      }
    }
  return out;
}

TEST(TrajectoryIndex, FindsEveryAgentNearABoxOnANonSquareMap) {
  const Grid g(13, 6);
  MotionOptions o;
  o.x_hi = 12.0;
  o.y_hi = 5.0;
  o.t_max = 4.0;
  const auto tr = random_motions(60, o, 5);
  TrajectoryIndex index(g, tr, 0.0, 3);
  std::vector<IndexHit> hits;
  int found = 0;
  for (int q = 0; q < 60; ++q) {
    const Vec2 lo(q % 12, (q * 7) % 5), hi = lo + Vec2(1.0, 0.5);
    const double from = (q % 9) * 1.3, to = from + 1.0 + q % 4;
    index.query(lo, hi, 0.7, from, to, hits);
    std::set<int> got;
    for (const IndexHit& h : hits) got.insert(h.agent);
    for (int i : near_by_sampling(tr, lo, hi, 0.7, from, to)) {
      EXPECT_TRUE(got.count(i)) << "query " << q << " misses agent " << i;
      ++found;
    }
  }
  EXPECT_GT(found, 50);
}

TEST(TrajectoryIndex, SeesChangedTrajectoriesAfterInsert) {
  const Grid g(20, 7);
  std::vector<Trajectory> tr{Trajectory{{{0, 1, 1}, {5, 2, 1}}}, Trajectory{{{0, 18, 5}, {5, 18, 5}}}};
  TrajectoryIndex index(g, tr, 0.0);
  std::vector<IndexHit> hits;
  index.query({10, 3}, {10, 3}, 0.7, 0.0, 10.0, hits);
  EXPECT_TRUE(hits.empty());
  tr[1].waypoints = {{0, 18, 5}, {2, 10, 3}, {5, 18, 5}};  // now passes (10, 3) at t = 2
  index.insert(1, 0.0, 5.0);
  index.query({10, 3}, {10, 3}, 0.7, 0.0, 10.0, hits);
  ASSERT_FALSE(hits.empty());
  EXPECT_EQ(hits.front().agent, 1);
}

TEST(TrajectoryIndex, QueryAgentsAreTheAgentsOfQuery) {
  // Crowded (more agents per list than one chunk holds), on a non-square map,
  // before and after trajectories change (duplicates and stale entries).
  const Grid g(13, 6);
  MotionOptions o;
  o.x_hi = 12.0;
  o.y_hi = 5.0;
  o.t_max = 6.0;
  auto tr = random_motions(80, o, 11);
  TrajectoryIndex index(g, tr, 0.0, 3, 2.0);
  std::vector<char> seen(tr.size(), 0);
  std::vector<IndexHit> hits;
  std::vector<int> agents;
  int compared = 0;
  for (int round = 0; round < 2; ++round) {
    for (int q = 0; q < 80; ++q) {
      const Vec2 lo(q % 12, (q * 7) % 5), hi = lo + Vec2(0.5 * (q % 3), 0.5);
      const double from = (q % 9) * 0.7, to = q % 5 == 0 ? INFINITY : from + 0.5 + q % 4;
      index.query(lo, hi, 0.7, from, to, hits);
      index.query_agents(index.buckets(lo, hi, 0.7), from, to, agents, seen);
      std::vector<int> want;
      for (const IndexHit& h : hits)
        if (want.empty() || want.back() != h.agent) want.push_back(h.agent);
      EXPECT_EQ(agents, want) << "round " << round << " query " << q;
      compared += static_cast<int>(want.size());
    }
    EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](char c) { return c == 0; }));
    const auto moved = random_motions(80, o, 12);
    for (int i = 0; i < 80; i += 2) {
      tr[i] = moved[i];
      index.insert(i, -INFINITY, INFINITY);
    }
  }
  EXPECT_GT(compared, 500);
}

TEST(MovingObstacles, CollectedPiecesReproduceTheTrajectories) {
  const Grid g(16, 9);
  MotionOptions o;
  o.x_hi = 15.0;
  o.y_hi = 8.0;
  const auto tr = random_motions(30, o, 9);
  const std::vector<double> radii(tr.size(), 0.3);
  TrajectoryIndex index(g, tr, 0.0);
  MovingObstacles obs(index, tr, radii);
  std::vector<ObstaclePiece> pieces;
  const Vec2 p(7, 4);
  obs.collect(0, p, p, 0.8, 1.0, 12.0, pieces);
  // Every collected piece lies on its agent's trajectory and inside the window.
  for (const ObstaclePiece& c : pieces) {
    EXPECT_NE(c.agent, 0);
    EXPECT_GE(c.t0 == -kForever ? 1.0 : c.t0, 1.0 - 1e-12);
    EXPECT_LE(c.t1 == kForever ? 12.0 : c.t1, 12.0 + 1e-12);
    for (double s : {0.0, 0.5, 1.0}) {
      const double lo = std::max(c.t0, 1.0), hi = std::min(c.t1, 12.0);
      const double t = lo + s * (hi - lo);
      EXPECT_LT((c.at(t) - tr[c.agent].at(t)).norm(), 1e-9);
    }
  }
  // The safe intervals from the pieces match sampling the true distances.
  const auto safe = safe_intervals(pieces, p, 0.3, 1.0, 12.0);
  for (double t = 1.0; t <= 12.0; t += 0.01) {
    double nearest = kForever;
    for (int j = 1; j < static_cast<int>(tr.size()); ++j)
      nearest = std::min(nearest, (tr[j].at(t) - p).norm());
    const bool in_safe = std::any_of(safe.begin(), safe.end(), [&](const Interval& s) {
      return t >= s.lo + 1e-9 && t <= s.hi - 1e-9;
    });
    if (in_safe) EXPECT_GE(nearest, 0.6 - 1e-9) << "t " << t;
    if (nearest < 0.6 - 1e-6) EXPECT_FALSE(in_safe) << "t " << t;
  }
}

}  // namespace
}  // namespace taut::sipp
