// The validator against an O(N^2) loop over check_pair() on random plans
// (grid walks, long pieces, staggered starts, free and fast motion on
// non-square maps), and check_pair() against dense time sampling.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <string>
#include <tuple>
#include <utility>

#include "common/random_trajectories.hpp"
#include "taut/core/validator.hpp"

namespace taut {
namespace {

using test_support::distance_at;

using PairKey = std::pair<int, int>;

std::map<PairKey, PairConflict> brute_force(const std::vector<Trajectory>& t,
                                            const std::vector<double>& r) {
  std::map<PairKey, PairConflict> out;
  for (std::size_t i = 0; i < t.size(); ++i)
    for (std::size_t j = i + 1; j < t.size(); ++j)
      if (auto c = check_pair(t[i], t[j], r[i], r[j])) out[{int(i), int(j)}] = *c;
  return out;
}

// Smallest distance - R over all pairs (check_pair with huge radii always
// reports, and its clearance is then the true minimum distance minus R).
double brute_min_clearance(const std::vector<Trajectory>& t, const std::vector<double>& r) {
  double best = INFINITY;
  for (std::size_t i = 0; i < t.size(); ++i)
    for (std::size_t j = i + 1; j < t.size(); ++j) {
      const double d = check_pair(t[i], t[j], 50, 50)->min_clearance + 100;
      best = std::min(best, d - r[i] - r[j]);
    }
  return best;
}

struct Scenario {
  std::string name;
  Grid grid;
  std::vector<Trajectory> trajectories;
  std::vector<double> radii;
};

std::vector<double> random_radii(std::size_t n, double lo, double hi, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<double> r(n);
  for (double& x : r) x = u(rng);
  return r;
}

std::vector<Scenario> scenarios() {
  using namespace test_support;
  std::vector<Scenario> s;
  const Grid g = random_grid(37, 19, 0.1, 1);
  auto walks = random_walks(g, 220, 40, 2);
  s.push_back({"grid_walks_r035", g, walks, std::vector<double>(walks.size(), 0.35)});
  s.push_back({"grid_walks_mixed_radii", g, walks, random_radii(walks.size(), 0.05, 0.49, 3)});
  s.push_back({"thinned_walks", g, thin_waypoints(walks, 0.15, 4),
               std::vector<double>(walks.size(), 0.45)});
  // Groups starting at different (fractional) times, of different lengths.
  std::vector<Trajectory> staggered;
  for (const auto& [start, steps, seed] : std::vector<std::tuple<double, int, int>>{
           {0.0, 30, 5}, {2.5, 8, 6}, {7.25, 20, 7}, {-3.5, 3, 8}}) {
    auto part = random_walks(g, 60, steps, seed, start);
    staggered.insert(staggered.end(), part.begin(), part.end());
  }
  s.push_back({"staggered_starts", g, staggered, std::vector<double>(staggered.size(), 0.35)});
  MotionOptions o;
  o.x_hi = 24, o.y_hi = 9, o.t_min = -2.3, o.t_max = 6.1;
  auto free_motion = random_motions(160, o, 9);
  s.push_back(
      {"free_motion", Grid(25, 10), free_motion, random_radii(free_motion.size(), 0.1, 0.49, 10)});
  // Fast agents (boxes spanning many hash buckets) among slow ones.
  MotionOptions fast = o;
  fast.max_gap = 0.4, fast.max_waypoints = 6;
  auto mix = random_motions(30, fast, 11);
  auto slow = random_walks(Grid(25, 10), 120, 12, 12, 0.5);
  mix.insert(mix.end(), slow.begin(), slow.end());
  s.push_back({"fast_and_slow", Grid(25, 10), mix, random_radii(mix.size(), 0.2, 0.45, 13)});
  return s;
}

TEST(ValidatorReference, MatchesBruteForceOverCheckPair) {
  for (const Scenario& sc : scenarios()) {
    SCOPED_TRACE(sc.name);
    ValidatorOptions o;
    o.check_obstacles = false;
    const ValidationReport rep = validate(sc.grid, sc.trajectories, sc.radii, o);
    const auto expected = brute_force(sc.trajectories, sc.radii);
    EXPECT_GT(expected.size(), 5u) << "scenario too easy to test anything";
    std::map<PairKey, PairConflict> got;
    for (const PairConflict& c : rep.conflicts) {
      EXPECT_LT(c.a, c.b);
      EXPECT_TRUE(got.emplace(PairKey{c.a, c.b}, c).second) << "pair reported twice";
    }
    ASSERT_EQ(got.size(), expected.size());
    for (const auto& [key, e] : expected) {
      const auto it = got.find(key);
      ASSERT_NE(it, got.end()) << "missed pair " << key.first << "," << key.second;
      EXPECT_NEAR(it->second.first_contact, e.first_contact, 1e-7)
          << key.first << "," << key.second;
      EXPECT_NEAR(it->second.min_clearance, e.min_clearance, 1e-9)
          << key.first << "," << key.second;
      EXPECT_LT(it->second.min_clearance, -kContactTolerance * 0.999);
    }
    for (std::size_t k = 1; k < rep.conflicts.size(); ++k)
      EXPECT_LE(rep.conflicts[k - 1].first_contact, rep.conflicts[k].first_contact);
    // Some pair overlaps, so the global minimum is a candidate pair's.
    EXPECT_NEAR(rep.min_pair_clearance, brute_min_clearance(sc.trajectories, sc.radii), 1e-9);
  }
}

TEST(ValidatorReference, MaxConflictsKeepsTheEarliest) {
  const Scenario sc = scenarios()[4];  // free motion: no ties in contact times
  const ValidationReport full = validate(sc.grid, sc.trajectories, sc.radii);
  ASSERT_GT(full.conflicts.size(), 10u);
  for (const std::size_t m : {1u, 4u, 10u}) {
    ValidatorOptions o;
    o.max_conflicts = m;
    const ValidationReport part = validate(sc.grid, sc.trajectories, sc.radii, o);
    ASSERT_EQ(part.conflicts.size(), m);
    for (std::size_t k = 0; k < m; ++k) {
      EXPECT_EQ(part.conflicts[k].a, full.conflicts[k].a);
      EXPECT_EQ(part.conflicts[k].b, full.conflicts[k].b);
      EXPECT_DOUBLE_EQ(part.conflicts[k].first_contact, full.conflicts[k].first_contact);
    }
  }
}

TEST(ValidatorReference, CheckPairMatchesDenseSampling) {
  test_support::MotionOptions o;
  o.x_hi = 3, o.y_hi = 2, o.max_waypoints = 5, o.max_gap = 1.5, o.t_max = 2.0;
  const auto t = test_support::random_motions(300, o, 21);
  const auto radii = random_radii(t.size(), 0.1, 0.49, 22);
  constexpr double dt = 1e-4;
  int conflicts = 0, safe = 0;
  for (std::size_t p = 0; p + 1 < t.size(); p += 2) {
    const Trajectory &a = t[p], &b = t[p + 1];
    const double R = radii[p] + radii[p + 1];
    const double lo = std::min(a.start_time(), b.start_time()) - 0.1;
    const double hi = std::max(a.end_time(), b.end_time()) + 0.1;
    double sampled_min = INFINITY, sampled_first = INFINITY;
    for (double s = lo; s <= hi; s += dt) {
      const double d = distance_at(a, b, s);
      sampled_min = std::min(sampled_min, d);
      if (d < R - kContactTolerance && s < sampled_first) sampled_first = s;
    }
    const double exact_min = check_pair(a, b, 50, 50)->min_clearance + 100;
    const double speed = a.max_speed() + b.max_speed();
    EXPECT_LE(exact_min, sampled_min + 1e-12) << p;
    EXPECT_LE(sampled_min, exact_min + speed * dt + 1e-12) << p;
    const auto c = check_pair(a, b, radii[p], radii[p + 1]);
    if (std::isfinite(sampled_first)) {
      ASSERT_TRUE(c.has_value()) << "sampling found a contact the exact test missed, pair " << p;
      EXPECT_LE(c->first_contact, std::max(sampled_first, lo + 0.1) + 1e-12) << p;
      // Before the first contact no sample is in contact; at it, the
      // distance is R (unless the agents overlap from the start).
      if (c->first_contact > lo + 0.1 + 1e-9)
        EXPECT_NEAR(distance_at(a, b, c->first_contact), R - kContactTolerance, 1e-9) << p;
    }
    if (c) {
      ++conflicts;
      EXPECT_NEAR(c->min_clearance, exact_min - R, 1e-12);
      EXPECT_NEAR(distance_at(a, b, c->min_time), exact_min, 1e-9) << p;
      EXPECT_LE(c->first_contact, c->min_time + 1e-12);
      if (c->min_clearance < -speed * dt) EXPECT_TRUE(std::isfinite(sampled_first)) << p;
    } else {
      ++safe;
      EXPECT_GE(exact_min, R - kContactTolerance - 1e-12) << p;
    }
  }
  // The sample must exercise both outcomes.
  EXPECT_GT(conflicts, 20);
  EXPECT_GT(safe, 20);
}

}  // namespace
}  // namespace taut
