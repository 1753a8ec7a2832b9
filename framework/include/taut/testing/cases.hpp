#pragma once
// Problems the contract suites build in code: small grids (non-square, some
// with walls), collision-free raw plans for disks, and naive smoothings of
// them that collide. Plugin authors may use them in their own tests.
#include <cstdint>
#include <string>
#include <vector>

#include "taut/core/plan.hpp"
#include "taut/core/problem.hpp"
#include "taut/core/trajectory.hpp"

namespace taut::testing {

// One problem: a world, a query, its collision-free raw plan and the
// trajectories handed to the plugin under test (for a resolver they collide).
struct ResolverCase {
  std::string name;
  Grid grid;
  Query query;
  DiscretePlan raw;
  std::vector<Trajectory> input;
  Problem problem() const { return {grid, query}; }
};

// A plan from one cell path per agent (shorter paths wait at their last cell).
DiscretePlan plan_from_paths(const Grid& grid, const std::vector<std::vector<Cell>>& paths);
// The query of a plan: starts and goals from its first and last
// configurations, radii cycling through `radii`.
Query query_for_plan(const DiscretePlan& plan, std::vector<double> radii = {0.35},
                     double start_time = 0.0);
std::vector<double> radii_of(const Query& query);

// Two agents whose straightened paths cross diagonally at nearly the same time
// (9 x 6 grid).
ResolverCase diagonal_crossing_case();
// Two agents meeting head-on in a corridor with one passing bay (7 x 3 grid).
ResolverCase head_on_case();
// `agents` agents on a seeded random W x H grid with obstacles: a greedy,
// disk-safe raw plan and a naive string pull of it (straight chords wherever
// the swept disk clears the walls, blind to the other agents). Radii cycle
// through `radii`. The first seed from `seed` on whose input collides is used.
ResolverCase random_case(int width, int height, int agents, std::uint64_t seed,
                         std::vector<double> radii = {0.35}, double start_time = 0.0);
// A seeded random W x H grid (15 % blocked) and `agents` distinct starts and
// goals, each goal reachable from its start; the first seed from `seed` on
// with enough free cells.
void random_query(int width, int height, int agents, std::uint64_t seed, Grid& grid, Query& query,
                  std::vector<double> radii = {0.35});

// A raw plan for `query` that is collision-free for the agents' disks by
// construction: each step agents move in turn towards their goals, and a move
// is taken only if its swept disk clears, by the exact test, the moves already
// fixed this step and every agent not yet moved standing still. Agents that
// cannot reach their goals stop where they are; the query's goals are set to
// the final cells.
DiscretePlan greedy_raw_plan(const Grid& grid, Query& query, int max_steps = 200);

// Each agent's raw path pulled into straight chords that clear the walls for
// its disk (times of kept cells unchanged).
std::vector<Trajectory> naive_pull(const Grid& grid, const Query& query, const DiscretePlan& raw);

}  // namespace taut::testing
