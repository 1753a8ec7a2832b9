#pragma once
// Octile distance tables for PIBT's candidate ordering:
// the shortest-path distance from every cell to one goal over the legal
// moves (diagonal sqrt(2), no corner cutting; or 4-connected).
//
// Costs are integers, orthogonal 29 and diagonal 41 (41/29 = 1.41379 is
// within 0.03 % of sqrt(2)), so a distance in cells is value / 29. With two
// edge costs Dijkstra needs no heap: keys pushed through orthogonal edges
// come out in non-decreasing order, and so do those pushed through diagonal
// edges, so two FIFO queues, popped by the smaller front, are a correct
// priority queue (the multi-queue form of Dial's algorithm). On the
// 8-connected grid the search expands only canonical successors (diagonals
// before orthogonal moves, Sturtevant and Rabin, IJCAI 2016): about two per
// cell instead of eight. A table is stored as uint16 (2 bytes per cell) when
// its largest finite value fits, else as uint32.
#include <cstdint>
#include <vector>

#include "grid_moves.hpp"

namespace taut::pibt8 {

inline constexpr std::uint32_t kOrthogonalCost = 29;
inline constexpr std::uint32_t kDiagonalCost = 41;

class DistanceTable {
 public:
  static constexpr std::uint32_t kUnreachable = 0xFFFFFFFFu;
  static constexpr std::uint16_t kNarrowUnreachable = 0xFFFFu;

  CellId goal() const { return goal_; }
  bool wide() const { return !wide_.empty(); }
  // The integer distance of cell c to the goal, or kUnreachable.
  std::uint32_t at(CellId c) const {
    if (wide()) return wide_[c];
    const std::uint16_t v = narrow_[c];
    return v == kNarrowUnreachable ? kUnreachable : v;
  }
  bool reachable(CellId c) const { return at(c) != kUnreachable; }
  // The distance in cell units (orthogonal step = 1).
  double cells(CellId c) const { return at(c) / double(kOrthogonalCost); }

  const std::uint16_t* narrow_data() const { return narrow_.data(); }
  const std::uint32_t* wide_data() const { return wide_.data(); }
  std::size_t bytes() const {
    return narrow_.size() * sizeof(std::uint16_t) + wide_.size() * sizeof(std::uint32_t);
  }

 private:
  friend class DistanceTableBuilder;
  CellId goal_ = kNoCell;
  std::vector<std::uint16_t> narrow_;
  std::vector<std::uint32_t> wide_;
};

// Builds tables; keeps its work arrays between builds.
class DistanceTableBuilder {
 public:
  DistanceTable build(const GridMoves& moves, CellId goal);

 private:
  template <class T>
  bool search(const GridMoves& moves, CellId goal, T* dist, T inf);

  std::vector<std::uint16_t> narrow_;
  std::vector<std::uint8_t> entered_;
  std::vector<std::uint64_t> orthogonal_;  // (key << 32 | cell), FIFO
  std::vector<std::uint64_t> diagonal_;
};

}  // namespace taut::pibt8
