#pragma once
// Where the agents of a fixed set of grid paths are at each time step, for
// the refiner's single-agent replanning (refiner.hpp). An agent's path runs
// from its start at t = 0 to its arrival a (the step after it is last away
// from its goal); from a on it rests at its goal for ever. Cells held at
// t < a are in a hash keyed by (t, cell) with the agent and its cell at
// t + 1 (so its move); resting agents are a per-cell table of (agent, a).
// A neighbour query reads the 5 x 5 cells around a cell at one time: every
// agent that can collide with a one-step move from there (move_table.hpp).
// Most of those cells are empty, so a bit per (t, cell) (rows of the map in
// order: five words per query) says which to look up, and a bit per cell
// which cells are the goals of agents in the index.
#include <cstdint>
#include <span>
#include <vector>

#include "cell_time_map.hpp"
#include "grid_moves.hpp"

namespace taut::pibt8 {

class OccupancyIndex {
 public:
  struct Near {
    std::int32_t agent;
    std::int32_t offset;  // MoveTable::offset_index of its cell relative to the query cell
    std::int32_t move;    // its move from t to t + 1 (kMoves index)
  };
  static constexpr int kMaxNear = 25;

  OccupancyIndex(const GridMoves& moves, std::size_t agents);

  // Enters agent i's path (path[0] at t = 0, path.back() its goal at its
  // arrival path.size() - 1; it must not be in the index).
  void insert(int i, std::span<const CellId> path);
  // Removes the path entered for i (the same one).
  void erase(int i, std::span<const CellId> path);
  bool contains(int i) const { return arrival_[i] >= 0; }

  // The agents in the index within Chebyshev distance 2 of c at time t,
  // with their moves over [t, t + 1]; returns how many were written.
  int near(CellId c, std::int64_t t, Near* out) const;
  // The latest arrival of an agent in the index: from then on every agent
  // in it rests.
  std::int64_t horizon() const;

 private:
  // The bits of cells x - 2 .. x + 2 of row y (bit k: x - 2 + k), of the
  // bitmap starting at `words`.
  std::uint32_t row_bits(const std::vector<std::uint64_t>& bits, std::size_t first_word, int x,
                         int y) const;
  void set_bit(std::int64_t t, CellId c, bool on);

  const GridMoves& moves_;
  std::size_t words_per_step_;
  std::vector<std::uint64_t> held_;       // bit (t, cell): in `moving_`
  std::vector<std::uint64_t> goal_bits_;  // bit cell: resting_[cell] >= 0
  CellTimeMap moving_;                   // (t, cell) -> agent << 32 | cell at t + 1
  std::vector<std::int32_t> resting_;    // by cell: the agent whose goal it is, or -1
  std::vector<std::int64_t> arrival_;    // by agent: arrival, -1 if not in the index
  std::vector<std::int32_t> arrivals_;   // by time: agents in the index arriving then
};

}  // namespace taut::pibt8
