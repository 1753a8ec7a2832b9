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
// cell instead of eight.
//
// Lazy (as in LaCAM2, Okumura 2023): the search from the goal runs only as
// far as asked. A cell's tentative value is final once it is no larger than
// the smallest key still queued, so at(c) expands until that holds for c:
// a short trip pays for a short search, and the values read are the exact
// distances whatever was expanded before. Values are uint16 (2 bytes per
// cell) until one does not fit, then uint32. While the search is open each
// cell also holds one byte (the moves it was entered by) and the queues hold
// the frontier; both are freed when the search is complete.
#include <cstdint>
#include <vector>

#include "grid_moves.hpp"
#include "taut/core/deadline.hpp"

namespace taut::pibt8 {

inline constexpr std::uint32_t kOrthogonalCost = 29;
inline constexpr std::uint32_t kDiagonalCost = 41;

class DistanceTable {
 public:
  static constexpr std::uint32_t kUnreachable = 0xFFFFFFFFu;
  static constexpr std::uint16_t kNarrowUnreachable = 0xFFFFu;
  // Bytes per cell of an open search, the up-front memory estimate: the
  // value (2), the entering moves (1) and the queues (measured under 2 on
  // the MovingAI maps).
  static constexpr std::size_t kOpenBytesPerCell = 5;

  // A search from `goal`; nothing is expanded yet. `moves` must outlive it.
  DistanceTable(const GridMoves& moves, CellId goal);

  CellId goal() const { return goal_; }
  // The exact integer distance of cell c to the goal, or kUnreachable.
  // Expands the search as far as needed: not safe to call on one table from
  // two threads at once.
  std::uint32_t at(CellId c) const {
    const std::uint32_t v = raw(c);
    return v <= settled_ ? v : settle(c);
  }
  bool reachable(CellId c) const { return at(c) != kUnreachable; }
  // The distance in cell units (orthogonal step = 1).
  double cells(CellId c) const { return at(c) / double(kOrthogonalCost); }

  // Expands until c is final, or the deadline passes (checked every few
  // thousand cells); true iff c is final.
  bool settle_before(CellId c, const Deadline& deadline) const;
  // Expands everything (an eager table).
  void complete() const { settle(kNoCell); }
  bool is_complete() const { return settled_ == kUnreachable; }
  bool wide() const { return !wide_.empty(); }
  std::size_t bytes() const;

 private:
  std::uint32_t raw(CellId c) const {
    if (!wide_.empty()) return wide_[c];
    const std::uint16_t v = narrow_[c];
    return v == kNarrowUnreachable ? kUnreachable : v;
  }
  std::uint32_t settle(CellId c) const;  // kNoCell: everything
  bool expand(CellId c, const Deadline* deadline) const;
  void pop() const;  // expands the smallest queued entry
  void store(CellId v, std::uint32_t d) const;
  void finish() const;

  const GridMoves* moves_;
  CellId goal_;
  // The search state, changed by the const lookups.
  mutable std::vector<std::uint16_t> narrow_;
  mutable std::vector<std::uint32_t> wide_;
  mutable std::vector<std::uint8_t> entered_;   // by which moves, at the final key
  mutable std::vector<std::uint64_t> orthogonal_, diagonal_;  // (key << 32 | cell)
  mutable std::size_t head_orthogonal_ = 0, head_diagonal_ = 0;
  mutable std::uint32_t settled_ = 0;  // values <= this are final
};

// An eager table, fully expanded (tests, benchmarks).
class DistanceTableBuilder {
 public:
  DistanceTable build(const GridMoves& moves, CellId goal) const {
    DistanceTable t(moves, goal);
    t.complete();
    return t;
  }
};

}  // namespace taut::pibt8
