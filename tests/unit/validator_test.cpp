// The validator against hand-computed cases: crossings between integer
// times, agents before their start and after their goal, touching disks,
// obstacles and the border on non-square grids, malformed input.
#include "taut/core/validator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "common/random_trajectories.hpp"
#include "taut/core/status.hpp"

namespace taut {
namespace {

using test_support::distance_at;

constexpr double kR = 0.35;
constexpr double kContact = 2 * kR - kContactTolerance;  // contact distance of two default agents

Trajectory traj(std::vector<Waypoint> w) { return Trajectory{std::move(w)}; }

ValidationReport run(const Grid& g, const std::vector<Trajectory>& t, double r = kR,
                     ValidatorOptions o = {}) {
  return validate(g, t, std::vector<double>(t.size(), r), o);
}

// ------------------------------------------------------------- hand cases

TEST(Validator, DiagonalSwapInside2x2BlockCaughtBetweenSteps) {
  // Cells (1,0), (2,0), (1,1), (2,1) are free; the agents swap diagonally.
  const Grid g(5, 3);
  const std::vector<Trajectory> t = {traj({{0, 1, 0}, {1, 2, 1}}), traj({{0, 2, 0}, {1, 1, 1}})};
  // Integer-time sampling sees them a full cell apart.
  EXPECT_GE(distance_at(t[0], t[1], 0.0), 1.0);
  EXPECT_GE(distance_at(t[0], t[1], 1.0), 1.0);
  const ValidationReport rep = run(g, t);
  EXPECT_TRUE(rep.obstacles.empty());
  ASSERT_EQ(rep.conflicts.size(), 1u);
  const PairConflict& c = rep.conflicts[0];
  EXPECT_EQ(c.a, 0);
  EXPECT_EQ(c.b, 1);
  // Offset (2t - 1, 0): contact while |2t - 1| < R.
  EXPECT_NEAR(c.first_contact, (1.0 - kContact) / 2.0, 1e-12);
  EXPECT_GT(c.first_contact, 0.0);
  EXPECT_LT(c.first_contact, 1.0);
  EXPECT_NEAR(c.min_clearance, -2 * kR, 1e-12);
  EXPECT_NEAR(c.min_time, 0.5, 1e-12);
  EXPECT_NEAR(rep.min_pair_clearance, -2 * kR, 1e-12);
  EXPECT_FALSE(rep.ok());
}

TEST(Validator, DiagonalIntoCellVacatedOrthogonally) {
  // A moves diagonally (3,2) -> (4,1); B moves (4,2) -> (3,2), into the cell
  // A leaves. Offset (2t - 1, -t): |w|^2 = 5t^2 - 4t + 1, minimum sqrt(0.2) at 0.4.
  const Grid g(8, 4);
  const std::vector<Trajectory> t = {traj({{0, 3, 2}, {1, 4, 1}}), traj({{0, 4, 2}, {1, 3, 2}})};
  const ValidationReport rep = run(g, t);
  ASSERT_EQ(rep.conflicts.size(), 1u);
  const double R2 = kContact * kContact;
  EXPECT_NEAR(rep.conflicts[0].first_contact, (4.0 - std::sqrt(16.0 - 20.0 * (1.0 - R2))) / 10.0,
              1e-12);
  EXPECT_NEAR(rep.conflicts[0].min_clearance, std::sqrt(0.2) - 2 * kR, 1e-12);
  EXPECT_NEAR(rep.conflicts[0].min_time, 0.4, 1e-12);
}

TEST(Validator, AgentStayingAtGoalIsHitLater) {
  const Grid g(9, 5);
  // A reaches (4,1) at t = 3 and stays; B comes down column 4 from t = 4 and
  // reaches y = 1 at t = 7.
  const std::vector<Trajectory> t = {traj({{0, 1, 1}, {3, 4, 1}}), traj({{4, 4, 4}, {8, 4, 0}})};
  const ValidationReport rep = run(g, t);
  ASSERT_EQ(rep.conflicts.size(), 1u);
  EXPECT_NEAR(rep.conflicts[0].first_contact, 7.0 - kContact, 1e-12);
  EXPECT_NEAR(rep.conflicts[0].min_clearance, -2 * kR, 1e-12);
  EXPECT_NEAR(rep.conflicts[0].min_time, 7.0, 1e-12);
  const auto c = check_pair(t[0], t[1], kR, kR);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->first_contact, 7.0 - kContact, 1e-12);

  // The same pass two columns away is safe.
  const std::vector<Trajectory> safe = {t[0], traj({{4, 6, 4}, {8, 6, 0}})};
  EXPECT_TRUE(run(g, safe).ok());
}

TEST(Validator, FinalPositionsOverlappingCollideForever) {
  const Grid g(9, 3);
  // A ends at (3,1) at t = 2; B ends 0.5 away at t = 5, so they overlap from
  // when B comes within R, and forever after.
  const std::vector<Trajectory> t = {traj({{0, 1, 1}, {2, 3, 1}}), traj({{0, 5, 1}, {5, 3.5, 1}})};
  const ValidationReport rep = run(g, t);
  ASSERT_EQ(rep.conflicts.size(), 1u);
  EXPECT_NEAR(rep.conflicts[0].first_contact, (2.0 - kContact) / 0.3, 1e-9);
  EXPECT_NEAR(rep.conflicts[0].min_clearance, 0.5 - 2 * kR, 1e-12);
}

TEST(Validator, AgentNotYetStartedSitsAtItsFirstWaypoint) {
  const Grid g(7, 4);
  // B starts at t = 3.6 at (3, 2.5); before that it sits there. A runs along
  // y = 2 at speed 2 from t = 0.25 and passes it at t = 1.75.
  const std::vector<Trajectory> t = {traj({{0.25, 0, 2}, {2.25, 4, 2}}),
                                     traj({{3.6, 3, 2.5}, {5.6, 3, 0.5}})};
  const ValidationReport rep = run(g, t);
  ASSERT_EQ(rep.conflicts.size(), 1u);
  const double expected = (3.5 - std::sqrt(kContact * kContact - 0.25)) / 2.0;
  EXPECT_NEAR(rep.conflicts[0].first_contact, expected, 1e-12);
  EXPECT_NEAR(rep.conflicts[0].min_clearance, 0.5 - 2 * kR, 1e-12);
  EXPECT_NEAR(rep.conflicts[0].min_time, 1.75, 1e-12);

  // And the other way round: a later agent's start cell crossed early.
  const std::vector<Trajectory> u = {traj({{5, 3, 2}, {6, 3, 3}}), traj({{0, 0, 2}, {4, 6, 2}})};
  const ValidationReport rep2 = run(g, u);
  ASSERT_EQ(rep2.conflicts.size(), 1u);
  EXPECT_NEAR(rep2.conflicts[0].first_contact, (3.0 - kContact) / 1.5, 1e-12);
}

TEST(Validator, ZeroVelocityPieces) {
  const Grid g(6, 4);
  // A waits at (2,1) until t = 3; B passes 0.6 below.
  const std::vector<Trajectory> t = {traj({{0, 2, 1}, {3, 2, 1}, {4, 3, 1}}),
                                     traj({{0, 0, 1.6}, {2, 4, 1.6}})};
  const ValidationReport rep = run(g, t);
  ASSERT_EQ(rep.conflicts.size(), 1u);
  EXPECT_NEAR(rep.conflicts[0].first_contact, (2.0 - std::sqrt(kContact * kContact - 0.36)) / 2.0,
              1e-12);
  EXPECT_NEAR(rep.conflicts[0].min_clearance, 0.6 - 2 * kR, 1e-12);

  // Moving in parallel at the same velocity: the relative velocity is zero.
  const std::vector<Trajectory> close = {traj({{0, 0, 1}, {4, 4, 1}}),
                                         traj({{0, 0, 1.69}, {4, 4, 1.69}})};
  const ValidationReport rc = run(g, close);
  ASSERT_EQ(rc.conflicts.size(), 1u);
  EXPECT_NEAR(rc.conflicts[0].first_contact, 0.0, 1e-12);
  EXPECT_NEAR(rc.conflicts[0].min_clearance, -0.01, 1e-9);
  const std::vector<Trajectory> apart = {close[0], traj({{0, 0, 1.71}, {4, 4, 1.71}})};
  const ValidationReport ra = run(g, apart);
  EXPECT_TRUE(ra.ok());
  EXPECT_GE(ra.min_pair_clearance, 0.01 - 1e-9);

  // Two single-waypoint agents overlapping: contact from the earlier start.
  const std::vector<Trajectory> still = {traj({{5, 1, 1}}), traj({{2, 1.5, 1}})};
  const ValidationReport rs = run(g, still);
  ASSERT_EQ(rs.conflicts.size(), 1u);
  EXPECT_NEAR(rs.conflicts[0].first_contact, 2.0, 1e-12);
  EXPECT_NEAR(rs.conflicts[0].min_clearance, 0.5 - 2 * kR, 1e-12);
}

TEST(Validator, TouchingAtExactlyRIsNoConflict) {
  const Grid g(7, 4);
  const Trajectory a = traj({{0, 1, 1}, {4, 5, 1}});
  for (const double gap : {2 * kR, 2 * kR - 0.5e-6}) {
    const std::vector<Trajectory> t = {a, traj({{0, 3, 1 + gap}})};
    const ValidationReport rep = run(g, t);
    EXPECT_TRUE(rep.conflicts.empty()) << gap;
    EXPECT_FALSE(check_pair(t[0], t[1], kR, kR).has_value()) << gap;
    EXPECT_NEAR(rep.min_pair_clearance, gap - 2 * kR, 1e-12);
  }
  const std::vector<Trajectory> t = {a, traj({{0, 3, 1 + 2 * kR - 2e-6}})};
  const ValidationReport rep = run(g, t);
  ASSERT_EQ(rep.conflicts.size(), 1u);
  EXPECT_NEAR(rep.conflicts[0].min_time, 2.0, 1e-9);
  // Static disks touching.
  EXPECT_TRUE(run(g, {traj({{0, 1, 1}}), traj({{0, 1.7, 1}})}).conflicts.empty());
  EXPECT_EQ(run(g, {traj({{0, 1, 1}}), traj({{0, 1.69, 1}})}).conflicts.size(), 1u);
}

TEST(Validator, VeryLongTimeSpan) {
  // Millions of time units (windows longer than one unit): B overtakes the
  // waiting A at t = 1.5e6.
  const Grid g(11, 3);
  const std::vector<Trajectory> t = {traj({{0, 5, 1}, {3e6, 5, 1.2}}),
                                     traj({{0, 0, 1}, {3e6, 10, 1}})};
  const ValidationReport rep = run(g, t);
  ASSERT_EQ(rep.conflicts.size(), 1u);
  const auto c = check_pair(t[0], t[1], kR, kR);
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(rep.conflicts[0].first_contact, c->first_contact, 1e-6);
  EXPECT_NEAR(rep.conflicts[0].min_clearance, c->min_clearance, 1e-9);
  // With s = t / 3e6: |w|^2 = (5 - 10 s)^2 + (0.2 s)^2.
  const double R2 = kContact * kContact;
  const double s = (100.0 - std::sqrt(1e4 - 4.0 * 100.04 * (25.0 - R2))) / 200.08;
  EXPECT_NEAR(rep.conflicts[0].first_contact, 3e6 * s, 1e-4);
}

TEST(Validator, DifferentRadiiUseTheirSum) {
  const Grid g(7, 4);
  // Closest approach 0.75: safe at 0.35 + 0.35, a conflict at 0.35 + 0.45.
  const std::vector<Trajectory> t = {traj({{0, 1, 1}, {4, 5, 1}}), traj({{0, 3, 1.75}})};
  EXPECT_TRUE(validate(g, t, {0.35, 0.35}).ok());
  const ValidationReport rep = validate(g, t, {0.35, 0.45});
  ASSERT_EQ(rep.conflicts.size(), 1u);
  EXPECT_NEAR(rep.conflicts[0].min_clearance, 0.75 - 0.8, 1e-12);
}

// -------------------------------------------------------------- obstacles

TEST(ValidatorObstacles, DiagonalCuttingABlockedCornerIsCaught) {
  Grid g(7, 4);
  g.set_blocked(2, 1, true);
  // (1,1) -> (2,2) passes the corner (1.5, 1.5) of the blocked cell (2,1).
  const ValidationReport rep = run(g, {traj({{0, 1, 1}, {1, 2, 2}})});
  ASSERT_EQ(rep.obstacles.size(), 1u);
  EXPECT_EQ(rep.obstacles[0].agent, 0);
  EXPECT_EQ(rep.obstacles[0].cell, (Cell{2, 1}));
  EXPECT_NEAR(rep.obstacles[0].clearance, -kR, 1e-12);
  EXPECT_NEAR(rep.obstacles[0].time, 0.0, 1e-12);
  // The mirrored diagonal (2,2) -> (3,1) passes the other corner and is caught too;
  // (3,2) -> (4,1) on the far side is legal and clear.
  EXPECT_EQ(run(g, {traj({{0, 2, 2}, {1, 3, 1}})}).obstacles.size(), 1u);
  EXPECT_TRUE(run(g, {traj({{0, 3, 2}, {1, 4, 1}})}).ok());
}

TEST(ValidatorObstacles, NonSquareGridIsNotTransposed) {
  Grid g(7, 4);
  g.set_blocked(5, 1, true);
  // Along row 1 through (5,1): hit.
  const ValidationReport rep = run(g, {traj({{0, 3, 1}, {3, 6, 1}})});
  ASSERT_EQ(rep.obstacles.size(), 1u);
  EXPECT_EQ(rep.obstacles[0].cell, (Cell{5, 1}));
  // Along column 1 (where a transposed lookup would put the cell): clear.
  EXPECT_TRUE(run(g, {traj({{0, 1, 0}, {3, 1, 3}})}).ok());
  Grid h(7, 6);
  h.set_blocked(5, 1, true);
  EXPECT_TRUE(run(h, {traj({{0, 1, 3}, {2, 1, 5}})}).ok());  // through (1,5)
  ASSERT_EQ(run(h, {traj({{0, 5, 3}, {2, 5, 0}})}).obstacles.size(), 1u);
  EXPECT_EQ(run(h, {traj({{0, 5, 3}, {2, 5, 0}})}).obstacles[0].cell, (Cell{5, 1}));
}

TEST(ValidatorObstacles, BorderOfTheMap) {
  const Grid g(7, 4);
  // Row 0 has 0.5 to the border: clear at 0.35 and at 0.45.
  EXPECT_TRUE(run(g, {traj({{0, 0, 0}, {6, 6, 0}})}, 0.45).ok());
  // 0.3 from the top border.
  const ValidationReport top = run(g, {traj({{0, 1, 0}, {1, 2, -0.2}})});
  ASSERT_EQ(top.obstacles.size(), 1u);
  EXPECT_EQ(top.obstacles[0].cell, (Cell{-1, -1}));
  EXPECT_NEAR(top.obstacles[0].clearance, 0.3 - kR, 1e-12);
  // 0.36 from the bottom border: clear at 0.35, not at 0.45.
  const std::vector<Trajectory> low = {traj({{0, 1, 3.14}, {2, 5, 3.14}})};
  EXPECT_TRUE(run(g, low, 0.35).ok());
  const ValidationReport wide = run(g, low, 0.45);
  ASSERT_EQ(wide.obstacles.size(), 1u);
  EXPECT_EQ(wide.obstacles[0].cell, (Cell{-1, -1}));
  EXPECT_NEAR(wide.obstacles[0].clearance, 0.36 - 0.45, 1e-9);
  // Right border, x = 6.2.
  EXPECT_EQ(run(g, {traj({{0, 6.2, 1}})}).obstacles.size(), 1u);
}

TEST(ValidatorObstacles, RadiusDecidesANearMiss) {
  Grid g(7, 4);
  g.set_blocked(3, 1, true);
  // Row y = 1.9 passes 0.4 below the cell (3,1), which covers y in [0.5, 1.5].
  const std::vector<Trajectory> t = {traj({{0, 0, 1.9}, {6, 6, 1.9}})};
  EXPECT_TRUE(run(g, t, 0.35).ok());
  const ValidationReport rep = run(g, t, 0.45);
  ASSERT_EQ(rep.obstacles.size(), 1u);
  EXPECT_EQ(rep.obstacles[0].cell, (Cell{3, 1}));
  EXPECT_NEAR(rep.obstacles[0].clearance, 0.4 - 0.45, 1e-9);
}

TEST(ValidatorObstacles, FirstOffendingPiecePerAgentSortedByTime) {
  Grid g(8, 5);
  g.set_blocked(4, 2, true);
  const std::vector<Trajectory> t = {
      // Safe pieces, then one into (4,2) starting at t = 5, then another.
      traj({{0, 1, 1}, {5, 2, 2}, {6, 4, 2}, {7, 4, 2.5}}),
      // Into (4,2) from t = 2.
      traj({{0, 6, 4}, {2, 6, 3}, {3, 4.5, 2.5}}), traj({{0, 0, 4}, {3, 2, 4}})};
  const ValidationReport rep = run(g, t);
  ASSERT_EQ(rep.obstacles.size(), 2u);
  EXPECT_EQ(rep.obstacles[0].agent, 1);
  EXPECT_NEAR(rep.obstacles[0].time, 2.0, 1e-12);
  EXPECT_EQ(rep.obstacles[1].agent, 0);
  EXPECT_NEAR(rep.obstacles[1].time, 5.0, 1e-12);
  EXPECT_EQ(rep.obstacles[1].cell, (Cell{4, 2}));
  // A single waypoint inside a blocked cell.
  const ValidationReport one = run(g, {traj({{0, 4, 2}})});
  ASSERT_EQ(one.obstacles.size(), 1u);
  EXPECT_NEAR(one.obstacles[0].clearance, -kR, 1e-12);
}

// ---------------------------------------------------------- input, options

TEST(Validator, MalformedTrajectoriesAreReportedAndSkipped) {
  const Grid g(6, 3);
  const double nan = std::nan("");
  const std::vector<Trajectory> t = {
      Trajectory{},                     // empty
      traj({{0, 1, 1}, {0, 2, 1}}),     // equal times
      traj({{1, 1, 1}, {0.5, 2, 1}}),   // decreasing
      traj({{0, nan, 1}, {1, 2, 1}}),   // not finite
      traj({{0, 1, 1}, {1, 2, 1}}),     // good, overlaps the malformed ones
      traj({{0, 40, 1}, {1, 40, 2}})};  // well formed, outside the map
  const ValidationReport rep = run(g, t);
  EXPECT_EQ(rep.malformed, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_TRUE(rep.conflicts.empty());
  ASSERT_EQ(rep.obstacles.size(), 1u);
  EXPECT_EQ(rep.obstacles[0].agent, 5);
  EXPECT_FALSE(rep.ok());
  EXPECT_TRUE(run(g, {t[4]}).ok());
  try {
    (void)check_pair(t[0], t[4], kR, kR);
    FAIL() << "check_pair accepted an empty trajectory";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Code::InputError);
  }
  EXPECT_THROW((void)check_pair(t[4], t[2], kR, kR), Error);
}

TEST(Validator, RadiiMustMatchTrajectories) {
  const Grid g(4, 3);
  try {
    (void)validate(g, {traj({{0, 1, 1}})}, {});
    FAIL() << "validate accepted missing radii";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Code::InputError);
  }
  EXPECT_THROW((void)validate(g, {traj({{0, 1, 1}})}, {-0.1}), Error);
}

TEST(Validator, OptionsSelectChecks) {
  Grid g(6, 3);
  g.set_blocked(3, 1, true);
  const std::vector<Trajectory> t = {traj({{0, 1, 1}, {2, 3, 1}}), traj({{0, 1.5, 1}})};
  const ValidationReport all = run(g, t);
  EXPECT_EQ(all.conflicts.size(), 1u);
  EXPECT_EQ(all.obstacles.size(), 1u);
  ValidatorOptions no_pairs;
  no_pairs.check_pairs = false;
  const ValidationReport o = run(g, t, kR, no_pairs);
  EXPECT_TRUE(o.conflicts.empty());
  EXPECT_EQ(o.obstacles.size(), 1u);
  ValidatorOptions no_obstacles;
  no_obstacles.check_obstacles = false;
  const ValidationReport p = run(g, t, kR, no_obstacles);
  EXPECT_EQ(p.conflicts.size(), 1u);
  EXPECT_TRUE(p.obstacles.empty());
  // Nobody near anybody: no candidate pair, clearance +inf.
  const ValidationReport far = run(Grid(30, 5), {traj({{0, 1, 1}}), traj({{0, 25, 3}})});
  EXPECT_TRUE(far.ok());
  EXPECT_TRUE(std::isinf(far.min_pair_clearance));
  EXPECT_TRUE(run(g, {}).ok());
}

// ------------------------------------------------------- lanes and deadline

namespace lanes_cases {

// An 11 x 5 map whose rows 1 and 3 are one-wide corridors (x = 2..8), with
// open columns 0-1 and 9-10 joining them.
Grid corridors() {
  Grid g(11, 5);
  for (int x = 2; x <= 8; ++x)
    for (int y : {0, 2, 4}) g.set_blocked(x, y, true);
  return g;
}

}  // namespace lanes_cases

TEST(ValidatorLanes, AMoveAgainstALaneIsAViolation) {
  const Grid g = lanes_cases::corridors();
  // Bands of one row: row 1 is westbound (odd), row 3 westbound too; rows
  // 0, 2, 4 eastbound. Corridor by corridor: row 1 eastbound, row 3 westbound.
  const Trajectory east_in_row_1 = traj({{0, 1, 1}, {1, 2, 1}, {2, 3, 1}});
  const Trajectory west_in_row_3 = traj({{0, 6, 3}, {3, 3, 3}});  // one long piece
  ValidatorOptions bands;
  bands.lanes = Lanes{1, 1};
  ValidationReport rep = run(g, {east_in_row_1, west_in_row_3}, kR, bands);
  ASSERT_EQ(rep.lanes.size(), 1u);
  EXPECT_EQ(rep.lanes[0].agent, 0);
  EXPECT_EQ(rep.lanes[0].cell, (Cell{2, 1}));
  EXPECT_DOUBLE_EQ(rep.lanes[0].time, 0.0);
  EXPECT_FALSE(rep.ok());

  ValidatorOptions alternate;
  alternate.lanes = Lanes::of(true, 0, 0);  // numbered for the grid by validate()
  rep = run(g, {east_in_row_1, west_in_row_3}, kR, alternate);
  EXPECT_TRUE(rep.ok()) << rep.lanes.size();
  // The same moves backwards go against both lanes.
  const Trajectory west_in_row_1 = traj({{0, 4, 1}, {2, 2, 1}});
  const Trajectory east_in_row_3 = traj({{0, 3, 3}, {1, 4, 3}});
  rep = run(g, {west_in_row_1, east_in_row_3}, kR, alternate);
  ASSERT_EQ(rep.lanes.size(), 2u);
  EXPECT_EQ(rep.lanes[1].cell.y, 3);
  // Without lanes nothing is checked; moves in the open columns are free.
  EXPECT_TRUE(run(g, {west_in_row_1, east_in_row_3}).ok());
  const Trajectory up_column_0 = traj({{0, 0, 4}, {4, 0, 0}});
  EXPECT_TRUE(run(g, {up_column_0}, kR, alternate).ok());
}

TEST(ValidatorLanes, RowsOnlyLanesLeaveColumnsTwoWay) {
  // A 5 x 9 map with one-wide columns 1 and 3 (y = 1..7).
  Grid g(5, 9);
  for (int y = 1; y <= 7; ++y)
    for (int x : {0, 2, 4}) g.set_blocked(x, y, true);
  const Trajectory north_in_column_1 = traj({{0, 1, 5}, {2, 1, 3}});  // column 1: northbound by bands of 1
  ValidatorOptions columns;
  columns.lanes = Lanes{0, 1};
  EXPECT_TRUE(columns.lanes.on());
  EXPECT_EQ(run(g, {north_in_column_1}, kR, columns).lanes.size(), 0u);
  const Trajectory south_in_column_1 = traj({{0, 1, 3}, {2, 1, 5}});
  EXPECT_EQ(run(g, {south_in_column_1}, kR, columns).lanes.size(), 1u);
  ValidatorOptions rows;
  rows.lanes = Lanes{1, 0};
  EXPECT_TRUE(run(g, {south_in_column_1}, kR, rows).ok());
}

TEST(ValidatorDeadline, AnExpiredDeadlineOrARaisedFlagStopsIt) {
  const Grid g(7, 3);
  const std::vector<Trajectory> t = {traj({{0, 0, 0}, {1, 1, 0}}), traj({{0, 6, 2}, {1, 5, 2}})};
  ValidatorOptions o;
  o.deadline = Deadline(Deadline::Clock::now() - std::chrono::seconds(1));
  try {
    run(g, t, kR, o);
    ADD_FAILURE() << "validate() finished past its deadline";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Code::Timeout) << e.what();
  }
  std::atomic<bool> cancel{true};
  o.deadline = Deadline::in_seconds(60, &cancel);
  try {
    run(g, t, kR, o);
    ADD_FAILURE() << "validate() ignored the cancel flag";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Code::Cancelled) << e.what();
  }
  cancel = false;
  EXPECT_TRUE(run(g, t, kR, o).ok());
}

}  // namespace
}  // namespace taut
