// The refiner (large neighbourhood search over LaCAM's first solution) and
// its space-time A*: refined plans are legal and collision-free for disks
// (the validator at the agents' radii), never cost more, and are the same
// for a seed; the single-agent search refuses a diagonal that crosses a
// neighbour's diagonal in a 2 x 2 block (no vertex or swap conflict), goes
// around an agent resting at its goal, and does not rest at its own goal
// before another agent has passed through it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "distance_table.hpp"
#include "grid_moves.hpp"
#include "move_table.hpp"
#include "occupancy_index.hpp"
#include "pibt8.hpp"
#include "pibt8_test_util.hpp"
#include "refiner.hpp"
#include "space_time_astar.hpp"
#include "taut/io/instance.hpp"
#include "taut/io/movingai.hpp"

namespace {

using namespace pibt8_test;
using taut::CellId;
using taut::Configuration;
using taut::pibt8::DistanceTable;
using taut::pibt8::GridMoves;
using taut::pibt8::MoveTable;
using taut::pibt8::OccupancyIndex;
using taut::pibt8::Pibt8Generator;
using taut::pibt8::Pibt8Options;
using taut::pibt8::SpaceTimeAstar;

Pibt8Options refine_options(int connectivity, std::int64_t iterations, std::int64_t seed = 0) {
  Pibt8Options opt;
  opt.connectivity = connectivity;
  opt.refine = true;
  opt.refine_iterations = iterations;
  opt.anytime_seconds = 0.0;  // the iteration budget alone ends it
  opt.seed = seed;
  opt.refine_group = 10;        // small groups and searches: a fast test
  opt.refine_expansions = 5000;
  return opt;
}

// The warehouse map is 161 x 63 (not square), with one-wide aisles.
struct RefinedRun {
  taut::DiscretePlan first, refined;
  taut::Stats first_stats, stats;
};
RefinedRun run(const taut::Grid& grid, const taut::Query& q, int connectivity,
               std::int64_t iterations, std::int64_t seed = 0) {
  RefinedRun r;
  Pibt8Options plain;
  plain.connectivity = connectivity;
  plain.seed = seed;
  EXPECT_TRUE(Pibt8Generator(plain)
                  .generate({grid, q}, r.first, taut::Deadline::never(), r.first_stats)
                  .ok());
  EXPECT_TRUE(Pibt8Generator(refine_options(connectivity, iterations, seed))
                  .generate({grid, q}, r.refined, taut::Deadline::never(), r.stats)
                  .ok());
  return r;
}

void expect_refined(const taut::Grid& grid, const taut::Query& q, int connectivity) {
  const RefinedRun r = run(grid, q, connectivity, 100);
  expect_valid_plan(grid, q, r.refined, connectivity);
  const std::int64_t before = plan_cost(grid, q, r.first), after = plan_cost(grid, q, r.refined);
  EXPECT_LE(after, before);
  EXPECT_LT(after, before) << "the refiner found nothing: the instance no longer tests it";
  EXPECT_EQ(r.stats.at("refine_cost_before"), before);
  EXPECT_EQ(r.stats.at("refine_cost_after"), after);
  // The budget, or fewer once every agent is at its distance (then optimal).
  EXPECT_GE(r.stats.at("refine_iterations"), 1);
  EXPECT_LE(r.stats.at("refine_iterations"), 100);
  EXPECT_GE(r.stats.at("refine_accepted"), r.stats.at("refine_improved"));
  EXPECT_GE(r.stats.at("refine_improved"), 1);
  EXPECT_EQ(r.stats.at("raw_sum_of_costs"), plan_sum_of_costs(q, r.refined));
  EXPECT_GE(r.stats.at("first_solution_ms"), 0.0);
}

TEST(Refiner, WarehouseEightConnectedValidAndCheaper) {
  const taut::Grid grid = taut::read_movingai_map(map_path("warehouse-20-40-10-2-1.map"));
  ASSERT_NE(grid.width(), grid.height());
  expect_refined(grid, taut::random_query(grid, 80, 0.35, 3, 8), 8);
}

TEST(Refiner, FourConnectedStaysFourConnected) {
  const taut::Grid grid = taut::read_movingai_map(map_path("warehouse-20-40-10-2-1.map"));
  expect_refined(grid, taut::random_query(grid, 60, 0.35, 4, 4), 4);
}

TEST(Refiner, LargeDisksOnARandomMap) {
  const taut::Grid grid = taut::read_movingai_map(map_path("random-32-32-20.map"));
  expect_refined(grid, taut::random_query(grid, 60, 0.45, 5, 8), 8);
}

TEST(Refiner, TheCostNeverGoesUp) {
  // A crowded map, so that replanning a group one by one often costs more
  // than the group's old paths (and must then be undone).
  const taut::Grid grid = taut::read_movingai_map(map_path("random-32-32-20.map"));
  const taut::Query q = taut::random_query(grid, 150, 0.35, 11, 8);
  Pibt8Generator gen;
  taut::DiscretePlan plan;
  taut::Stats stats;
  ASSERT_TRUE(gen.generate({grid, q}, plan, taut::Deadline::never(), stats).ok());
  const std::int64_t first = plan_cost(grid, q, plan);
  const GridMoves moves(grid, 8);
  std::vector<DistanceTable> owned;
  owned.reserve(q.size());
  std::vector<const DistanceTable*> tables;
  for (CellId goal : q.goals) tables.push_back(&owned.emplace_back(moves, goal));
  const MoveTable collisions(2 * 0.35);
  taut::pibt8::RefineOptions options;
  options.max_group = 12;
  options.max_iterations = 120;
  options.max_expansions = 3000;
  options.record_costs = true;
  const taut::pibt8::RefineResult r =
      taut::pibt8::Refiner(moves, collisions, q.goals, tables, options)
          .refine(plan.configs, taut::Deadline::never());
  ASSERT_EQ(r.costs.size(), 120u);
  std::int64_t last = first;
  for (std::size_t k = 0; k < r.costs.size(); ++k) {
    EXPECT_LE(r.costs[k], last) << "group " << k;
    last = r.costs[k];
  }
  EXPECT_EQ(plan_cost(grid, q, plan), last);
  EXPECT_EQ(r.cost_after, last);
  EXPECT_LT(last, first);
  EXPECT_LT(r.accepted, r.iterations) << "no group was refused: the instance no longer tests it";
  expect_valid_plan(grid, q, plan, 8);
}

TEST(Refiner, SameSeedSamePlan) {
  const taut::Grid grid = taut::read_movingai_map(map_path("random-32-32-20.map"));
  const taut::Query q = taut::random_query(grid, 60, 0.35, 7, 8);
  const RefinedRun a = run(grid, q, 8, 80, 3), b = run(grid, q, 8, 80, 3);
  EXPECT_EQ(a.refined.configs, b.refined.configs);
  EXPECT_EQ(a.stats.at("refine_accepted"), b.stats.at("refine_accepted"));
  EXPECT_NE(a.refined.configs, a.first.configs);
}

TEST(Refiner, DefaultGeneratorIsUnchanged) {
  const taut::Grid grid = taut::read_movingai_map(map_path("random-32-32-20.map"));
  const taut::Query q = taut::random_query(grid, 40, 0.35, 2, 8);
  taut::DiscretePlan p;
  taut::Stats s;
  ASSERT_TRUE(Pibt8Generator().generate({grid, q}, p, taut::Deadline::never(), s).ok());
  EXPECT_EQ(s.count("refine_iterations"), 0u);
  EXPECT_FALSE(Pibt8Generator().options().refine);
}

TEST(Refiner, ParametersAreReadAndChecked) {
  Pibt8Generator gen;
  ASSERT_TRUE(gen.configure(taut::Params::from_toml(
                                "refine = true\nrefine_group = 8\nrefine_iterations = 50\n"
                                "refine_expansions = 900"))
                  .ok());
  EXPECT_TRUE(gen.options().refine);
  EXPECT_EQ(gen.options().refine_group, 8);
  EXPECT_EQ(gen.options().refine_iterations, 50);
  EXPECT_EQ(gen.options().refine_expansions, 900);
  for (const char* bad : {"refine_group = 0", "refine_iterations = -1", "refine_expansions = 0",
                          "refine = true\nsearch = \"none\""}) {
    try {
      Pibt8Generator().configure(taut::Params::from_toml(bad));
      ADD_FAILURE() << bad << " was accepted";
    } catch (const taut::Error& e) {
      EXPECT_EQ(e.code(), taut::Code::ConfigError) << bad;
      EXPECT_NE(std::string(e.what()).find("refine"), std::string::npos) << bad;
    }
  }
}

// --- the single-agent search against fixed paths ---------------------------

struct Scene {
  taut::Grid grid;
  GridMoves moves;
  MoveTable table;
  OccupancyIndex index;
  explicit Scene(const std::vector<std::string>& rows, std::size_t agents, double radius = 0.35)
      : grid(grid_from_rows(rows)), moves(grid, 8), table(2 * radius), index(moves, agents) {}
  CellId at(int x, int y) const { return grid.id(x, y); }
};

// Every step of `a` against every step of `b` (resting at their ends), by the
// exact minimum distance of the two straight moves.
double closest(const taut::Grid& g, const std::vector<CellId>& a, const std::vector<CellId>& b) {
  double best = 1e9;
  const std::size_t steps = std::max(a.size(), b.size());
  for (std::size_t t = 0; t + 1 < steps; ++t) {
    const auto cell = [&](const std::vector<CellId>& p, std::size_t k) {
      return p[std::min(k, p.size() - 1)];
    };
    const CellId a0 = cell(a, t), a1 = cell(a, t + 1), b0 = cell(b, t), b1 = cell(b, t + 1);
    const int mi = taut::pibt8::move_index(g.x_of(a1) - g.x_of(a0), g.y_of(a1) - g.y_of(a0));
    const int mj = taut::pibt8::move_index(g.x_of(b1) - g.x_of(b0), g.y_of(b1) - g.y_of(b0));
    const int dx = g.x_of(b0) - g.x_of(a0), dy = g.y_of(b0) - g.y_of(a0);
    best = std::min(best, MoveTable::min_distance(dx, dy, mi, mj));
  }
  return best;
}

TEST(SpaceTimeAstar, RefusesADiagonalCrossingANeighboursDiagonal) {
  // 4 x 3. Agent B goes (1,0) -> (0,1) at t = 0; agent A wants (0,0) -> (1,1):
  // different cells, no swap, but the two diagonals cross in the same block.
  Scene s({"....", "....", "...."}, 2);
  const std::vector<CellId> b{s.at(1, 0), s.at(0, 1)};
  s.index.insert(1, b);
  const DistanceTable table(s.moves, s.at(1, 1));
  SpaceTimeAstar astar(s.moves, s.table);
  std::vector<CellId> path;
  std::int64_t cost = 0;
  ASSERT_TRUE(astar.plan(s.at(0, 0), s.at(1, 1), table, s.index, 1000, 1000,
                         taut::Deadline::never(), path, cost));
  const std::vector<CellId> cut{s.at(0, 0), s.at(1, 1)};
  EXPECT_NE(path, cut) << "took the diagonal through the neighbour's diagonal";
  EXPECT_GT(cost, 41);
  EXPECT_GE(closest(s.grid, path, b), 0.7 - 1e-6);
  // A kept path is checked by the same rule.
  EXPECT_FALSE(astar.fits(cut, s.index));
  EXPECT_TRUE(astar.fits(path, s.index));
  // The same search with B gone takes the diagonal: the refusal is B's.
  s.index.erase(1, b);
  EXPECT_TRUE(astar.fits(cut, s.index));
  ASSERT_TRUE(astar.plan(s.at(0, 0), s.at(1, 1), table, s.index, 1000, 1000,
                         taut::Deadline::never(), path, cost));
  EXPECT_EQ(path, cut);
  EXPECT_EQ(cost, 41);
}

TEST(SpaceTimeAstar, GoesAroundAnAgentRestingAtItsGoal) {
  // 7 x 3: B rests at (3,1) from t = 2 on; A crosses the map along row 1.
  Scene s({".......", ".......", "......."}, 2);
  const std::vector<CellId> b{s.at(3, 0), s.at(3, 0), s.at(3, 1)};
  s.index.insert(1, b);
  const DistanceTable table(s.moves, s.at(6, 1));
  SpaceTimeAstar astar(s.moves, s.table);
  std::vector<CellId> path;
  std::int64_t cost = 0;
  ASSERT_TRUE(astar.plan(s.at(0, 1), s.at(6, 1), table, s.index, 10000, 10000,
                         taut::Deadline::never(), path, cost));
  for (CellId c : path) EXPECT_NE(c, s.at(3, 1));
  EXPECT_GE(closest(s.grid, path, b), 0.7 - 1e-6);
  EXPECT_GT(cost, 6 * 29);  // the straight row is blocked by B at rest
}

TEST(SpaceTimeAstar, DoesNotRestAtItsGoalBeforeAnotherAgentPassesThrough) {
  // A one-wide corridor 9 x 1 with a side cell: B walks from (0,0) to (8,0)
  // through A's goal (4,0); A starts in the side cell (4,1) below it. A
  // may only settle at (4,0) after B has passed.
  Scene s({".........", "@@@@.@@@@"}, 2);
  std::vector<CellId> b;
  for (int x = 0; x <= 8; ++x) b.push_back(s.at(x, 0));
  s.index.insert(1, b);
  SpaceTimeAstar astar(s.moves, s.table);
  // B leaves (4,0) over [4, 5]: a disk resting there collides until then.
  EXPECT_EQ(astar.earliest_rest(s.at(4, 0), s.index), 5);
  const DistanceTable table(s.moves, s.at(4, 0));
  std::vector<CellId> path;
  std::int64_t cost = 0;
  ASSERT_TRUE(astar.plan(s.at(4, 1), s.at(4, 0), table, s.index, 10000, 10000,
                         taut::Deadline::never(), path, cost));
  // Its last arrival at the goal comes after B has left it (it may wait at
  // the goal for free earlier and step aside, as LaCAM*'s cost allows).
  std::size_t arrival = path.size() - 1;
  while (arrival > 0 && path[arrival - 1] == s.at(4, 0)) --arrival;
  EXPECT_GE(arrival, 5u);
  EXPECT_GE(closest(s.grid, path, b), 0.7 - 1e-6);
  // As trajectories, the two paths do not collide for disks of radius 0.35.
  taut::Query q = query_of(s.grid, {{{4, 1}, {4, 0}}, {{0, 0}, {8, 0}}}, 0.35);
  taut::DiscretePlan plan;
  for (std::size_t t = 0; t < std::max(path.size(), b.size()); ++t)
    plan.configs.push_back({path[std::min(t, path.size() - 1)], b[std::min(t, b.size() - 1)]});
  plan.reached_goals = true;
  expect_valid_plan(s.grid, q, plan, 8);
}

TEST(OccupancyIndex, FindsMovingAndRestingNeighboursAndForgetsErasedOnes) {
  Scene s({".....", ".....", "....."}, 3);
  const std::vector<CellId> a{s.at(0, 0), s.at(1, 0), s.at(2, 0)};
  const std::vector<CellId> b{s.at(4, 2)};  // rests from t = 0
  s.index.insert(0, a);
  s.index.insert(1, b);
  EXPECT_EQ(s.index.horizon(), 2);
  OccupancyIndex::Near near[OccupancyIndex::kMaxNear];
  int n = s.index.near(s.at(2, 1), 1, near);
  ASSERT_EQ(n, 2);  // a at (1,0) moving east, b resting at (4,2)
  for (int k = 0; k < n; ++k) {
    if (near[k].agent == 0) {
      EXPECT_EQ(near[k].offset, MoveTable::offset_index(-1, -1));
      EXPECT_EQ(near[k].move, taut::pibt8::move_index(1, 0));
    } else {
      EXPECT_EQ(near[k].agent, 1);
      EXPECT_EQ(near[k].offset, MoveTable::offset_index(2, 1));
      EXPECT_EQ(near[k].move, taut::pibt8::kStay);
    }
  }
  EXPECT_EQ(s.index.near(s.at(0, 2), 5, near), 1);  // a resting at (2,0)
  s.index.erase(0, a);
  EXPECT_EQ(s.index.near(s.at(2, 1), 1, near), 1);
  EXPECT_EQ(s.index.horizon(), 0);
}

}  // namespace
