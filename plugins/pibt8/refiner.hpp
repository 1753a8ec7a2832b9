#pragma once
// Iterative refinement of a solved plan by large neighbourhood search:
//   J. Li, Z. Chen, D. Harabor, P. J. Stuckey, S. Koenig. "Anytime
//   Multi-Agent Path Finding via Large Neighborhood Search." IJCAI 2021.
//   K. Okumura. "Engineering LaCAM*: Towards Real-Time, Large-Scale, and
//   Near-Optimal Multi-Agent Pathfinding." AAMAS 2024 (its refiner).
//
// Repeatedly take a group of agents out of the plan, replan them one by one
// with a space-time A* (space_time_astar.hpp) against everyone else's fixed
// path (the group's replanned agents included, in order; an agent whose
// search finds nothing cheaper keeps its old path if that still fits), and
// keep the new paths if their total cost is no higher than the old ones',
// else put the old ones back. Groups come from a seeded shuffle of all agents cut into
// pieces of a random size in [1, max_group] (lacam3's scheme) and, every
// other group, from the agents near the most delayed agent of a random
// sample along its path ("agent-based" neighbourhoods, MAPF-LNS), which
// is where the first plan's detours are. It stops early when every agent
// is at its distance (the plan is then optimal for this cost).
//
// The cost is LaCAM*'s (lacam.hpp), so it never increases; every replanned
// move passes the same disk-safe move table as PIBT against the others'
// simultaneous moves, agents resting at their goals included, so the plan
// stays collision-free for disks. Deterministic for a seed given an
// iteration budget (a wall-clock budget stops it wherever it is).
#include <cstdint>
#include <vector>

#include "distance_table.hpp"
#include "grid_moves.hpp"
#include "move_table.hpp"
#include "taut/core/deadline.hpp"
#include "taut/core/plan.hpp"

namespace taut::pibt8 {

struct RefineOptions {
  int max_group = 4;                 // agents replanned together, at most
  std::int64_t max_iterations = 0;   // groups tried in all (0: until the deadline)
  std::int64_t max_expansions = 5000;  // per single-agent search
  std::uint64_t seed = 0;
  bool record_costs = false;  // keep the plan's cost after every group (tests)
};

struct RefineResult {
  std::int64_t iterations = 0;  // groups tried
  std::int64_t accepted = 0;    // groups whose new paths were kept
  std::int64_t improved = 0;    // of those, strictly cheaper
  std::int64_t expansions = 0;  // A* states expanded in all
  std::int64_t cost_before = 0, cost_after = 0;  // LaCAM*'s cost (table units)
  std::vector<std::int64_t> costs;  // after each group, with record_costs
};

// The measures of a plan: LaCAM*'s cost, the sum over agents of their last
// arrival step, the sum of their move lengths (cells, diagonal sqrt 2).
struct PlanMeasures {
  std::int64_t cost = 0;
  std::int64_t sum_of_costs = 0;
  double length = 0.0;
};
PlanMeasures measure_plan(const GridMoves& moves, const std::vector<CellId>& goals,
                          const std::vector<Configuration>& configs);

class Refiner {
 public:
  // `tables[i]` is agent i's distance table; all must outlive the object.
  Refiner(const GridMoves& moves, const MoveTable& collisions, std::vector<CellId> goals,
          std::vector<const DistanceTable*> tables, RefineOptions options);

  // Refines `configs` (from the starts to the goals, every step disk-safe)
  // in place until the deadline or the iteration budget.
  RefineResult refine(std::vector<Configuration>& configs, const Deadline& deadline);

 private:
  const GridMoves& moves_;
  const MoveTable& collisions_;
  std::vector<CellId> goals_;
  std::vector<const DistanceTable*> tables_;
  RefineOptions options_;
};

}  // namespace taut::pibt8
