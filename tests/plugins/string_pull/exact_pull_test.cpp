// The exact mode of string_pull on hand-built plans: the exact pair test of a
// stretch against a trajectory, the two constructed cases of the requirements (a
// waypoint the paper's rule freezes that the exact rule pulls safely, and a
// shortcut that would meet a neighbour only in its middle), the frozen
// ablation, determinism, budgets and configuration.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "common/random_trajectories.hpp"
#include "exact_puller.hpp"
#include "neighbour_check.hpp"
#include "smooth_helpers.hpp"
#include "stretch_timing.hpp"
#include "taut/core/validator.hpp"
#include "taut/plugin/params.hpp"

namespace {

using namespace string_pull_test;
using taut::Waypoint;
using taut::string_pull::stretch_clear;

StringPullOptions exact(bool debug_check = true) {
  StringPullOptions o;
  o.exact = true;
  o.exact_options.pull.debug_check = debug_check;
  return o;
}

// min over dense samples of |a(t) - b(t)| over a's span.
double sampled_min_distance(const Trajectory& a, const Trajectory& b) {
  double best = 1e9;
  const int n = 4000;
  for (int k = 0; k <= n; ++k) {
    const double t = a.start_time() + (a.end_time() - a.start_time()) * k / n;
    best = std::min(best, (a.at(t) - b.at(t)).norm());
  }
  return best;
}

TEST(ExactPull, StretchTestAgreesWithDenseSamplesOnRandomMotion) {
  taut::test_support::MotionOptions mo;
  mo.min_waypoints = 2;
  mo.x_hi = 4.0;
  mo.y_hi = 2.0;  // crowded: many pairs come close
  int contacts = 0, clear = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const auto m = taut::test_support::random_motions(6, mo, seed);
    for (std::size_t i = 0; i < m.size(); ++i)
      for (std::size_t j = 0; j < m.size(); ++j) {
        if (i == j || m[i].waypoints.size() < 2) continue;
        const double R = 0.7, d = sampled_min_distance(m[i], m[j]);
        const bool ok = stretch_clear(m[i].waypoints, m[j], R);
        if (d < R - 1e-3) {
          EXPECT_FALSE(ok) << "seed " << seed << " pair " << i << "," << j << " min " << d;
          ++contacts;
        } else if (d > R + 1e-3) {
          EXPECT_TRUE(ok) << "seed " << seed << " pair " << i << "," << j << " min " << d;
          ++clear;
        }
      }
  }
  EXPECT_GT(contacts, 50);
  EXPECT_GT(clear, 50);
}

TEST(ExactPull, TimingsKeepTheEndsAndTheSpeedLimit) {
  // A stair of grid moves with a wait in the middle.
  std::vector<Waypoint> w{{0, 0, 0}, {1, 1, 0}, {2, 1, 1}, {4, 1, 1}, {5, 2, 2}, {6, 3, 2}};
  for (auto timing : {taut::string_pull::Timing::Follow, taut::string_pull::Timing::Uniform,
                      taut::string_pull::Timing::Early, taut::string_pull::Timing::Late}) {
    const auto s = taut::string_pull::straight_stretch(w, 0, 5, timing, 1.0);
    ASSERT_GE(s.size(), 2u);
    EXPECT_EQ(s.front().t, 0.0);
    EXPECT_EQ(s.back().t, 6.0);
    EXPECT_EQ(s.back().pos(), w.back().pos());
    Trajectory t{s};
    EXPECT_LE(t.max_speed(), taut::string_pull::kTopSpeed + 1e-12);
    for (std::size_t k = 1; k < s.size(); ++k) {
      EXPECT_GT(s[k].t, s[k - 1].t);
      // Every point lies on the straight segment.
      const Vec2 d = w.back().pos() - w.front().pos();
      EXPECT_NEAR(d.x() * s[k].y - d.y() * s[k].x, 0.0, 1e-12);
    }
  }
  // Follow pauses where the old stretch paused.
  const auto f = taut::string_pull::straight_stretch(w, 0, 5, taut::string_pull::Timing::Follow);
  Trajectory tf{f};
  EXPECT_EQ(tf.at(2.0), tf.at(4.0));
}

// 10 x 9, no obstacles. Agent 0 walks right along row 1 and down column 6;
// agent 1 stands two cells right of agent 0's corner. The corner is critical
// under the paper's rule (and its cells lie beside agent 1's 3 x 3 region),
// but the straight shortcut keeps far from agent 1.
DiscretePlan crossing_plan(const Grid& g) {
  std::vector<Cell> a;
  for (int x = 1; x <= 6; ++x) a.push_back({x, 1});
  for (int y = 2; y <= 6; ++y) a.push_back({6, y});
  return make_plan(g, {a, {{8, 1}}});
}

TEST(ExactPull, PullsThroughAWaypointThePapersRuleFreezes) {
  const Grid g(10, 9);
  const DiscretePlan plan = crossing_plan(g);
  ASSERT_TRUE(interacting(g, plan, 5, 0));  // the corner (6, 1) is critical
  const Smoothed paper = smooth(g, plan, 0.35);
  const Smoothed ex = smooth(g, plan, 0.35, exact());
  // The paper's rule keeps the corner at its time.
  EXPECT_EQ(paper.trajectories[0].at(5.0), Vec2(6, 1));
  // The exact rule goes straight to the goal.
  EXPECT_NEAR(ex.trajectories[0].length(), std::hypot(5.0, 5.0), 1e-9);
  EXPECT_LT(ex.trajectories[0].length(), paper.trajectories[0].length() - 1.0);
  EXPECT_TRUE(taut::validate(g, ex.trajectories, {0.35, 0.35}).ok());
  EXPECT_EQ(ex.stats.at("intersections_introduced"), 0.0);
  EXPECT_GE(ex.stats.at("shortcuts_accepted"), 1.0);
}

TEST(ExactPull, TheFrozenAblationKeepsThePapersCriticalWaypoints) {
  const Grid g(10, 9);
  const DiscretePlan plan = crossing_plan(g);
  StringPullOptions o = exact();
  o.exact_options.through_critical = false;
  const Smoothed ex = smooth(g, plan, 0.35, o);
  for (int s = 0; s <= last_move(plan, 0); ++s)
    if (interacting(g, plan, s, 0))
      EXPECT_EQ(ex.trajectories[0].at(s), taut::cell_centre(g, plan.configs[s][0])) << "step " << s;
  EXPECT_TRUE(taut::validate(g, ex.trajectories, {0.35, 0.35}).ok());
}

// 10 x 9. Agent 0 as above (row 1, then column 6, arriving at (6, 6) at step
// 10); agent 1 walks up column 3 from (3, 7), stands on (3, 3) at steps 4
// and 5 and walks back. At both ends of agent 0's walk agent 1 is three or
// more cells away, but the diagonal (1, 1) -> (6, 6) passes (3, 3) while it
// is there.
TEST(ExactPull, RefusesAShortcutThatMeetsANeighbourOnlyInItsMiddle) {
  const Grid g(10, 9);
  std::vector<Cell> a, b;
  for (int x = 1; x <= 6; ++x) a.push_back({x, 1});
  for (int y = 2; y <= 6; ++y) a.push_back({6, y});
  for (int y = 7; y >= 3; --y) b.push_back({3, y});
  for (int y = 3; y <= 7; ++y) b.push_back({3, y});
  const DiscretePlan plan = make_plan(g, {a, b});
  ASSERT_EQ(last_move(plan, 0), 10);
  ASSERT_FALSE(interacting(g, plan, 0, 0));
  ASSERT_FALSE(interacting(g, plan, 10, 0));
  const std::vector<double> radii{0.35, 0.35};
  ASSERT_TRUE(taut::validate(g, taut::to_trajectories(g, plan), radii).ok());
  // The whole-walk shortcut, at any of the timings, would hit agent 1, and
  // the exact check refuses it.
  const auto raw = taut::to_trajectories(g, plan);
  taut::string_pull::NeighbourCheck check(g, raw, radii, 0.0);
  for (auto timing : {taut::string_pull::Timing::Follow, taut::string_pull::Timing::Uniform,
                      taut::string_pull::Timing::Early, taut::string_pull::Timing::Late}) {
    const auto s = taut::string_pull::straight_stretch(raw[0].waypoints, 0, 10, timing);
    EXPECT_TRUE(taut::check_pair(Trajectory{s}, raw[1], 0.35, 0.35).has_value());
    EXPECT_FALSE(check.clear(0, s));
  }
  // Shortcuts that keep away from it pass (the stretch up to (6, 2)).
  EXPECT_TRUE(check.clear(0, taut::string_pull::straight_stretch(raw[0].waypoints, 0, 6,
                                                                 taut::string_pull::Timing::Follow)));
  // The smoother shortens the walk (possibly to the diagonal, timed so as to
  // miss agent 1) and never comes within contact of agent 1.
  const Smoothed ex = smooth(g, plan, 0.35, exact());
  EXPECT_TRUE(taut::validate(g, ex.trajectories, radii).ok());
  EXPECT_GE(sampled_min_distance(ex.trajectories[0], ex.trajectories[1]), 0.7 - 1e-6);
  EXPECT_LT(ex.trajectories[0].length(), 10.0 - 0.1);
}

TEST(ExactPull, HonoursTheCandidateBudget) {
  const Grid g(17, 9);
  // A staircase: every pair of steps is a shortcut to try.
  std::vector<Cell> p;
  for (int k = 0; k < 8; ++k) p.push_back({2 * k, k}), p.push_back({2 * k + 1, k});
  const DiscretePlan plan = make_plan(g, {p});
  const Smoothed free_run = smooth(g, plan, 0.3, exact());
  EXPECT_GT(free_run.stats.at("shortcuts_tried"), 3.0);
  EXPECT_EQ(free_run.stats.at("budget_hit"), 0.0);
  StringPullOptions o = exact();
  o.exact_options.pull.max_candidates = 3;
  const Smoothed z = smooth(g, plan, 0.3, o);
  EXPECT_EQ(z.stats.at("shortcuts_tried"), 3.0);
  EXPECT_EQ(z.stats.at("budget_hit"), 1.0);
  EXPECT_GT(z.trajectories[0].length(), free_run.trajectories[0].length());
}

TEST(ExactPull, ConfigureReadsTheExactKeysAndRejectsBadValues) {
  StringPullSmoother s;
  ASSERT_TRUE(s.configure(taut::Params::from_toml(
                              "exact = true\nstart = \"safety_aware\"\nmax_passes = 2\nretime = false\n"
                              "order = \"index\"\nthrough_critical = false\nmax_candidates = 100\nsearch = \"extend\"\n"))
                  .ok());
  EXPECT_TRUE(s.options().exact);
  EXPECT_EQ(s.options().exact_options.start, taut::string_pull::ExactStart::SafetyAware);
  EXPECT_EQ(s.options().exact_options.pull.max_passes, 2);
  EXPECT_FALSE(s.options().exact_options.pull.retime);
  EXPECT_FALSE(s.options().exact_options.through_critical);
  EXPECT_EQ(s.options().exact_options.pull.max_candidates, 100);
  EXPECT_EQ(s.options().exact_options.pull.search, taut::string_pull::EndSearch::Extend);
  for (const char* bad : {"exact = true\nstart = \"best\"\n", "exact = true\nmax_passes = 0\n",
                          "exact = true\norder = \"random\"\n", "exact = true\nretime_speed = 2.0\n",
                          "exact = true\nmax_candidates = -1\n",
                          "exact = true\nsearch = \"binary\"\n"}) {
    StringPullSmoother t;
    EXPECT_THROW((void)t.configure(taut::Params::from_toml(bad)), taut::Error) << bad;
  }
}

// The farthest end a shortcut may reach, by bisection, is the end the
// linear scan finds, for any waypoint and any frozen times.
TEST(ExactPull, FarthestEndAgreesWithTheLinearScan) {
  std::mt19937_64 rng(7);
  for (int round = 0; round < 200; ++round) {
    std::vector<Waypoint> w;
    double t = 0.0;
    const int n = 2 + int(rng() % 40);
    for (int k = 0; k < n; ++k) w.push_back({t += 0.5 + double(rng() % 4) * 0.25, 0.0, 0.0});
    std::vector<double> frozen;
    for (const Waypoint& p : w)
      if (rng() % 5 == 0) frozen.push_back(p.t);  // some waypoints stay
    if (rng() % 4 == 0) frozen.push_back(w[rng() % w.size()].t + 0.1);  // and a time between two
    std::sort(frozen.begin(), frozen.end());
    for (int a = 0; a + 1 < n; ++a) {
      int linear = a + 1;
      while (linear + 1 < n && !taut::string_pull::frozen_between(frozen, w[a].t, w[linear + 1].t)) ++linear;
      ASSERT_EQ(taut::string_pull::farthest_end(w, a, frozen), linear) << "round " << round << ", a " << a;
    }
  }
}

}  // namespace
