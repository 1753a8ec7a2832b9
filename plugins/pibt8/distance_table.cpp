#include "distance_table.hpp"

#include <algorithm>

namespace taut::pibt8 {

namespace {

// Moves 1..8 as bits 0..7.
inline std::uint32_t move_bit(int m) { return 1u << (m - 1); }

// Canonical successors (Sturtevant and Rabin, "Canonical Orderings on Grids",
// IJCAI 2016), for the 8-connected grid without corner cutting. Among equal
// paths keep those with diagonals before orthogonal moves. A cell entered by
// the diagonal (a, b) continues with (a, b), (a, 0) and (0, b); entered by
// the orthogonal (a, 0) it continues with (a, 0) only, unless the cell
// (-a, s) behind it is blocked: then the diagonal (a, s) from the previous
// cell was illegal, and (0, s) and (a, s) are successors too ("forced").
// successors[m - 1][blocked] for the 8-bit mask of blocked neighbours.
struct CanonicalTable {
  std::uint8_t successors[8][256];
  CanonicalTable() {
    auto bit = [](int dx, int dy) { return move_bit(move_index(dx, dy)); };
    for (int m = 1; m < 9; ++m) {
      const int a = kMoves[m].dx, b = kMoves[m].dy;
      for (std::uint32_t blocked = 0; blocked < 256; ++blocked) {
        std::uint32_t s = bit(a, b);
        if (a != 0 && b != 0) {
          s |= bit(a, 0) | bit(0, b);
        } else {
          for (int side : {-1, 1}) {
            // Orthogonal (a, 0): side cells (0, side); (0, b): (side, 0).
            const int sx = a != 0 ? 0 : side, sy = a != 0 ? side : 0;
            if (blocked & bit(sx - a, sy - b)) s |= bit(sx, sy) | bit(a + sx, b + sy);
          }
        }
        successors[m - 1][blocked] = std::uint8_t(s);
      }
    }
  }
};

const CanonicalTable kCanonical;

}  // namespace

// Dijkstra from `goal` into dist (of type T, filled with `inf`); false if a
// distance reached `inf` (T too narrow).
template <class T>
bool DistanceTableBuilder::search(const GridMoves& moves, CellId goal, T* dist, T inf) {
  const std::size_t n = moves.size();
  // A cell is popped at most once with its final key and then pushes at most
  // four entries into each queue.
  orthogonal_.resize(4 * n + 1);
  diagonal_.resize(4 * n + 1);
  entered_.assign(n, 0);
  std::uint64_t* qo = orthogonal_.data();
  std::uint64_t* qd = diagonal_.data();
  std::uint8_t* entered = entered_.data();  // by which moves, at the final key
  std::size_t ho = 0, to = 0, hd = 0, td = 0;
  int delta[9];
  for (int m = 0; m < 9; ++m) delta[m] = moves.delta(m);
  // 4-connected paths must turn where no diagonal does it for them: no
  // pruning there (a breadth-first search).
  const bool canonical = moves.connectivity() == 8;

  dist[goal] = 0;
  entered[goal] = 0xFF;  // every move
  qo[to++] = std::uint64_t(goal);
  while (ho < to || hd < td) {
    std::uint64_t e;
    if (hd == td || (ho < to && qo[ho] <= qd[hd]))
      e = qo[ho++];
    else
      e = qd[hd++];
    const auto key = std::uint32_t(e >> 32);
    const auto c = CellId(std::uint32_t(e));
    if (dist[c] != key) continue;  // a stale entry
    std::uint32_t next = 0xFF;
    if (canonical && entered[c] != 0xFF) {
      const std::uint32_t around = moves.blocked_around(c) >> 1;
      next = 0;
      for (std::uint32_t in = entered[c]; in != 0; in &= in - 1)
        next |= kCanonical.successors[__builtin_ctz(in)][around];
    }
    next &= std::uint32_t(moves.mask(c)) >> 1;
    for (; next != 0; next &= next - 1) {
      const int m = __builtin_ctz(next) + 1;
      const CellId v = c + delta[m];
      const bool diagonal = m >= 5;
      const std::uint32_t nd = key + (diagonal ? kDiagonalCost : kOrthogonalCost);
      const std::uint32_t old = dist[v];
      if (nd < old) {
        dist[v] = T(nd);
        entered[v] = std::uint8_t(move_bit(m));
        if (diagonal)
          qd[td++] = (std::uint64_t(nd) << 32) | std::uint32_t(v);
        else
          qo[to++] = (std::uint64_t(nd) << 32) | std::uint32_t(v);
      } else if (old == inf) {
        return false;  // nd >= inf: T is too narrow for this map
      } else if (nd == old) {
        entered[v] |= std::uint8_t(move_bit(m));
      }
    }
  }
  return true;
}

DistanceTable DistanceTableBuilder::build(const GridMoves& moves, CellId goal) {
  DistanceTable table;
  table.goal_ = goal;
  // Most maps fit 16 bits. The search runs in a work array that stays in
  // cache from one table to the next; the table gets one sequential copy.
  narrow_.assign(moves.size(), DistanceTable::kNarrowUnreachable);
  if (search<std::uint16_t>(moves, goal, narrow_.data(), DistanceTable::kNarrowUnreachable)) {
    table.narrow_ = narrow_;
    return table;
  }
  table.wide_.assign(moves.size(), DistanceTable::kUnreachable);
  search<std::uint32_t>(moves, goal, table.wide_.data(), DistanceTable::kUnreachable);
  return table;
}

}  // namespace taut::pibt8
