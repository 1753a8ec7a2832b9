// Keeping a distance table exact when the map changes under it (cells close
// or reopen during a lifelong run), without searching it again: in the
// spirit of dynamic shortest paths (Ramalingam and Reps, "An incremental
// algorithm for a generalization of the shortest-path problem", 1996).
//
// d(u) = min over the moves u -> w legal now of cost + d(w). Moves lost
// (closed cells, and corridors that a closed cell makes one-way) can only
// raise values, moves gained only lower them; both touch the cells whose
// moves changed. Raise: in increasing old value, a cell keeps its value if
// a legal move leads to a cell that keeps its own with cost + d(w) = d(u);
// otherwise it is changed, and so may be its predecessors that it
// supported. The changed cells are then searched again from their
// unchanged neighbours. Lower: from the cells whose new moves give a
// smaller value, a search that only lowers values.
#include <algorithm>
#include <bit>
#include <functional>
#include <queue>

#include "distance_table.hpp"

namespace taut::pibt8 {

namespace {

using Item = std::pair<std::uint32_t, CellId>;
using Heap = std::priority_queue<Item, std::vector<Item>, std::greater<>>;

std::uint32_t cost_of(int m) { return is_diagonal(m) ? kDiagonalCost : kOrthogonalCost; }

}  // namespace

bool DistanceTable::set_value(CellId c, std::uint32_t v) {
  const std::uint32_t s = moves_->slot(c);
  if (wide_) {
    flat_wide_[s] = v;
    return true;
  }
  if (v != kUnreachable && v >= kNarrowUnreachable) return false;
  flat_[s] = v == kUnreachable ? kNarrowUnreachable : std::uint16_t(v);
  return true;
}

DistanceTable::Update DistanceTable::update(const std::vector<CellId>& changed, RepairScratch& scratch) {
  const GridMoves& moves = *moves_;
  if (!started_) return Update::Untouched;
  if (!complete_) {
    // An open search: untouched while it has reached no tile of a change.
    for (CellId c : changed)
      if (index_.get(moves.slot(c) >> 6)) return Update::Stale;
    return Update::Untouched;
  }
  if (moves.mask(goal_) == 0) return Update::Stale;  // the goal closed
  const auto d = [&](CellId c) { return value_at(c); };
  // A change of many cells (aisles closing) moves much of any table it
  // reaches: a fresh search is cheaper than a repair there.
  if (changed.size() > kRepairCells) {
    for (CellId c : changed)
      if (d(c) != kUnreachable) return Update::Stale;
    return Update::Untouched;
  }
  std::vector<std::uint8_t>& mark = scratch.mark;
  std::vector<CellId>& cells = scratch.cells;
  mark.assign(moves.size(), 0);
  cells.clear();
  // A repair pays while it covers a small part of the map; past that a
  // fresh search (fast, bucketed) is cheaper.
  const std::size_t limit = moves.size() / 32;
  bool any = false;
  // Raise.
  Heap heap;
  for (CellId c : changed)
    if (d(c) != kUnreachable && !mark[std::size_t(c)]) {
      mark[std::size_t(c)] = 2;
      heap.push({d(c), c});
    }
  while (!heap.empty()) {
    const auto [du, u] = heap.top();
    heap.pop();
    bool kept = u == goal_;
    for (std::uint32_t bits = std::uint32_t(moves.mask(u)) >> 1; bits && !kept; bits &= bits - 1) {
      const int m = std::countr_zero(bits) + 1;
      const CellId w = moves.target(u, m);
      kept = mark[std::size_t(w)] != 1 && d(w) != kUnreachable && d(w) + cost_of(m) == du;
    }
    if (kept) continue;
    mark[std::size_t(u)] = 1;
    cells.push_back(u);
    if (cells.size() > limit) return Update::Stale;
    for (std::uint32_t bits = std::uint32_t(moves.reverse_mask(u)) >> 1; bits; bits &= bits - 1) {
      const int m = std::countr_zero(bits) + 1;
      const CellId p = moves.target(u, m);
      if (!mark[std::size_t(p)] && d(p) != kUnreachable && d(p) == du + cost_of(m)) {
        mark[std::size_t(p)] = 2;
        heap.push({d(p), p});
      }
    }
  }
  any = !cells.empty();
  for (CellId u : cells) set_value(u, kUnreachable);
  for (CellId u : cells) {
    std::uint32_t best = kUnreachable;
    for (std::uint32_t bits = std::uint32_t(moves.mask(u)) >> 1; bits; bits &= bits - 1) {
      const int m = std::countr_zero(bits) + 1;
      const CellId w = moves.target(u, m);
      if (mark[std::size_t(w)] != 1 && d(w) != kUnreachable) best = std::min(best, d(w) + cost_of(m));
    }
    if (best != kUnreachable) heap.push({best, u});
  }
  // Searched again from the unchanged cells around them (within them only),
  // then lowered where new moves shorten paths: one search that only lowers.
  for (CellId c : changed) {
    if (moves.mask(c) == 0) continue;
    std::uint32_t best = d(c);
    for (std::uint32_t bits = std::uint32_t(moves.mask(c)) >> 1; bits; bits &= bits - 1) {
      const int m = std::countr_zero(bits) + 1;
      const CellId w = moves.target(c, m);
      if (d(w) != kUnreachable) best = std::min(best, d(w) + cost_of(m));
    }
    if (best < d(c)) heap.push({best, c});
  }
  std::size_t lowered = 0;
  while (!heap.empty()) {
    const auto [du, u] = heap.top();
    heap.pop();
    if (du >= d(u)) continue;
    if (!set_value(u, du)) return Update::Stale;
    any = true;
    if (++lowered > limit) return Update::Stale;
    for (std::uint32_t bits = std::uint32_t(moves.reverse_mask(u)) >> 1; bits; bits &= bits - 1) {
      const int m = std::countr_zero(bits) + 1;
      const CellId p = moves.target(u, m);
      if (du + cost_of(m) < d(p)) heap.push({du + cost_of(m), p});
    }
  }
  return any ? Update::Repaired : Update::Untouched;
}

}  // namespace taut::pibt8
