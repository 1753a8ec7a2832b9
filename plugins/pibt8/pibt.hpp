#pragma once
// PIBT as a configuration generator:
//   K. Okumura, M. Machida, X. Défago, Y. Tamura. "Priority Inheritance with
//   Backtracking for Iterative Multi-agent Path Finding." Artificial
//   Intelligence 310, 2022.
// extended to the 8-connected grid as in Chakravarty et al., "A Scalable
// Post-Processing Pipeline for Large-Scale Free-Space Multi-Agent Path
// Planning with PiBT", Section 3.1, with a disk-safe move rule, and with
// LaCAM's constraints (lacam.hpp).
//
// Disk-safe rule: when agent i tentatively takes the move u -> v, the move is
// refused if its swept disk collides (MoveTable) with a move already fixed
// this step, or with any neighbour not yet planned standing still, except
// the unplanned agent at v, which i is about to push and whose own move is
// then checked against i's. In a failed PIBT subtree every agent ends up
// staying, and two stays never collide, so the unconditional stay of a
// failed agent is safe and every configuration is collision-free for disks
// of the table's radius.
//
// Candidates (the legal moves and the stay) are ordered by their distance to
// the goal, or by the guide paths' heuristic (guidance.hpp), ties broken by a
// seeded random order. With `straight` (and no guide paths), the moves that
// bring the agent closer come first as before, but ranked by how much longer
// than the shortest way they make the trip (0 for every move on a shortest
// octile path), then by the Euclidean detour |m| + |v - goal| - |u - goal|
// (exact ties by move index): a greedy choice among the many shortest grid
// paths that spreads the diagonals along the way instead of taking them
// first (the other candidates keep PIBT's order after these).
//
// Two extensions for large disks. A disk that follows its pushed neighbour
// into the cell that neighbour leaves sideways passes within 0.707 of it, so
// for r > 0.354 a push chain cannot turn and PIBT would bulldoze the pushed
// agent straight on, away from its goal. Waiting: if the agent that pushed i
// was not pushed itself and i's best move is unsafe only because that agent
// follows, the pusher stays instead (keeping i's cell empty) and i turns.
// Clearing: an agent nobody pushed that ends up staying although a better
// cell is held by an agent that could still move keeps that cell empty and
// lets the holder plan again, so it can step aside now and be followed next
// step. Both only turn moves into stays of agents that standing still was
// already safe for, so the rule's argument still holds.
//
// Swap (Okumura, "Improving LaCAM for Scalable Eventually Optimal Multi-Agent
// Pathfinding", IJCAI 2023): when i and the agent j in its best cell must
// pass each other along a one-wide passage (walking on from j's cell, no
// cell with a second way out comes before i would be past j) and a place to
// pass exists further on, i takes its candidates in reverse order, backing
// away, and pulls j into the cell it leaves; the same when a neighbour j
// needs i's cell that way. The pulled move is checked by the disk rule like
// any other and is simply not made when unsafe, so the argument above holds.
#include <cstdint>
#include <span>
#include <vector>

#include "distance_table.hpp"
#include "grid_moves.hpp"
#include "guidance.hpp"
#include "huge_buffer.hpp"
#include "move_table.hpp"
#include "taut/core/plan.hpp"

namespace taut::pibt8 {

// LaCAM's low-level constraint: `agent` must be at `cell` next.
struct Constraint {
  std::int32_t agent;
  CellId cell;
};

struct PibtOptions {
  bool disk_rule = true;  // false: vertex and swap checks only (tests show why not)
  bool waiting = true;
  bool clearing = true;
  bool swap = true;  // false: PIBT and LaCAM as published first (ablation)
  bool straight = false;  // least Euclidean detour first among shortest-path moves (above)
};

class Pibt {
 public:
  // `tables[i]` is agent i's goal table; tables, moves and collisions must
  // outlive the object.
  Pibt(const GridMoves& moves, const MoveTable& collisions, std::vector<CellId> goals,
       std::vector<const DistanceTable*> tables, std::uint64_t seed, PibtOptions options = {});

  // The configuration one step after `from`, planning agents in `order`
  // (highest priority first) after fixing the constrained agents' cells.
  // False iff the constraints cannot be met; never without constraints.
  bool next(const Configuration& from, std::span<const std::int32_t> order,
            std::span<const Constraint> constraints, Configuration& to);

  std::size_t size() const { return goal_.size(); }
  // Agent i's distance to its goal from c (the table's integer units).
  std::uint32_t distance_to_goal(int i, CellId c) const { return distance(i, c); }
  // Agent i's candidates are ranked by `table` from now on.
  void set_table(int i, const DistanceTable* table);
  // Candidates are ranked by the guide paths' heuristic (guidance.hpp) from
  // now on; nullptr: by the distance tables. Must outlive the object.
  void set_guidance(const Guidance* guidance) { guidance_ = guidance; }

 private:
  struct Neighbour {
    std::int32_t agent;
    std::int32_t offset;  // MoveTable::offset_index of its cell relative to ours
  };
  static constexpr int kMaxNeighbours = 24;

  // PIBT's funcPIBT: true iff i got a cell. `waiter` is the agent that
  // pushed i if that agent may stay instead (see wait()), else -1.
  bool plan(int i, int waiter);
  // The goal as seen from the agent's cell, for PibtOptions::straight.
  struct GoalOffset {
    double x, y, norm;
  };
  // The sort key of move m with PibtOptions::straight (d: its distance, du:
  // the agent's own; r: random bits for ties).
  static std::uint64_t straight_key(int m, std::uint32_t d, std::uint32_t du, const GoalOffset& g,
                                    std::uint64_t r);
  void wait(int w);
  void gather_neighbours(int i);  // agents within Chebyshev distance 2 of i
  // Is i's move safe against the fixed moves and the unplanned neighbours
  // standing still, except `pushed` (ignored) and `staying` (taken to stay)?
  bool disk_safe(int i, int move, int pushed, int staying) const;
  bool constrain(int i, CellId v);  // fixes i's next cell, false if unsafe
  void clear_way(int i, const std::uint64_t* keys, int before);
  // The agent i should swap with (see above) given its best and its worst
  // candidate cell, or -1.
  int swap_partner(int i, CellId best, CellId back) const;
  int find_swap_partner(int i, CellId best) const;
  // Walks a passage from `pusher_cell` into `puller_cell` (swap.cpp).
  bool swap_required(int pusher, int puller, CellId pusher_cell, CellId puller_cell) const;
  bool swap_possible(CellId pusher_cell, CellId puller_cell) const;
  // The cell after `from` on a passage entered from `behind`: its exits but
  // `behind` and dead ends holding an agent at its goal; `exits` counts them.
  CellId passage_next(CellId behind, CellId from, int& exits) const;
  std::uint32_t sides(CellId c) const;  // moves joining c to a cell, either way
  // Is the move from `from` to the neighbouring cell `to` legal?
  bool can_enter(CellId from, CellId to) const {
    return moves_.mask(from) >> move_index(moves_.x_of(to) - moves_.x_of(from),
                                           moves_.y_of(to) - moves_.y_of(from)) &
           1u;
  }
  void pull(int j, CellId v);  // j follows into v if legal and disk-safe
  void reset(std::size_t n);  // undoes one call's marks
  std::uint32_t distance(int i, CellId c) const { return tables_[i]->at(c); }

  const GridMoves& moves_;
  const MoveTable& collisions_;
  PibtOptions options_;
  int width_;
  const CellId* cur_ = nullptr;  // the configuration being left
  std::vector<CellId> next_, goal_;
  std::vector<std::uint8_t> next_move_;
  std::vector<std::uint8_t> failed_;  // stays because every candidate failed
  std::vector<const DistanceTable*> tables_;  // lazy: may expand on a lookup
  const Guidance* guidance_ = nullptr;
  // By cell: the agent there now / next, or -1 (one block, huge_buffer.hpp).
  HugeBuffer occupancy_;
  std::int32_t* occupied_now_ = nullptr;
  std::int32_t* occupied_next_ = nullptr;
  std::vector<Neighbour> neighbours_;                       // kMaxNeighbours per agent
  std::vector<std::uint8_t> neighbour_count_;
  std::vector<CellId> ghosts_;  // cells kept empty by clearing in this call
  int ghost_count_ = 0;
  std::uint64_t rng_;
};

}  // namespace taut::pibt8
