#pragma once
// Single-agent space-time A* against fixed paths, the replanning step of
// the refiner (refiner.hpp; as in Li et al., "Anytime Multi-Agent Path
// Finding via Large Neighborhood Search", IJCAI 2021, and the refiner of
// Okumura, "Engineering LaCAM*", AAMAS 2024).
//
// States are (cell, t); the moves are PIBT's (grid_moves.hpp: 8-connected
// without corner cutting, or 4-connected, and the stay), and a move from u
// over [t, t + 1] is taken only if the move table (move_table.hpp) finds no
// collision with the simultaneous move of any agent in the occupancy index
// within two cells of u, agents resting at their goals included. So the
// replanned path is disk-safe against every fixed path under the same rule
// as PIBT's. The path may end at the goal only once staying there for ever
// is safe: after the last step at which an indexed agent's move collides
// with a disk resting at the goal. Beyond the index's horizon every other
// agent rests, so states with t past it are merged per cell.
//
// Cost is LaCAM*'s (lacam.hpp): 29 per orthogonal move or wait, 41 per
// diagonal, nothing for a wait at the goal; the heuristic is the agent's
// distance table (exact without the others, so admissible and consistent).
// A search gives up past `max_expansions` or when no path costs at most
// `cost_bound`.
#include <cstdint>
#include <vector>

#include "cell_time_map.hpp"
#include "distance_table.hpp"
#include "grid_moves.hpp"
#include "move_table.hpp"
#include "occupancy_index.hpp"
#include "taut/core/deadline.hpp"

namespace taut::pibt8 {

class SpaceTimeAstar {
 public:
  SpaceTimeAstar(const GridMoves& moves, const MoveTable& collisions)
      : moves_(moves), collisions_(collisions) {}

  // A path from `start` at t = 0 to `goal` (index: every other agent;
  // `table`: distances to `goal`), ending at its arrival, into `path`; its
  // cost in `cost`. False when no path within the limits exists (or the
  // deadline passed: checked every 1,024 expansions).
  bool plan(CellId start, CellId goal, const DistanceTable& table, const OccupancyIndex& index,
            std::int64_t cost_bound, std::int64_t max_expansions, const Deadline& deadline,
            std::vector<CellId>& path, std::int64_t& cost);

  // Is `path` (from t = 0, ending at its goal and resting there) safe
  // against the index, by the same rule as plan()'s moves?
  bool fits(const std::vector<CellId>& path, const OccupancyIndex& index) const;
  // The first t from which a disk resting at `goal` collides with no agent
  // of the index.
  std::int64_t earliest_rest(CellId goal, const OccupancyIndex& index) const;
  std::int64_t expansions() const { return expansions_; }  // in all calls

 private:
  struct Node {
    CellId cell;
    std::int32_t parent;
    std::int64_t t;
    std::int64_t g;
  };
  struct Open {
    std::int64_t f, g;
    std::int32_t node;
  };
  // Is the move m of an agent at u over [t, t + 1] safe against the index?
  static bool safe(const OccupancyIndex::Near* near, int count, const MoveTable& table, int m);

  const GridMoves& moves_;
  const MoveTable& collisions_;
  std::vector<Node> nodes_;
  std::vector<Open> open_;
  CellTimeMap seen_;  // (t, cell) -> the node's index
  std::int64_t expansions_ = 0;
};

// LaCAM*'s cost of one step of an agent whose goal is `goal`.
inline std::int64_t step_cost(const GridMoves& moves, CellId goal, CellId u, CellId v) {
  if (u == goal && v == goal) return 0;
  return (moves.x_of(u) != moves.x_of(v) && moves.y_of(u) != moves.y_of(v)) ? kDiagonalCost
                                                                              : kOrthogonalCost;
}

}  // namespace taut::pibt8
