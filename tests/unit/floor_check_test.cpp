// The validator's check against a floor that changes: entering a closed cell,
// staying in one too long, moving while broken down. On a 9 x 4 map.
#include "taut/core/floor_check.hpp"

#include <gtest/gtest.h>

namespace taut {
namespace {

// A trajectory through cell centres, one cell per time unit from time 0.
Trajectory through(std::vector<Cell> cells) {
  Trajectory t;
  for (std::size_t k = 0; k < cells.size(); ++k) t.waypoints.push_back({double(k), double(cells[k].x), double(cells[k].y)});
  return t;
}

FloorEvent block(std::int64_t step, int x, int y, int w = 1, int h = 1) {
  FloorEvent e;
  e.kind = FloorEvent::Kind::Block;
  e.step = step;
  e.x = x, e.y = y, e.w = w, e.h = h;
  e.line = 7;
  return e;
}

FloorEvent unblock(std::int64_t step, int x, int y, int w = 1, int h = 1) {
  FloorEvent e = block(step, x, y, w, h);
  e.kind = FloorEvent::Kind::Unblock;
  return e;
}

const Grid kGrid(9, 4);
const std::vector<double> kRadius{0.35};

TEST(FloorCheck, EnteringAClosedCellIsCaught) {
  // Along row 2 from x = 0 to 8: cell (5, 2) closes at step 3, before the agent gets there at 5.
  const auto tr = through({{0, 2}, {1, 2}, {2, 2}, {3, 2}, {4, 2}, {5, 2}, {6, 2}, {7, 2}, {8, 2}});
  const auto v = check_floor(kGrid, {tr}, kRadius, {block(3, 5, 2)});
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].kind, FloorViolation::Kind::EnteredClosed);
  EXPECT_EQ(v[0].cell, (Cell{5, 2}));
  EXPECT_EQ(v[0].event_line, 7);
  EXPECT_DOUBLE_EQ(v[0].time, 4.0);  // the piece 4..5, in which the disk reaches the square
}

TEST(FloorCheck, PassingBeforeTheBlockOrAfterTheUnblockIsFine) {
  const auto tr = through({{0, 2}, {1, 2}, {2, 2}, {3, 2}, {4, 2}, {5, 2}, {6, 2}, {7, 2}, {8, 2}});
  EXPECT_TRUE(check_floor(kGrid, {tr}, kRadius, {block(7, 2, 2)}).empty());
  EXPECT_TRUE(check_floor(kGrid, {tr}, kRadius, {block(0, 6, 2), unblock(5, 6, 2)}).empty());
  // Closed again at 5: the agent enters (6, 2) at about 5.2.
  EXPECT_EQ(check_floor(kGrid, {tr}, kRadius, {block(0, 6, 0, 1, 4), unblock(3, 6, 0, 1, 4), block(5, 6, 2)}).size(),
            1u);
}

TEST(FloorCheck, NeighbouringAClosedCellIsNotEnteringIt) {
  // Row 1, beside the closed row 2 (the disk keeps 0.15 from it), on a map
  // where rows and columns are not interchangeable.
  const auto tr = through({{0, 1}, {1, 1}, {2, 1}, {3, 1}, {4, 1}});
  EXPECT_TRUE(check_floor(kGrid, {tr}, kRadius, {block(0, 0, 2, 9, 1)}).empty());
  // The same trajectory with rows for columns would cross row 2.
  const auto crossing = through({{1, 0}, {1, 1}, {1, 2}, {1, 3}});
  EXPECT_EQ(check_floor(kGrid, {crossing}, kRadius, {block(0, 0, 2, 9, 1)}).size(), 1u);
}

TEST(FloorCheck, AnAgentCaughtInsideMustLeaveInTime) {
  // Waits on (4, 1) until time 6, then leaves; the cell closes at 2.
  const auto tr = through({{4, 1}, {4, 1}, {4, 1}, {4, 1}, {4, 1}, {4, 1}, {4, 1}, {5, 1}, {6, 1}});
  FloorCheckOptions quick;
  quick.leave_within = 3.0;
  const auto v = check_floor(kGrid, {tr}, kRadius, {block(2, 4, 1)}, quick);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].kind, FloorViolation::Kind::StayedInClosed);
  FloorCheckOptions patient;
  patient.leave_within = 6.0;
  EXPECT_TRUE(check_floor(kGrid, {tr}, kRadius, {block(2, 4, 1)}, patient).empty());
}

TEST(FloorCheck, ACaughtAgentMayCrossTheCellsClosingWithItsOwnButNoLaterOnes) {
  // Column 4, rows 0..3, closes at 1 with the agent on (4, 1): it leaves
  // down the column, over (4, 2) and (4, 3), into row 3's (5, 3).
  const auto out = through({{4, 1}, {4, 1}, {4, 2}, {4, 3}, {5, 3}, {6, 3}});
  EXPECT_TRUE(check_floor(kGrid, {out}, kRadius, {block(1, 4, 0, 1, 4)}).empty());
  // (4, 3) closing later (at 2, after the agent was caught) is entered.
  const auto v = check_floor(kGrid, {out}, kRadius, {block(1, 4, 0, 1, 3), block(2, 4, 3)});
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].kind, FloorViolation::Kind::EnteredClosed);
  EXPECT_EQ(v[0].cell, (Cell{4, 3}));
}

TEST(FloorCheck, ABrokenDownAgentMustNotMove) {
  const auto tr = through({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}});
  FloorEvent fail;
  fail.kind = FloorEvent::Kind::Fail;
  fail.step = 2;
  fail.agent = 0;
  fail.duration = 1;
  FloorCheckOptions stop_at_once;
  stop_at_once.leave_within = 0.0;
  const auto v = check_floor(kGrid, {tr}, kRadius, {fail}, stop_at_once);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].kind, FloorViolation::Kind::MovedWhileDown);
  // Down at 1 for 3 steps, stopped within 1: it moves on to time 4, so it is caught.
  FloorCheckOptions one;
  one.leave_within = 1.0;
  fail.step = 1;
  fail.duration = 3;
  EXPECT_EQ(check_floor(kGrid, {tr}, kRadius, {fail}, one).size(), 1u);
  // Given the steps it was committed to (3), it may finish them.
  FloorCheckOptions committed;
  committed.leave_within = 3.0;
  EXPECT_TRUE(check_floor(kGrid, {tr}, kRadius, {fail}, committed).empty());
  // Down from 4 for good: it has stopped there.
  fail.step = 4;
  fail.duration = -1;
  EXPECT_TRUE(check_floor(kGrid, {tr}, kRadius, {fail}, stop_at_once).empty());
  EXPECT_TRUE(check_floor(kGrid, {tr}, kRadius, {fail}).empty());
}

TEST(FloorCheck, ASmoothedDiagonalPastAClosedCornerIsCaught) {
  // From (2, 1) to (3, 2) straight: the segment passes the shared corner of
  // (3, 1) and (2, 2), so a closed (3, 1) is entered.
  Trajectory tr;
  tr.waypoints = {{0.0, 2.0, 1.0}, {1.4, 3.0, 2.0}};
  EXPECT_EQ(check_floor(kGrid, {tr}, kRadius, {block(0, 3, 1)}).size(), 1u);
  EXPECT_TRUE(check_floor(kGrid, {tr}, kRadius, {block(0, 4, 1)}).empty());
}

}  // namespace
}  // namespace taut

namespace taut {
namespace {

TEST(FloorChecker, WindowByWindowFindsWhatTheWholeRunDoes) {
  // Two windows: 0..4 waits on (4, 1), 4..8 leaves late; (4, 1) closes at 2.
  const auto whole = through({{4, 1}, {4, 1}, {4, 1}, {4, 1}, {4, 1}, {4, 1}, {4, 1}, {5, 1}, {6, 1}});
  Trajectory first, second;
  first.waypoints.assign(whole.waypoints.begin(), whole.waypoints.begin() + 5);
  second.waypoints.assign(whole.waypoints.begin() + 4, whole.waypoints.end());
  FloorCheckOptions quick;
  quick.leave_within = 3.0;
  FloorChecker checker(kGrid, kRadius, {block(2, 4, 1)}, quick);
  checker.check({first}, 0.0, 4.0, false);
  EXPECT_TRUE(checker.violations().empty());  // still within its 3 steps at 4
  checker.check({second}, 4.0, 8.0, true);
  ASSERT_EQ(checker.violations().size(), 1u);
  EXPECT_EQ(checker.violations()[0].kind, FloorViolation::Kind::StayedInClosed);
  // A window that ends before a later closure does not rest into it; the last one does.
  const auto arrives = through({{4, 1}, {5, 1}, {6, 1}});
  FloorChecker later(kGrid, kRadius, {block(6, 6, 1)}, quick);
  later.check({arrives}, 0.0, 2.0, false);
  EXPECT_TRUE(later.violations().empty());
  FloorChecker last(kGrid, kRadius, {block(6, 6, 1)}, quick);
  last.check({arrives}, 0.0, 2.0, true);
  EXPECT_EQ(last.violations().size(), 1u);
}

}  // namespace
}  // namespace taut
