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

DistanceTable::DistanceTable(const GridMoves& moves, CellId goal)
    : moves_(&moves), goal_(goal), narrow_(moves.size(), kNarrowUnreachable),
      entered_(moves.size(), 0) {
  narrow_[goal] = 0;
  entered_[goal] = 0xFF;  // every move
  orthogonal_.push_back(std::uint64_t(goal));
}

std::size_t DistanceTable::bytes() const {
  return narrow_.capacity() * sizeof(std::uint16_t) + wide_.capacity() * sizeof(std::uint32_t) +
         entered_.capacity() +
         (orthogonal_.capacity() + diagonal_.capacity()) * sizeof(std::uint64_t);
}

void DistanceTable::store(CellId v, std::uint32_t d) const {
  if (wide_.empty()) {
    if (d < kNarrowUnreachable) {
      narrow_[v] = std::uint16_t(d);
      return;
    }
    // The map's distances outgrow 16 bits: widen once.
    wide_.resize(narrow_.size());
    for (std::size_t k = 0; k < narrow_.size(); ++k)
      wide_[k] = narrow_[k] == kNarrowUnreachable ? kUnreachable : narrow_[k];
    std::vector<std::uint16_t>().swap(narrow_);
  }
  wide_[v] = d;
}

void DistanceTable::finish() const {
  settled_ = kUnreachable;
  std::vector<std::uint8_t>().swap(entered_);
  std::vector<std::uint64_t>().swap(orthogonal_);
  std::vector<std::uint64_t>().swap(diagonal_);
  head_orthogonal_ = head_diagonal_ = 0;
}

void DistanceTable::pop() const {
  const bool from_orthogonal =
      head_diagonal_ == diagonal_.size() ||
      (head_orthogonal_ < orthogonal_.size() &&
       orthogonal_[head_orthogonal_] <= diagonal_[head_diagonal_]);
  const std::uint64_t e =
      from_orthogonal ? orthogonal_[head_orthogonal_++] : diagonal_[head_diagonal_++];
  const auto key = std::uint32_t(e >> 32);
  const auto c = CellId(std::uint32_t(e));
  if (raw(c) != key) return;  // a stale entry
  const GridMoves& moves = *moves_;
  std::uint32_t next = 0xFF;
  // 4-connected paths must turn where no diagonal does it for them: no
  // pruning there (a breadth-first search).
  if (moves.connectivity() == 8 && entered_[c] != 0xFF) {
    const std::uint32_t around = moves.blocked_around(c) >> 1;
    next = 0;
    for (std::uint32_t in = entered_[c]; in != 0; in &= in - 1)
      next |= kCanonical.successors[__builtin_ctz(in)][around];
  }
  next &= std::uint32_t(moves.mask(c)) >> 1;
  for (; next != 0; next &= next - 1) {
    const int m = __builtin_ctz(next) + 1;
    const CellId v = moves.target(c, m);
    const bool diagonal = m >= 5;
    const std::uint32_t nd = key + (diagonal ? kDiagonalCost : kOrthogonalCost);
    const std::uint32_t old = raw(v);
    if (nd < old) {
      store(v, nd);
      entered_[v] = std::uint8_t(move_bit(m));
      (diagonal ? diagonal_ : orthogonal_).push_back((std::uint64_t(nd) << 32) | std::uint32_t(v));
    } else if (nd == old) {
      entered_[v] |= std::uint8_t(move_bit(m));
    }
  }
}

bool DistanceTable::expand(CellId c, const Deadline* deadline) const {
  for (std::uint32_t budget = 0;; ++budget) {
    // Drop what was popped once it is most of a queue (keeps the memory of
    // an open search to its frontier).
    for (auto* q : {&orthogonal_, &diagonal_}) {
      std::size_t& head = q == &orthogonal_ ? head_orthogonal_ : head_diagonal_;
      if (head > 4096 && head * 2 > q->size()) {
        q->erase(q->begin(), q->begin() + std::ptrdiff_t(head));
        head = 0;
      }
    }
    const bool empty_o = head_orthogonal_ == orthogonal_.size();
    const bool empty_d = head_diagonal_ == diagonal_.size();
    if (empty_o && empty_d) {
      finish();
      return true;
    }
    const std::uint64_t front =
        empty_d ? orthogonal_[head_orthogonal_]
                : empty_o ? diagonal_[head_diagonal_]
                          : std::min(orthogonal_[head_orthogonal_], diagonal_[head_diagonal_]);
    settled_ = std::uint32_t(front >> 32);
    if (c != kNoCell && raw(c) <= settled_) return true;
    if (deadline && (budget & 4095) == 4095 && deadline->expired()) return false;
    pop();
  }
}

std::uint32_t DistanceTable::settle(CellId c) const {
  if (!is_complete()) expand(c, nullptr);
  return c == kNoCell ? kUnreachable : raw(c);
}

bool DistanceTable::settle_before(CellId c, const Deadline& deadline) const {
  if (is_complete() || raw(c) <= settled_) return true;
  return expand(c, &deadline);
}

}  // namespace taut::pibt8
