// SIPP on small worlds with hand-computed answers: earliest arrivals, implicit
// waiting, exact edge constraints, no corner cutting, fixed-time goals.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "contact.hpp"
#include "sipp_planner.hpp"

namespace taut::sipp {
namespace {

// Agent 0 is planned; the others are obstacles.
struct World {
  Grid grid;
  std::vector<Trajectory> tr;
  std::vector<double> radii;
  std::unique_ptr<TrajectoryIndex> index;
  std::unique_ptr<MovingObstacles> obstacles;

  World(Grid g, std::vector<Trajectory> others) : grid(std::move(g)) {
    tr.push_back(Trajectory{{{0, 0, 0}}});
    for (auto& t : others) tr.push_back(std::move(t));
    radii.assign(tr.size(), 0.35);
    index = std::make_unique<TrajectoryIndex>(grid, tr, 0.0);
    obstacles = std::make_unique<MovingObstacles>(*index, tr, radii);
  }
  SippResult plan(Cell from, double t, std::vector<SippGoal> goals, SippOptions o = {}) {
    SippPlanner p(grid, *obstacles, o);
    return p.plan({0, 0.35, grid.id(from), t, std::move(goals)}, Deadline::never());
  }
  Trajectory path(const SippResult& r) const { return Trajectory{r.waypoints}; }
};

// A 7 x 3 corridor (row 1) with a crossing at column 3; agent 1 goes down the
// crossing, at (3, t - 2) for t in [2, 4].
World crossing_world() {
  Grid g(7, 3);
  for (int x = 0; x < 7; ++x)
    if (x != 3) {
      g.set_blocked(x, 0, true);
      g.set_blocked(x, 2, true);
    }
  return World(g, {Trajectory{{{2, 3, 0}, {4, 3, 2}}}});
}

TEST(SippPlanner, StraightLineOnAFreeNonSquareGrid) {
  World w(Grid(8, 3), {});
  const auto r = w.plan({0, 1}, 0.0, {{w.grid.id(6, 1), kForever}});
  ASSERT_TRUE(r.found);
  EXPECT_DOUBLE_EQ(r.waypoints.back().t, 6.0);
  EXPECT_EQ(r.waypoints.size(), 7u);
  for (const Waypoint& p : r.waypoints) EXPECT_DOUBLE_EQ(p.y, 1.0);
}

TEST(SippPlanner, DiagonalDurationIsAParameter) {
  World w(Grid(5, 4), {});
  const auto fast = w.plan({0, 0}, 0.0, {{w.grid.id(3, 3), kForever}});
  ASSERT_TRUE(fast.found);
  EXPECT_DOUBLE_EQ(fast.waypoints.back().t, 3.0);
  SippOptions o;
  o.diagonal_duration = std::sqrt(2.0);
  const auto unit = w.plan({0, 0}, 0.0, {{w.grid.id(3, 3), kForever}}, o);
  ASSERT_TRUE(unit.found);
  EXPECT_NEAR(unit.waypoints.back().t, 3.0 * std::sqrt(2.0), 1e-12);
  o.connectivity = 4;
  const auto four = w.plan({0, 0}, 0.0, {{w.grid.id(3, 3), kForever}}, o);
  ASSERT_TRUE(four.found);
  EXPECT_DOUBLE_EQ(four.waypoints.back().t, 6.0);
}

TEST(SippPlanner, NoCornerCutting) {
  Grid g(3, 2);
  g.set_blocked(1, 0, true);
  World w(g, {});
  const auto r = w.plan({0, 0}, 0.0, {{g.id(1, 1), kForever}});
  ASSERT_TRUE(r.found);
  EXPECT_DOUBLE_EQ(r.waypoints.back().t, 2.0);  // via (0, 1), not the diagonal
  EXPECT_DOUBLE_EQ(r.waypoints[1].x, 0.0);
  EXPECT_DOUBLE_EQ(r.waypoints[1].y, 1.0);
}

TEST(SippPlanner, CellSafeIntervalsFromTrajectories) {
  World w = crossing_world();
  SippPlanner p(w.grid, *w.obstacles, {});
  // |(t - 2) - 1| < 0.7 for t in (2.3, 3.7).
  const auto s = p.cell_intervals(0, 0.35, w.grid.id(3, 1), 0.0);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(s[0].hi, 2.3, 1e-12);
  EXPECT_NEAR(s[1].lo, 3.7, 1e-12);
  EXPECT_EQ(s[1].hi, kForever);
  // (2, 1) stays at distance >= 1 from the crossing agent: always safe.
  const auto side = p.cell_intervals(0, 0.35, w.grid.id(2, 1), 0.0);
  ASSERT_EQ(side.size(), 1u);
  EXPECT_EQ(side[0].hi, kForever);
}

TEST(SippPlanner, WaitsExactlyAsLongAsTheCrossingNeeds) {
  // Leaving (2, 1) east at tau, the closest approach to the crossing agent is
  // (tau - 2) / sqrt(2) (hand-minimised), so the earliest safe departure is
  // tau = 2 + 0.7 sqrt(2); the goal (6, 1) is reached 4 steps later.
  World w = crossing_world();
  const auto r = w.plan({0, 1}, 0.0, {{w.grid.id(6, 1), kForever}});
  ASSERT_TRUE(r.found);
  const double tau = 2.0 + 0.7 * std::sqrt(2.0);
  EXPECT_NEAR(r.waypoints.back().t, tau + 4.0, 1e-9);
  bool waited = false;
  for (std::size_t k = 1; k < r.waypoints.size(); ++k)
    if (r.waypoints[k].x == 2.0 && r.waypoints[k - 1].x == 2.0) {
      waited = true;
      EXPECT_NEAR(r.waypoints[k - 1].t, 2.0, 1e-12);
      EXPECT_NEAR(r.waypoints[k].t, tau, 1e-9);
    }
  EXPECT_TRUE(waited);
  // And the plan is collision-free by the exact test.
  EXPECT_FALSE(first_contact(w.path(r), w.tr[1], 0.7));
  EXPECT_GE(min_distance(w.path(r), w.tr[1]), 0.7 - 1e-7);
}

TEST(SippPlanner, FixedTimeGoalWaitsAtTheGoal) {
  World w(Grid(6, 2), {});
  const auto r = w.plan({0, 0}, 1.0, {{w.grid.id(3, 0), 10.0}});
  ASSERT_TRUE(r.found);
  EXPECT_DOUBLE_EQ(r.waypoints.back().t, 10.0);
  EXPECT_DOUBLE_EQ(r.waypoints.back().x, 3.0);
  EXPECT_DOUBLE_EQ(r.waypoints.front().t, 1.0);
  // Out of reach in time: 3 steps cannot be done in 2.
  EXPECT_FALSE(w.plan({0, 0}, 1.0, {{w.grid.id(3, 0), 3.0}}).found);
}

TEST(SippPlanner, FixedTimeGoalMustBeSafeAtThatTime) {
  // The crossing agent sits on (3, 1) around t = 3: a goal there at t = 3 is
  // impossible, one at t = 5 is fine; with both, the feasible one is chosen.
  World w = crossing_world();
  EXPECT_FALSE(w.plan({0, 1}, 0.0, {{w.grid.id(3, 1), 3.0}}).found);
  const auto r = w.plan({0, 1}, 0.0, {{w.grid.id(3, 1), 3.0}, {w.grid.id(3, 1), 5.0}});
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.goal, 1);
  EXPECT_DOUBLE_EQ(r.waypoints.back().t, 5.0);
  EXPECT_FALSE(first_contact(w.path(r), w.tr[1], 0.7, 0.0, 5.0));
}

TEST(SippPlanner, StartInsideAnUnsafeIntervalFails) {
  World w = crossing_world();
  EXPECT_FALSE(w.plan({3, 1}, 3.0, {{w.grid.id(6, 1), kForever}}).found);
}

TEST(SippPlanner, ExpansionCapStopsTheSearch) {
  World w(Grid(40, 30), {});
  SippOptions o;
  o.max_expansions = 10;
  const auto r = w.plan({0, 0}, 0.0, {{w.grid.id(39, 29), kForever}}, o);
  EXPECT_FALSE(r.found);
  EXPECT_LE(r.expansions, 11);
}

// Three one-wide corridors (rows 0, 3 and 6, x = 2..11) between two-wide
// open columns: with lanes of one row, rows 0 and 6 are eastbound and row 3
// westbound. Going west along row 0 is refused; the replan goes round by
// row 3, and no step runs against a lane.
TEST(SippPlanner, KeepsToOneWayCorridors) {
  Grid g(14, 7);
  for (int y : {1, 2, 4, 5})
    for (int x = 2; x < 12; ++x) g.set_blocked(x, y, true);
  World w(g, {});
  const auto straight = w.plan({9, 0}, 0.0, {{g.id(4, 0), kForever}});
  ASSERT_TRUE(straight.found);
  EXPECT_DOUBLE_EQ(straight.waypoints.back().t, 5.0);
  // Corridor by corridor gives the same lanes here (rows 0, 3, 6); the
  // planner numbers them itself.
  for (const Lanes& lanes : {Lanes{1, 1}, Lanes{Lanes::kAlternate, Lanes::kAlternate}}) {
    SippOptions o;
    o.lanes = lanes;
    Lanes fitted = lanes;  // as the planner numbers them
    fitted.fit(g);
    const auto round = w.plan({9, 0}, 0.0, {{g.id(4, 0), kForever}}, o);
    ASSERT_TRUE(round.found);
    EXPECT_GE(round.waypoints.back().t, 20.0);
    bool row3 = false;
    for (std::size_t k = 0; k + 1 < round.waypoints.size(); ++k) {
      const Waypoint &a = round.waypoints[k], &b = round.waypoints[k + 1];
      const int x = int(std::lround(a.x)), y = int(std::lround(a.y));
      const int dx = int(std::lround(b.x)) - x, dy = int(std::lround(b.y)) - y;
      EXPECT_FALSE(dx < 0 && y != 3 && x <= 12 && x >= 3) << "west along row " << y << " at " << x;
      row3 |= y == 3 && dx < 0;
      EXPECT_FALSE(against_lane(g, fitted, x, y, dx, dy));
    }
    EXPECT_TRUE(row3);
    // Row 3 the other way round: east goes round, west is as short as
    // without lanes.
    const auto east = w.plan({4, 3}, 0.0, {{g.id(9, 3), kForever}}, o);
    ASSERT_TRUE(east.found);
    EXPECT_GE(east.waypoints.back().t, 15.0);
    const auto west = w.plan({9, 3}, 0.0, {{g.id(4, 3), kForever}}, o);
    ASSERT_TRUE(west.found);
    EXPECT_DOUBLE_EQ(west.waypoints.back().t, 5.0);
  }
}

}  // namespace
}  // namespace taut::sipp
