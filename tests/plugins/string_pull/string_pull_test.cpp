// Safety-aware string pulling on hand-built raw plans: obstacle clearance of
// the agent's disk (corners, walls, the map border, non-square maps), speeds,
// straight and zig-zag plans, stats, 4-connected plans and the interface.
// Expected values come from brute force or from geometry worked out by hand,
// never from the program's own output.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "common/random_trajectories.hpp"
#include "smooth_helpers.hpp"
#include "taut/core/validator.hpp"

namespace {

using namespace string_pull_test;

// ---- Obstacles --------------------------------------------------------------

TEST(StringPull, SegmentsNeverClipBlockedCellsCornersOrTheBorder) {
  const Grid g = wall_and_pillar();
  int fewer_waypoints = 0;
  for (double r : {0.35, 0.45}) {
    for (CellId s = 0; s < CellId(g.size()); ++s)
      for (CellId t = 0; t < CellId(g.size()); ++t) {
        if (s == t || !g.free(s) || !g.free(t)) continue;
        const auto path = shortest_path(g, g.cell(s), g.cell(t));
        ASSERT_FALSE(path.empty());
        const DiscretePlan plan = make_plan(g, {path});
        const Smoothed out = smooth(g, plan, r, plain());
        expect_disk_clear(g, out.trajectories[0], r);
        expect_waypoints_on_the_raw_plan(g, plan, 0, out.trajectories[0]);
        fewer_waypoints += out.trajectories[0].waypoints.size() < path.size();
        if (testing::Test::HasFailure()) return;
      }
  }
  EXPECT_GT(fewer_waypoints, 1000);  // most paths were pulled
}

TEST(StringPull, EachSegmentGoesAsFarAsTheDiskAllows) {
  // Greedy maximality: a segment that ends before the goal ends there because
  // the next waypoint is not reachable in a straight line by the disk.
  const Grid g = wall_and_pillar();
  for (double r : {0.35, 0.45})
    for (auto [s, t] : {std::pair{Cell{0, 0}, Cell{8, 0}}, {Cell{1, 2}, Cell{8, 4}}, {Cell{0, 4}, Cell{7, 2}},
                        {Cell{2, 0}, Cell{4, 0}}, {Cell{8, 2}, Cell{0, 1}}}) {
      const auto path = shortest_path(g, s, t);
      const DiscretePlan plan = make_plan(g, {path});
      const Smoothed out = smooth(g, plan, r, plain());
      const auto& w = out.trajectories[0].waypoints;
      for (std::size_t k = 0; k + 1 < w.size(); ++k) {
        const int i = step_of(w[k]), j = step_of(w[k + 1]);
        EXPECT_TRUE(taut::segment_clear(g, w[k].pos(), w[k + 1].pos(), r));
        if (j < last_move(plan, 0)) {
          EXPECT_FALSE(taut::segment_clear(g, w[k].pos(), taut::cell_centre(g, plan.configs[j + 1][0]), r))
              << "from step " << i << " the pull could reach step " << j + 1;
        }
      }
    }
}

TEST(StringPull, TheWholeDiskIsTestedNotJustItsCentre) {
  // 9 x 5 with a pillar at (4, 2). The line (0, 0) -> (8, 2) passes the
  // pillar's corner (4.5, 1.5) at 3 / sqrt(68) = 0.364 cells: a disk of 0.35
  // takes it, a disk of 0.45 must not.
  const Grid g = with_blocked(9, 5, {{4, 2}});
  const DiscretePlan plan = make_plan(
      g, {{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 0}, {6, 0}, {7, 1}, {8, 2}}});
  const Smoothed thin = smooth(g, plan, 0.35, plain());
  ASSERT_EQ(thin.trajectories[0].waypoints.size(), 2u);
  EXPECT_NEAR(thin.trajectories[0].length(), std::sqrt(68.0), 1e-12);
  const Smoothed wide = smooth(g, plan, 0.45, plain());
  EXPECT_GT(wide.trajectories[0].waypoints.size(), 2u);
  EXPECT_GT(wide.trajectories[0].length(), std::sqrt(68.0) + 1e-6);
  expect_disk_clear(g, wide.trajectories[0], 0.45);
}

TEST(StringPull, MultiAgentWalksStayClearAtBothRadii) {
  const Grid g = wall_and_pillar();
  for (std::uint64_t seed = 1; seed <= 20; ++seed)
    for (double r : {0.35, 0.45})
      for (bool regions : {true, false}) {
        const DiscretePlan plan = plan_from_walks(g, taut::test_support::random_walks(g, 4, 30, seed));
        StringPullOptions o;
        o.critical_regions = regions;
        const Smoothed out = smooth(g, plan, r, o);
        for (std::size_t i = 0; i < plan.agents(); ++i) {
          expect_disk_clear(g, out.trajectories[i], r);
          expect_waypoints_on_the_raw_plan(g, plan, i, out.trajectories[i]);
        }
        if (testing::Test::HasFailure()) return;
      }
}

// ---- Shape, speed and stats -------------------------------------------------------

TEST(StringPull, SpeedsStayWithinOneDiagonalCellPerStep) {
  const Grid g = with_blocked(11, 6, {{4, 1}, {4, 2}, {4, 3}, {7, 4}});
  for (std::uint64_t seed = 1; seed <= 15; ++seed)
    for (bool regions : {true, false}) {
      const DiscretePlan plan = plan_from_walks(g, taut::test_support::random_walks(g, 5, 40, seed));
      StringPullOptions o;
      o.critical_regions = regions;
      for (const Trajectory& t : smooth(g, plan, 0.35, o).trajectories)
        EXPECT_LE(t.max_speed(), std::sqrt(2.0) + 1e-12);
    }
  // A plan that moves diagonally at every step keeps exactly the top speed.
  const Grid open(7, 5);
  const DiscretePlan diag = make_plan(open, {{{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4}}});
  EXPECT_NEAR(smooth(open, diag, 0.35).trajectories[0].max_speed(), std::sqrt(2.0), 1e-12);
}

TEST(StringPull, AStraightPlanIsUnchanged) {
  const Grid g(12, 5);
  // East along the bottom row, a diagonal, and an agent that never moves.
  std::vector<Cell> east, diagonal;
  for (int x = 0; x <= 10; ++x) east.push_back({x, 4});
  for (int k = 0; k <= 3; ++k) diagonal.push_back({7 + k, k});
  const DiscretePlan plan = make_plan(g, {east, diagonal, {{1, 0}}});
  const auto raw = taut::to_trajectories(g, plan);
  const Smoothed out = smooth(g, plan, 0.35);
  for (std::size_t i = 0; i < plan.agents(); ++i) {
    EXPECT_NEAR(out.trajectories[i].length(), raw[i].length(), 1e-12);
    for (double t = -1.0; t <= 12.0; t += 0.01)
      EXPECT_LT((out.trajectories[i].at(t) - raw[i].at(t)).norm(), 1e-12) << "agent " << i << " t " << t;
  }
  EXPECT_EQ(out.trajectories[2].waypoints.size(), 1u);
  EXPECT_NEAR(out.stats.at("reduction"), 0.0, 1e-15);
}

TEST(StringPull, AZigZagIsStraightened) {
  const Grid g(11, 4);
  std::vector<Cell> zigzag;
  for (int x = 0; x <= 10; ++x) zigzag.push_back({x, 1 + x % 2});  // up, down, up, ...
  const DiscretePlan plan = make_plan(g, {zigzag});
  const Smoothed out = smooth(g, plan, 0.35);
  const Trajectory& t = out.trajectories[0];
  ASSERT_EQ(t.waypoints.size(), 2u);
  EXPECT_EQ(t.waypoints.back().pos(), Vec2(10, 1));
  EXPECT_EQ(t.waypoints.back().t, 10.0);
  EXPECT_NEAR(t.length(), 10.0, 1e-12);
  EXPECT_NEAR(out.stats.at("raw_length"), 10.0 * std::sqrt(2.0), 1e-12);

  // A window that starts later keeps its clock.
  taut::Query late = query_for(g, plan, 0.35);
  late.start_time = 3.5;
  auto trajectories = taut::to_trajectories(g, plan, late.start_time);
  taut::Stats stats;
  ASSERT_TRUE(StringPullSmoother().smooth({g, late}, plan, trajectories, stats, taut::Deadline::never()).ok());
  ASSERT_EQ(trajectories[0].waypoints.size(), 2u);
  EXPECT_EQ(trajectories[0].waypoints.front().t, 3.5);
  EXPECT_EQ(trajectories[0].waypoints.back().t, 13.5);
}

TEST(StringPull, HandlesAQueryWithNoAgents) {
  const Grid g(5, 3);
  DiscretePlan plan;
  plan.configs.assign(1, taut::Configuration{});
  plan.reached_goals = true;
  StringPullOptions o;
  o.lower_bound = true;
  const Smoothed out = smooth(g, plan, 0.35, o);
  EXPECT_TRUE(out.trajectories.empty());
  EXPECT_EQ(out.stats.at("length"), 0.0);
  EXPECT_EQ(out.stats.at("reduction"), 0.0);
  EXPECT_EQ(out.stats.at("intersections_introduced"), 0.0);
}

TEST(StringPull, StatsAgreeWithTheTrajectories) {
  const Grid g = wall_and_pillar();
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const DiscretePlan plan = plan_from_walks(g, taut::test_support::random_walks(g, 7, 30, seed));
    for (bool regions : {true, false}) {
      StringPullOptions o;
      o.critical_regions = regions;
      const Smoothed out = smooth(g, plan, 0.35, o);
      double raw = 0.0, len = 0.0;
      for (const Trajectory& t : taut::to_trajectories(g, plan)) raw += t.length();
      for (const Trajectory& t : out.trajectories) len += t.length();
      EXPECT_NEAR(out.stats.at("raw_length"), raw, 1e-9);
      EXPECT_NEAR(out.stats.at("length"), len, 1e-9);
      EXPECT_NEAR(out.stats.at("reduction"), (raw - len) / raw, 1e-12);
      // Straight segments replace polylines between the same waypoints.
      EXPECT_GE(out.stats.at("reduction"), 0.0);
      if (!regions) {
        EXPECT_GT(out.stats.at("reduction"), 0.0);
      }
      int colliding = 0;  // every pair, no hashing
      for (std::size_t a = 0; a < plan.agents(); ++a)
        for (std::size_t b = a + 1; b < plan.agents(); ++b)
          colliding += taut::check_pair(out.trajectories[a], out.trajectories[b], 0.35, 0.35).has_value();
      EXPECT_EQ(out.stats.at("intersections_introduced"), double(colliding));
      EXPECT_EQ(out.stats.count("smooth_ms"), 1u);  // its time is reported
      EXPECT_EQ(out.stats.count("lower_bound"), 0u);
    }
  }
}

TEST(StringPull, FourConnectedPlansAreSmoothedToo) {
  const Grid g = wall_and_pillar();
  std::vector<std::vector<Cell>> paths;
  for (auto [s, t] : {std::pair{Cell{0, 0}, Cell{8, 4}}, {Cell{0, 4}, Cell{8, 0}}, {Cell{2, 0}, Cell{5, 4}}})
    paths.push_back(shortest_path(g, s, t, 4));
  // A staircase past the pillar (the straight line (4, 4) -> (8, 0) grazes
  // its corner, so only part of it can be pulled).
  paths.push_back({{4, 4}, {4, 3}, {5, 3}, {5, 2}, {6, 2}, {6, 1}, {7, 1}, {7, 0}, {8, 0}});
  int straightened = 0;
  for (const auto& path : paths) {
    for (std::size_t k = 1; k < path.size(); ++k)
      ASSERT_EQ(std::abs(path[k].x - path[k - 1].x) + std::abs(path[k].y - path[k - 1].y), 1);
    const DiscretePlan plan = make_plan(g, {path});
    for (double r : {0.35, 0.45}) {
      const Smoothed out = smooth(g, plan, r);
      expect_disk_clear(g, out.trajectories[0], r);
      expect_waypoints_on_the_raw_plan(g, plan, 0, out.trajectories[0]);
      EXPECT_LE(out.trajectories[0].max_speed(), std::sqrt(2.0) + 1e-12);
      straightened += out.stats.at("reduction") > 0.1;
    }
  }
  EXPECT_EQ(straightened, 8);
}

// ---- Interface ---------------------------------------------------------------

TEST(StringPull, ConfigureReadsAndRejectsParameters) {
  StringPullSmoother sm;
  ASSERT_TRUE(sm.configure(taut::Params::from_toml(
                               "critical_regions = false\nlower_bound = true\ninteraction_hops = 3\n"
                               "region_hops = 2\ncount_intersections = false\npull = \"farthest\"\n"))
                  .ok());
  EXPECT_FALSE(sm.options().critical_regions);
  EXPECT_TRUE(sm.options().lower_bound);
  EXPECT_EQ(sm.options().interaction_hops, 3);
  EXPECT_EQ(sm.options().region_hops, 2);
  EXPECT_FALSE(sm.options().count_intersections);
  EXPECT_EQ(sm.options().rule, taut::string_pull::PullRule::Farthest);
  for (const char* bad : {"interaction_hops = 0", "interaction_hops = 9", "region_hops = -1", "region_hops = 5",
                          "critical_regions = 1", "lower_bound = \"yes\"", "pull = \"taut\"", "pull = 3"}) {
    StringPullSmoother s2;
    try {
      (void)s2.configure(taut::Params::from_toml(bad));
      ADD_FAILURE() << bad << " was accepted";
    } catch (const taut::Error& e) {
      EXPECT_EQ(e.code(), taut::Code::ConfigError) << bad;
      const std::string key = std::string(bad).substr(0, std::string(bad).find(' '));
      EXPECT_NE(std::string(e.what()).find("." + key + ": "), std::string::npos) << e.what();
    }
  }
}

TEST(StringPull, AnExpiredDeadlineLeavesTheTrajectoriesAlone) {
  const Grid g(11, 4);
  std::vector<Cell> zigzag;
  for (int x = 0; x <= 10; ++x) zigzag.push_back({x, 1 + x % 2});
  const DiscretePlan plan = make_plan(g, {zigzag});
  const taut::Query q = query_for(g, plan, 0.35);
  auto trajectories = taut::to_trajectories(g, plan);
  const auto before = trajectories[0].waypoints.size();
  taut::Stats stats;
  std::atomic<bool> cancel{true};
  StringPullSmoother sm;
  const taut::Status st =
      sm.smooth({g, q}, plan, trajectories, stats, taut::Deadline(taut::Deadline::Clock::time_point::max(), &cancel));
  EXPECT_EQ(st.code, taut::Code::Cancelled);
  EXPECT_EQ(trajectories[0].waypoints.size(), before);
  const taut::Status late = sm.smooth({g, q}, plan, trajectories, stats, taut::Deadline::in_seconds(-1.0));
  EXPECT_EQ(late.code, taut::Code::Timeout);
}

TEST(StringPull, RejectsARawPlanThatDoesNotFitTheQuery) {
  const Grid g = wall_and_pillar();
  DiscretePlan plan = make_plan(g, {{{0, 0}, {1, 0}, {2, 0}}});
  taut::Query q = query_for(g, plan, 0.35);
  std::vector<Trajectory> trajectories = taut::to_trajectories(g, plan);
  taut::Stats stats;
  StringPullSmoother sm;
  DiscretePlan jump = plan;
  jump.configs[2][0] = g.id(5, 4);
  EXPECT_EQ(sm.smooth({g, q}, jump, trajectories, stats, taut::Deadline::never()).code, taut::Code::InputError);
  DiscretePlan wall = plan;
  wall.configs[2][0] = g.id(3, 0);
  EXPECT_EQ(sm.smooth({g, q}, wall, trajectories, stats, taut::Deadline::never()).code, taut::Code::InputError);
  taut::Query two = q;
  two.agents.push_back({1, 0.35});
  two.starts.push_back(g.id(8, 4));
  two.goals.push_back(g.id(8, 4));
  EXPECT_EQ(sm.smooth({g, two}, plan, trajectories, stats, taut::Deadline::never()).code, taut::Code::InputError);
  EXPECT_EQ(sm.smooth({g, q}, DiscretePlan{}, trajectories, stats, taut::Deadline::never()).code,
            taut::Code::InputError);
}

}  // namespace
