// Anchors, raw stretches and splicing on a non-square grid.
#include <gtest/gtest.h>

#include "stretch.hpp"

namespace taut::sipp {
namespace {

// One agent on a 9 x 4 grid: east along row 1 with a wait at (2, 1).
struct Fixture {
  Grid grid{9, 4};
  DiscretePlan raw;
  Fixture() {
    const std::vector<Cell> cells{{0, 1}, {1, 1}, {2, 1}, {2, 1}, {2, 1}, {3, 2}, {4, 2}, {5, 2}};
    for (const Cell& c : cells) raw.configs.push_back({grid.id(c)});
  }
};

TEST(RawPath, WaypointsKeepOneRestingPiecePerWait) {
  Fixture f;
  const RawPath rp(f.grid, f.raw, 0, 10.0);
  EXPECT_EQ(rp.steps(), 7);
  EXPECT_EQ(rp.last_move(), 7);
  const auto w = rp.waypoints(1, 6);
  // (1,1)@11 (2,1)@12 (2,1)@14 (3,2)@15 (4,2)@16
  ASSERT_EQ(w.size(), 5u);
  EXPECT_DOUBLE_EQ(w[1].t, 12.0);
  EXPECT_DOUBLE_EQ(w[2].t, 14.0);
  EXPECT_DOUBLE_EQ(w[2].x, 2.0);
  EXPECT_DOUBLE_EQ(w[3].y, 2.0);
  EXPECT_DOUBLE_EQ(w.back().t, 16.0);
  // The whole raw path equals the framework's conversion.
  const auto whole = rp.whole();
  const auto ref = to_trajectories(f.grid, f.raw, 10.0)[0];
  ASSERT_EQ(whole.waypoints.size(), ref.waypoints.size());
  for (std::size_t k = 0; k < ref.waypoints.size(); ++k) {
    EXPECT_DOUBLE_EQ(whole.waypoints[k].t, ref.waypoints[k].t);
    EXPECT_DOUBLE_EQ(whole.waypoints[k].x, ref.waypoints[k].x);
    EXPECT_DOUBLE_EQ(whole.waypoints[k].y, ref.waypoints[k].y);
  }
}

TEST(RawPath, AnchorsAreWhereTheTrajectoryMeetsTheRawPlanOnTime) {
  Fixture f;
  const RawPath rp(f.grid, f.raw, 0, 0.0);
  // Pulled: (0,1)@0 -> (2,1)@4 (slow), then (2,1)@4 -> (5,2)@7 (a chord).
  const Trajectory tr{{{0, 0, 1}, {4, 2, 1}, {7, 5, 2}}};
  // t=2 is at x=1 (raw: (2,1)); t=4 at (2,1) (raw (2,1)); t=7 at (5,2).
  EXPECT_EQ(rp.anchors(tr), (std::vector<int>{0, 4, 7}));
  EXPECT_FALSE(rp.follows_at(tr, 0.5));
  EXPECT_FALSE(rp.follows_at(tr, 5.5));
  EXPECT_TRUE(rp.follows_at(tr, 8.0));    // resting at the goal, as the raw plan
  EXPECT_TRUE(rp.follows_at(tr, -1.0));   // before the start
  EXPECT_TRUE(rp.follows_at(rp.whole(), 3.5));
  EXPECT_TRUE(rp.follows_at(rp.whole(), 5.5));
}

TEST(Splice, ReplacesOnlyTheStretch) {
  Fixture f;
  const RawPath rp(f.grid, f.raw, 0, 0.0);
  Trajectory tr{{{0, 0, 1}, {4, 2, 1}, {7, 5, 2}}};
  // Back to raw moves between anchors 0 and 4.
  splice(tr, rp.waypoints(0, 4), 0.0, 4.0);
  ASSERT_EQ(tr.waypoints.size(), 5u);  // (0,1)@0 (1,1)@1 (2,1)@2 (2,1)@4 (5,2)@7
  EXPECT_DOUBLE_EQ(tr.waypoints[3].t, 4.0);
  EXPECT_DOUBLE_EQ(tr.waypoints[4].t, 7.0);
  EXPECT_TRUE(rp.follows_at(tr, 0.5));
  EXPECT_TRUE(rp.follows_at(tr, 3.5));
  EXPECT_FALSE(rp.follows_at(tr, 5.5));
  // To the end: the trajectory now ends with the raw plan.
  splice(tr, rp.waypoints(4, -1), 4.0, kForever);
  EXPECT_DOUBLE_EQ(tr.end_time(), 7.0);
  EXPECT_TRUE(rp.follows_at(tr, 5.5));
  for (double t = 0.0; t <= 8.0; t += 0.25) EXPECT_LT((tr.at(t) - rp.whole().at(t)).norm(), 1e-12);
}

TEST(Splice, MidSegmentAnchorKeepsTheRestOfTheChord) {
  // A chord that passes a raw cell on time mid-way: cutting there keeps the
  // other half of the chord exactly.
  Grid g(9, 4);
  DiscretePlan raw;
  for (int x = 0; x <= 4; ++x) raw.configs.push_back({g.id(x, 0)});
  const RawPath rp(g, raw, 0, 0.0);
  Trajectory tr{{{0, 0, 0}, {4, 4, 0}}};
  EXPECT_EQ(rp.anchors(tr), (std::vector<int>{0, 1, 2, 3, 4}));
  splice(tr, {{2, 2, 0}, {2.5, 2, 0}, {3, 3, 0}}, 2.0, 3.0);
  EXPECT_LT((tr.at(1.0) - Vec2(1, 0)).norm(), 1e-12);
  EXPECT_LT((tr.at(2.25) - Vec2(2, 0)).norm(), 1e-12);
  EXPECT_LT((tr.at(3.5) - Vec2(3.5, 0)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(tr.waypoints.front().t, 0.0);
  EXPECT_DOUBLE_EQ(tr.waypoints.back().t, 4.0);
}

TEST(StretchEnds, StartsGoBackRejoinsGoForward) {
  // 30 steps east along row 0 of a 40 x 3 grid; the trajectory follows the
  // raw plan exactly, so every step is an anchor.
  Grid g(40, 3);
  DiscretePlan raw;
  for (int x = 0; x <= 30; ++x) raw.configs.push_back({g.id(x, 0)});
  const RawPath rp(g, raw, 0, 0.0);
  const Trajectory tr = rp.whole();
  const StretchEnds e = stretch_ends(rp, tr, 12.5, 4, 6.0, 3);
  // Latest before 12.5 is 12, then <= 10, then <= 6, then <= -2 (none).
  EXPECT_EQ(e.starts, (std::vector<int>{12, 10, 6}));
  // Anchors 13..18 within the window, thinned to 3 evenly.
  EXPECT_EQ(e.rejoins, (std::vector<int>{13, 16, 18}));
  EXPECT_FALSE(e.to_end);  // the end (t = 30) is beyond the window
  const StretchEnds late = stretch_ends(rp, tr, 27.2, 1, 6.0, 12);
  EXPECT_EQ(late.starts, (std::vector<int>{27}));
  EXPECT_EQ(late.rejoins, (std::vector<int>{28, 29, 30}));
  EXPECT_TRUE(late.to_end);
}

TEST(StretchEnds, OnlyTheFarEndsOfALongChord) {
  // A chord from the start straight to the goal: the only anchors are 0 and 8.
  Grid g(9, 4);
  DiscretePlan raw;
  const std::vector<Cell> cells{{0, 1}, {1, 1}, {2, 1}, {2, 1}, {2, 1}, {3, 2}, {4, 2}, {5, 2}, {6, 2}};
  for (const Cell& c : cells) raw.configs.push_back({g.id(c)});
  const RawPath rp(g, raw, 0, 0.0);
  const Trajectory tr{{{0, 0, 1}, {8, 6, 2}}};
  const StretchEnds e = stretch_ends(rp, tr, 3.0, 4, 2.0, 12);
  EXPECT_EQ(e.starts, (std::vector<int>{0}));
  EXPECT_EQ(e.rejoins, (std::vector<int>{8}));  // beyond the window, but the first after it
  EXPECT_FALSE(e.to_end);
  EXPECT_TRUE(stretch_ends(rp, tr, 3.0, 4, 8.0, 12).to_end);
}

TEST(RemainingLength, CountsFromAnyTime) {
  const Trajectory tr{{{0, 0, 0}, {4, 4, 0}, {6, 4, 3}}};
  EXPECT_DOUBLE_EQ(remaining_length(tr, 0.0), 7.0);
  EXPECT_DOUBLE_EQ(remaining_length(tr, 2.0), 5.0);
  EXPECT_DOUBLE_EQ(remaining_length(tr, 10.0), 0.0);
}

}  // namespace
}  // namespace taut::sipp
