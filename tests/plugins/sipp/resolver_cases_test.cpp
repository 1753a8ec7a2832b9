// The resolver on constructed conflicts: diagonal crossing, head-on in a
// corridor, perpendicular following, a conflict next to a wall (all on
// non-square maps), and the fallback to raw moves under a zero budget.
#include <gtest/gtest.h>

#include "sipp_resolver.hpp"
#include "taut/core/validator.hpp"
#include "taut/testing/resolver_contract.hpp"

namespace taut::sipp {
namespace {

using taut::testing::ResolverCase;

using taut::testing::plan_from_paths;
using taut::testing::query_for_plan;
using taut::testing::radii_of;

// A: east along row 2 to (12, 2). B waits at (4, 0), comes down behind A and
// follows it along row 2 to (6, 2), then turns south to (6, 5). B's first
// chord cuts the corner into A's path.
ResolverCase perpendicular_following_case() {
  ResolverCase c;
  c.name = "perpendicular_following";
  c.grid = Grid(13, 7);
  std::vector<Cell> a, b{{4, 0}, {4, 0}, {4, 0}, {4, 0}, {4, 0}};
  for (int x = 0; x <= 12; ++x) a.push_back({x, 2});
  b.insert(b.end(), {{4, 1}, {4, 2}, {5, 2}, {6, 2}, {6, 3}, {6, 4}, {6, 5}});
  c.raw = plan_from_paths(c.grid, {a, b});
  c.query = query_for_plan(c.raw);
  c.input = {Trajectory{{{0, 0, 2}, {12, 12, 2}}}, Trajectory{{{0, 4, 0}, {8, 6, 2}, {11, 6, 5}}}};
  return c;
}

// A wall hangs from the top at column 4 (rows 0-2). A goes east along row 3,
// just under the wall's end; B comes from the left of the wall, rounds its
// end behind A and goes up the right side. B's first chord meets A at the
// wall's end.
ResolverCase wall_case() {
  ResolverCase c;
  c.name = "next_to_a_wall";
  c.grid = Grid(10, 6);
  for (int y = 0; y <= 2; ++y) c.grid.set_blocked(4, y, true);
  const std::vector<Cell> a{{0, 3}, {0, 3}, {1, 3}, {2, 3}, {3, 3}, {4, 3},
                            {5, 3}, {6, 3}, {7, 3}, {8, 3}, {9, 3}};
  const std::vector<Cell> b{{2, 0}, {2, 1}, {3, 2}, {3, 2}, {3, 2}, {3, 3},
                            {4, 3}, {5, 3}, {5, 2}, {6, 1}, {7, 0}};
  c.raw = plan_from_paths(c.grid, {a, b});
  c.query = query_for_plan(c.raw);
  c.input = {Trajectory{{{0, 0, 3}, {1, 0, 3}, {10, 9, 3}}},
             Trajectory{{{0, 2, 0}, {5, 3, 3}, {7, 5, 3}, {10, 7, 0}}}};
  return c;
}

struct Outcome {
  Status status;
  std::vector<Trajectory> out;
  Stats stats;
};

// No wall-clock budgets unless `params` sets one: SIPP is bounded by its
// expansion budgets alone, so outcomes do not depend on the machine's speed.
Outcome resolve(const ResolverCase& c, const std::string& params = "") {
  std::string toml = params;
  if (toml.find("time_budget") == std::string::npos) toml += "\ntime_budget = inf\ntotal_time_budget = inf\n";
  SippResolver r;
  EXPECT_TRUE(r.configure(Params::from_toml(toml)).ok());
  Outcome run{{}, c.input, {}};
  run.status = r.resolve(c.problem(), c.raw, run.out, run.stats, Deadline::never());
  return run;
}

void expect_preconditions(const ResolverCase& c) {
  const auto rr = radii_of(c.query);
  ASSERT_TRUE(validate(c.grid, to_trajectories(c.grid, c.raw), rr).ok()) << c.name << ": raw collides";
  const auto v = validate(c.grid, c.input, rr);
  ASSERT_TRUE(v.obstacles.empty()) << c.name << ": input hits the map";
  ASSERT_FALSE(v.conflicts.empty()) << c.name << ": input does not collide";
}

void expect_fixed_by_sipp(const ResolverCase& c) {
  expect_preconditions(c);
  const Outcome run = resolve(c);
  ASSERT_TRUE(run.status.ok()) << run.status.describe();
  EXPECT_TRUE(validate(c.grid, run.out, radii_of(c.query)).ok()) << c.name;
  EXPECT_GE(run.stats.at("conflicts_found"), 1.0);
  EXPECT_GE(run.stats.at("resolved_by_sipp"), 1.0) << c.name;
  EXPECT_EQ(run.stats.at("reverted"), 0.0) << c.name;
  EXPECT_EQ(run.stats.at("conflicts_remaining"), 0.0);
  // The agents that were replanned left the smoothed input somewhere; SIPP
  // moves only along grid moves, so their new pieces stay inside the map.
  for (const Trajectory& t : run.out) EXPECT_LE(t.max_speed(), std::sqrt(2.0) + 1e-9);
}

TEST(SippResolver, DiagonalCrossing) { expect_fixed_by_sipp(taut::testing::diagonal_crossing_case()); }
TEST(SippResolver, HeadOnInACorridor) { expect_fixed_by_sipp(taut::testing::head_on_case()); }
TEST(SippResolver, PerpendicularFollowing) { expect_fixed_by_sipp(perpendicular_following_case()); }
TEST(SippResolver, ConflictNextToAWall) { expect_fixed_by_sipp(wall_case()); }

TEST(SippResolver, KeepsTheHigherPriorityAgentAndRejoinsOnTime) {
  // At the contact A has about 7 cells left and B about 4: A keeps its
  // trajectory; B is replanned from its start and rejoins its own trajectory
  // at a later anchor, so its last chord (6,2)@8 -> (6,5)@11 is untouched.
  const ResolverCase c = perpendicular_following_case();
  expect_preconditions(c);
  const Outcome run = resolve(c);
  ASSERT_TRUE(run.status.ok());
  ASSERT_EQ(run.out[0].waypoints.size(), c.input[0].waypoints.size());
  for (std::size_t k = 0; k < c.input[0].waypoints.size(); ++k) {
    EXPECT_EQ(run.out[0].waypoints[k].t, c.input[0].waypoints[k].t);
    EXPECT_EQ(run.out[0].waypoints[k].x, c.input[0].waypoints[k].x);
    EXPECT_EQ(run.out[0].waypoints[k].y, c.input[0].waypoints[k].y);
  }
  EXPECT_TRUE(validate(c.grid, run.out, radii_of(c.query)).ok());
  for (double t = 8.0; t <= 12.0; t += 0.125)
    EXPECT_LT((run.out[1].at(t) - c.input[1].at(t)).norm(), 1e-9) << "t " << t;
  // Before the rejoin B is on a new path: somewhere neither its smoothed
  // input nor its raw moves (a revert to raw would be one or the other).
  const Trajectory raw_b = to_trajectories(c.grid, c.raw)[1];
  double off_both = 0.0;
  for (double t = 0.0; t < 8.0; t += 0.125)
    off_both = std::max(off_both, std::min((run.out[1].at(t) - c.input[1].at(t)).norm(),
                                           (run.out[1].at(t) - raw_b.at(t)).norm()));
  EXPECT_GT(off_both, 0.1);
}

TEST(SippResolver, ZeroBudgetFallsBackToRawMoves) {
  for (const ResolverCase& c : {taut::testing::diagonal_crossing_case(), wall_case(),
                                taut::testing::random_case(23, 14, 16, 1)}) {
    expect_preconditions(c);
    const Outcome run = resolve(c, "time_budget = 0.0");
    ASSERT_TRUE(run.status.ok()) << run.status.describe();
    EXPECT_TRUE(validate(c.grid, run.out, radii_of(c.query)).ok()) << c.name;
    EXPECT_GT(run.stats.at("reverted"), 0.0) << c.name;
    EXPECT_EQ(run.stats.at("resolved_by_sipp"), 0.0) << c.name;
    EXPECT_EQ(run.stats.at("sipp_searches"), 0.0) << c.name;
    EXPECT_EQ(run.stats.at("conflicts_remaining"), 0.0) << c.name;
  }
}

TEST(SippResolver, RevertedStretchesAreRawMoves) {
  // With no search, every repaired stretch is the raw plan; the rest is the
  // smoothed input. So at every time each agent is where its input or its raw
  // plan puts it.
  const ResolverCase c = taut::testing::random_case(23, 14, 16, 1);
  const Outcome run = resolve(c, "time_budget = 0.0");
  const auto raw = to_trajectories(c.grid, c.raw);
  for (std::size_t i = 0; i < run.out.size(); ++i)
    for (double t = 0.0; t <= run.out[i].end_time() + 1.0; t += 0.1) {
      const Vec2 p = run.out[i].at(t);
      EXPECT_TRUE((p - c.input[i].at(t)).norm() < 1e-9 || (p - raw[i].at(t)).norm() < 1e-9)
          << "agent " << i << " t " << t;
    }
}

TEST(SippResolver, MostRandomConflictsAreFixedBySipp) {
  // Naive pulls collide a lot; SIPP should fix the large majority.
  const ResolverCase c = taut::testing::random_case(40, 27, 40, 3);
  expect_preconditions(c);
  const Outcome run = resolve(c);
  ASSERT_TRUE(run.status.ok()) << run.status.describe();
  EXPECT_TRUE(validate(c.grid, run.out, radii_of(c.query)).ok());
  const double sipp = run.stats.at("resolved_by_sipp"), rev = run.stats.at("reverted");
  EXPECT_GE(sipp, 0.8 * (sipp + rev)) << sipp << " by SIPP, " << rev << " reverted";
}

// A stands still at (4, 2), held (Query::held); B's raw moves bend around it,
// its smoothed chord runs straight through A's cell. A has no path left after
// the contact, so by length it would be the one replanned: held, it keeps its
// place and B is repaired instead, with or without try_both.
TEST(SippResolver, NeverReplansAHeldAgent) {
  ResolverCase c;
  c.name = "held_agent_in_the_way";
  c.grid = Grid(9, 5);
  const std::vector<Cell> a(9, Cell{4, 2});
  const std::vector<Cell> b{{0, 2}, {1, 2}, {2, 2}, {3, 1}, {4, 1}, {5, 1}, {6, 2}, {7, 2}, {8, 2}};
  c.raw = plan_from_paths(c.grid, {a, b});
  c.query = query_for_plan(c.raw);
  c.query.held = {1, 0};
  c.input = {Trajectory{{{0, 4, 2}, {8, 4, 2}}}, Trajectory{{{0, 0, 2}, {8, 8, 2}}}};
  expect_preconditions(c);
  for (const std::string params : {"", "try_both = false"}) {
    const Outcome run = resolve(c, params);
    ASSERT_TRUE(run.status.ok()) << run.status.describe();
    EXPECT_TRUE(validate(c.grid, run.out, radii_of(c.query)).ok()) << params;
    for (const Waypoint& w : run.out[0].waypoints) {
      EXPECT_EQ(w.x, 4.0) << params << " t " << w.t;
      EXPECT_EQ(w.y, 2.0) << params << " t " << w.t;
    }
    EXPECT_GE(run.stats.at("conflicts_found"), 1.0);
  }
}

TEST(SippResolver, RejectsBadParameters) {
  SippResolver r;
  EXPECT_THROW(r.configure(Params::from_toml("time_budget = -1.0")), Error);
  EXPECT_THROW(r.configure(Params::from_toml("connectivity = 6")), Error);
  EXPECT_THROW(r.configure(Params::from_toml("diagonal_duration = 2.0")), Error);
  EXPECT_THROW(r.configure(Params::from_toml("max_expansions = 0")), Error);
  // 2^32 + 8 would be 8 as a 32-bit int: checked before it is narrowed.
  for (const std::string key : {"max_expansions", "connectivity", "max_rejoins", "start_anchors",
                                "max_pair_attempts", "corridor"})
    EXPECT_THROW(r.configure(Params::from_toml(key + " = 4294967304")), Error) << key;
  const Params p = Params::from_toml("time_budget = 0.25\nmax_rejoins = 4");
  EXPECT_TRUE(r.configure(p).ok());
  EXPECT_DOUBLE_EQ(r.options().time_budget, 0.25);
  EXPECT_EQ(r.options().max_rejoins, 4);
  EXPECT_TRUE(p.unread_keys().empty());
}

TEST(SippResolver, MalformedOrWallHittingInputGoesBackToRaw) {
  ResolverCase c = wall_case();
  // Agent 1 cuts straight through the wall.
  c.input[1] = Trajectory{{{0, 2, 0}, {10, 7, 0}}};
  const Outcome run = resolve(c);
  ASSERT_TRUE(run.status.ok()) << run.status.describe();
  EXPECT_TRUE(validate(c.grid, run.out, radii_of(c.query)).ok());
  EXPECT_EQ(run.stats.at("obstacle_reverts"), 1.0);
}

}  // namespace
}  // namespace taut::sipp
