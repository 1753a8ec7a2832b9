// Critical waypoints and critical regions: a pulled string keeps out of the
// other agents' blocks at the times they are there (and only then), keeps
// every interacting waypoint, and goes as far as those rules allow. Checked
// against brute force (all agents, cell by cell) and hand-built cases.
#include <gtest/gtest.h>

#include <cmath>

#include "common/random_trajectories.hpp"
#include "smooth_helpers.hpp"

namespace {

using namespace string_pull_test;

// ---- Critical regions ---------------------------------------------------------

// 10 x 9, open. Agent A walks east along row 0 to (6, 0), then south to
// (6, 6): twelve steps, never within two hops of B, so none of its waypoints
// is critical. Pulled all the way it would run diagonally through (3, 3).
std::vector<Cell> l_path() {
  std::vector<Cell> p;
  for (int x = 0; x <= 6; ++x) p.push_back({x, 0});
  for (int y = 1; y <= 6; ++y) p.push_back({6, y});
  return p;
}

TEST(StringPull, PullingStaysOutOfAnotherAgentsCriticalRegion) {
  const Grid g(10, 9);
  const DiscretePlan plan = make_plan(g, {l_path(), {{3, 3}}});  // B stands at (3, 3)
  const double r = 0.35;
  for (int s = 0; s <= plan.steps(); ++s) ASSERT_FALSE(interacting(g, plan, s, 0));

  const Smoothed safe = smooth(g, plan, r);
  const Trajectory& a = safe.trajectories[0];
  // A never overlaps B's 3 x 3 block [1.5, 4.5]^2, at any time.
  for (double t = 0.0; t <= 12.0; t += 1e-3)
    ASSERT_GE(point_square_distance(a.at(t), 3, 3, 1.5), r - taut::kContactTolerance) << "t = " << t;
  // By hand: from (0, 0) the string reaches (6, 1) at step 7 (the line to
  // (6, 2) touches the block's corner (4.5, 1.5)), then runs straight down.
  ASSERT_EQ(a.waypoints.size(), 3u);
  EXPECT_EQ(a.waypoints[1].pos(), Vec2(6, 1));
  EXPECT_EQ(a.waypoints[1].t, 7.0);
  EXPECT_NEAR(a.length(), std::sqrt(37.0) + 5.0, 1e-12);
  EXPECT_EQ(safe.stats.at("intersections_introduced"), 0.0);

  // Plain string pulling cuts straight through B.
  const Smoothed naive = smooth(g, plan, r, plain());
  ASSERT_EQ(naive.trajectories[0].waypoints.size(), 2u);
  EXPECT_NEAR(naive.trajectories[0].length(), 6.0 * std::sqrt(2.0), 1e-12);
  EXPECT_LT((naive.trajectories[0].at(6.0) - Vec2(3, 3)).norm(), 1e-12);
  EXPECT_EQ(naive.stats.at("intersections_introduced"), 1.0);
}

TEST(StringPull, CriticalRegionsAreBoundInTime) {
  // B stands at (3, 3) only for steps 0 and 1, then walks away to (0, 8).
  // When A's straight line passes (3, 3) (t = 6), B's region is elsewhere:
  // every unit interval is tested against the regions of its own two steps,
  // so A may take the whole diagonal.
  const Grid g(10, 9);
  const DiscretePlan plan =
      make_plan(g, {l_path(), {{3, 3}, {3, 3}, {2, 4}, {1, 5}, {0, 6}, {0, 7}, {0, 8}}});
  for (int s = 0; s <= plan.steps(); ++s) ASSERT_FALSE(interacting(g, plan, s, 0));
  const Smoothed out = smooth(g, plan, 0.35);
  ASSERT_EQ(out.trajectories[0].waypoints.size(), 2u);
  EXPECT_NEAR(out.trajectories[0].length(), 6.0 * std::sqrt(2.0), 1e-12);
  EXPECT_EQ(out.stats.at("intersections_introduced"), 0.0);
}

TEST(StringPull, CriticalWaypointsKeepTheirCellsAndTimes) {
  const Grid g = wall_and_pillar();
  int critical_seen = 0;
  for (std::uint64_t seed = 1; seed <= 25; ++seed) {
    const DiscretePlan plan = plan_from_walks(g, taut::test_support::random_walks(g, 6, 25, seed));
    const Smoothed out = smooth(g, plan, 0.35);
    for (std::size_t i = 0; i < plan.agents(); ++i) {
      const Trajectory& t = out.trajectories[i];
      expect_waypoints_on_the_raw_plan(g, plan, i, t);
      std::vector<char> kept(plan.steps() + 1, 0);
      for (const auto& w : t.waypoints) kept[step_of(w)] = 1;
      for (int s = 0; s <= last_move(plan, i); ++s)
        if (interacting(g, plan, s, i)) {
          ++critical_seen;
          EXPECT_TRUE(kept[s]) << "seed " << seed << " agent " << i << ": critical step " << s << " dropped";
        }
    }
  }
  EXPECT_GT(critical_seen, 200);
}

// Brute force, cell by cell: every pulled piece (longer than one step) keeps
// out of the other agents' 3 x 3 blocks over each unit interval it spans, and
// could not have gone further: by one more waypoint (first failure), or to
// any later waypoint up to the next critical one (farthest).
void expect_safe_and_maximal(taut::string_pull::PullRule rule) {
  const Grid g = with_blocked(13, 7, {{5, 0}, {5, 1}, {5, 2}, {9, 4}, {9, 5}});
  int pulled_pieces = 0, stopped_by_region = 0;
  for (std::uint64_t seed = 1; seed <= 25; ++seed) {
    const DiscretePlan plan = plan_from_walks(g, taut::test_support::random_walks(g, 5, 30, seed));
    const double r = seed % 2 ? 0.35 : 0.45;
    StringPullOptions o;
    o.rule = rule;
    const Smoothed out = smooth(g, plan, r, o);
    for (std::size_t i = 0; i < plan.agents(); ++i) {
      const auto& w = out.trajectories[i].waypoints;
      const int last = last_move(plan, i);
      auto piece_ok = [&](int from, int to) {
        const Vec2 a = taut::cell_centre(g, plan.configs[from][i]);
        const Vec2 b = taut::cell_centre(g, plan.configs[to][i]);
        if (!taut::segment_clear(g, a, b, r)) return false;
        for (int s = from; s < to; ++s) {
          const Vec2 p = a + (double(s - from) / (to - from)) * (b - a);
          const Vec2 q = a + (double(s + 1 - from) / (to - from)) * (b - a);
          if (enters_critical_region(g, plan, i, s, p, q, r)) return false;
        }
        return true;
      };
      for (std::size_t k = 0; k + 1 < w.size(); ++k) {
        const int from = step_of(w[k]), to = step_of(w[k + 1]);
        if (to - from >= 2) {
          ++pulled_pieces;
          EXPECT_TRUE(piece_ok(from, to)) << "seed " << seed << " agent " << i << " " << from << "->" << to;
        }
        int next_critical = to;  // the pull may not pass a critical waypoint
        while (next_critical < last && !interacting(g, plan, next_critical, i)) ++next_critical;
        const int beyond = rule == taut::string_pull::PullRule::FirstFailure ? std::min(to + 1, next_critical)
                                                                              : next_critical;
        for (int further = to + 1; further <= beyond; ++further) {
          EXPECT_FALSE(piece_ok(from, further))
              << "seed " << seed << " agent " << i << ": " << from << "->" << to << " could reach " << further;
          const Vec2 b = taut::cell_centre(g, plan.configs[further][i]);
          stopped_by_region += taut::segment_clear(g, w[k].pos(), b, r);
        }
      }
    }
  }
  EXPECT_GT(pulled_pieces, 100);
  EXPECT_GT(stopped_by_region, 20);  // the regions, not only obstacles, ended segments
}

TEST(StringPull, PulledPiecesAvoidCriticalRegionsAndAreMaximal) {
  expect_safe_and_maximal(taut::string_pull::PullRule::FirstFailure);
}

TEST(StringPull, TheFarthestRuleAlsoStaysSafeAndGoesFurther) {
  expect_safe_and_maximal(taut::string_pull::PullRule::Farthest);
  // On an S-bend past the pillar the farthest rule sees further round it.
  const Grid g = wall_and_pillar();
  int shorter = 0, longer = 0;
  for (CellId s = 0; s < CellId(g.size()); ++s)
    for (CellId t = 0; t < CellId(g.size()); ++t) {
      if (!g.free(s) || !g.free(t) || s == t) continue;
      const DiscretePlan plan = make_plan(g, {shortest_path(g, g.cell(s), g.cell(t))});
      StringPullOptions far = plain();
      far.rule = taut::string_pull::PullRule::Farthest;
      const double a = smooth(g, plan, 0.35, plain()).trajectories[0].length();
      const Smoothed f = smooth(g, plan, 0.35, far);
      expect_disk_clear(g, f.trajectories[0], 0.35);
      shorter += f.trajectories[0].length() < a - 1e-9;
      longer += f.trajectories[0].length() > a + 1e-9;
    }
  EXPECT_GT(shorter, 0);
  EXPECT_GE(shorter, longer);
}

}  // namespace
