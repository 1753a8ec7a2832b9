#include "distance_table.hpp"

#include <algorithm>
#include <cstdlib>
#include <new>
#include <type_traits>

namespace taut::pibt8 {

namespace {

// Tiles per chunk: 8 narrow tiles are 1.6 KB (a table wastes at most one
// partly used chunk).
constexpr std::size_t kTilesPerChunk = 8;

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
  // The successors of a cell entered by the moves `entered` (0xFF: every
  // move, the goal).
  std::uint32_t of(std::uint32_t entered, std::uint32_t around) const {
    if (entered == 0xFF) return 0xFF;
    std::uint32_t s = 0;
    for (; entered != 0; entered &= entered - 1) s |= successors[__builtin_ctz(entered)][around];
    return s;
  }
};

const CanonicalTable kCanonical;

}  // namespace

DistanceTable::TileIndex::TileIndex(std::size_t tiles) {
  if (tiles < 0xFFFF)
    small.assign(tiles, 0);
  else
    large.assign(tiles, 0);
}

void DistanceTable::TileIndex::set(std::uint32_t tile, std::uint32_t i) {
  if (small.empty())
    large[tile] = i;
  else
    small[tile] = std::uint16_t(i);
}

DistanceTable::Pools::Pools()
    : narrow(sizeof(NarrowTile) * kTilesPerChunk), wide(sizeof(WideTile) * kTilesPerChunk) {}

DistanceTable::DistanceTable(const GridMoves& moves, CellId goal, Pools* pools)
    : moves_(&moves), goal_(goal), pools_(pools), index_(moves.tiles()) {
  head_.fill(kNoEntry);
}
DistanceTable::DistanceTable(DistanceTable&&) noexcept = default;
DistanceTable& DistanceTable::operator=(DistanceTable&&) noexcept = default;
DistanceTable::~DistanceTable() = default;

std::size_t DistanceTable::bytes() const {
  return narrow_chunks_.size() * kTilesPerChunk * sizeof(NarrowTile) +
         wide_chunks_.size() * kTilesPerChunk * sizeof(WideTile) +
         (narrow_.capacity() + wide_tiles_.capacity()) * sizeof(void*) + index_.bytes() +
         entries_.capacity() * sizeof(Entry) + late_.capacity() * sizeof(late_[0]) +
         flat_.capacity() * sizeof(flat_[0]) + flat_wide_.capacity() * sizeof(flat_wide_[0]);
}

template <class T>
T* DistanceTable::tile(std::vector<T*>& tiles, std::vector<Chunk<T>>& chunks,
                       std::uint32_t index) const {
  if (chunk_used_ == kTilesPerChunk || chunks.empty()) {
    // Uninitialised: only the tiles handed out are ever touched.
    ChunkPool* pool = nullptr;
    if (pools_) pool = std::is_same_v<T, NarrowTile> ? &pools_->narrow : &pools_->wide;
    T* memory = pool ? static_cast<T*>(pool->allocate()) : new T[kTilesPerChunk];
    if (pool)
      for (std::size_t k = 0; k < kTilesPerChunk; ++k) new (memory + k) T;
    Chunk<T> chunk(memory, ChunkDeleter<T>{pool});
    chunks.push_back(std::move(chunk));
    chunk_used_ = 0;
  }
  T* t = &chunks.back()[chunk_used_++];
  t->expanded = 0;
  std::fill(std::begin(t->entered), std::end(t->entered), std::uint8_t(0));
  std::fill(std::begin(t->value), std::end(t->value), typename T::value_type(~0u));
  tiles.push_back(t);
  if (index != kNoEntry) index_.set(index, std::uint32_t(tiles.size()));
  return t;
}

void DistanceTable::widen() const {
  // Distances may outgrow 16 bits: widen every tile once, in the same order
  // (the index stays).
  std::vector<NarrowTile*> narrow;
  narrow.swap(narrow_);
  std::vector<Chunk<NarrowTile>> chunks;
  chunks.swap(narrow_chunks_);
  wide_ = true;
  chunk_used_ = kTilesPerChunk;
  for (const NarrowTile* n : narrow) {
    WideTile* w = tile(wide_tiles_, wide_chunks_, kNoEntry);
    w->expanded = n->expanded;
    for (int i = 0; i < 64; ++i) {
      w->entered[i] = n->entered[i];
      w->value[i] = n->value[i] == kNarrowUnreachable ? kUnreachable : n->value[i];
    }
  }
}

std::uint32_t DistanceTable::heuristic(int x, int y) const {
  if (target_x_ < 0) return 0;  // no target: Dijkstra
  const auto dx = std::uint32_t(std::abs(x - target_x_));
  const auto dy = std::uint32_t(std::abs(y - target_y_));
  if (moves_->connectivity() == 4) return kOrthogonalCost * (dx + dy);
  const std::uint32_t lo = std::min(dx, dy), hi = std::max(dx, dy);
  return kDiagonalCost * lo + kOrthogonalCost * (hi - lo);
}

void DistanceTable::push(CellId c, std::uint64_t key) const {
  std::uint32_t e = free_entry_;
  if (e != kNoEntry) {
    free_entry_ = entries_[e].next;
  } else {
    e = std::uint32_t(entries_.size());
    entries_.push_back({});
  }
  std::uint32_t& head = head_[key % kBuckets];
  entries_[e] = {c, head};
  head = e;
  ++queued_;
}

void DistanceTable::start(CellId target) const {
  started_ = true;
  if (target != kNoCell) {
    target_x_ = moves_->x_of(target);
    target_y_ = moves_->y_of(target);
  }
  const std::uint32_t s = moves_->slot(goal_);
  NarrowTile* t = tile(narrow_, narrow_chunks_, s >> 6);
  t->value[s & 63] = 0;
  t->entered[s & 63] = 0xFF;  // every move
  min_key_ = heuristic(moves_->x_of(goal_), moves_->y_of(goal_));
  push(goal_, min_key_);
}

void DistanceTable::finish() const {
  complete_ = true;
  std::vector<Entry>().swap(entries_);
  std::vector<std::pair<CellId, std::uint32_t>>().swap(late_);
  free_entry_ = kNoEntry;
  head_.fill(kNoEntry);
  queued_ = 0;
  compact();
}

void DistanceTable::compact() const {
  // The final values of the tiles reached, by slot; the rest unreachable.
  const auto flatten = [&](const auto& tiles, auto& flat, auto unreachable) {
    flat.assign(moves_->tiles() * 64, unreachable);
    for (std::uint32_t tile = 0; tile < moves_->tiles(); ++tile) {
      const std::uint32_t i = index_.get(tile);
      if (!i) continue;
      const auto* t = tiles[i - 1];
      for (unsigned k = 0; k < 64; ++k)
        if (t->expanded >> k & 1) flat[std::size_t(tile) * 64 + k] = t->value[k];
    }
  };
  if (wide_)
    flatten(wide_tiles_, flat_wide_, kUnreachable);
  else
    flatten(narrow_, flat_, kNarrowUnreachable);
  std::vector<NarrowTile*>().swap(narrow_);
  std::vector<WideTile*>().swap(wide_tiles_);
  std::vector<Chunk<NarrowTile>>().swap(narrow_chunks_);
  std::vector<Chunk<WideTile>>().swap(wide_chunks_);
  index_ = TileIndex(0);
}

// Relaxes the moves `next` (bits 0..7) out of u, final at value g.
template <class T>
void DistanceTable::relax(std::vector<T*>& tiles, CellId u, std::uint32_t g,
                          std::uint32_t next) const {
  const GridMoves& moves = *moves_;
  const bool canonical = moves.connectivity() == 8 && !moves.directed();
  const int x = u % moves.width(), y = u / moves.width();
  for (; next != 0; next &= next - 1) {
    const int m = __builtin_ctz(next) + 1;
    const CellId v = moves.target(u, m);
    const std::uint32_t sv = moves.slot(v);
    T* t = find(tiles, sv >> 6);
    if (!t) {
      if constexpr (std::is_same_v<T, NarrowTile>)
        t = tile(tiles, narrow_chunks_, sv >> 6);
      else
        t = tile(tiles, wide_chunks_, sv >> 6);
    }
    const unsigned k = sv & 63;
    const std::uint32_t nd = g + (is_diagonal(m) ? kDiagonalCost : kOrthogonalCost);
    const std::uint32_t old = t->value[k];
    const auto bit = std::uint8_t(move_bit(m));
    if (t->expanded >> k & 1) {
      // Final already, now reached at its value by another move: an equal
      // key let it be expanded before this cell. It owes the canonical
      // successors of that move too (none was expanded wrongly meanwhile:
      // their keys are no smaller than the current one). This happens
      // often; without it the tests found no wrong value (other equal paths
      // cover), but the argument that every value is exact needs it.
      if (canonical && nd == old && !(t->entered[k] & bit)) {
        const std::uint32_t around = moves.blocked_around(v) >> 1;
        const std::uint32_t had = kCanonical.of(t->entered[k], around);
        t->entered[k] |= bit;
        const std::uint32_t owed =
            kCanonical.successors[m - 1][around] & ~had &
            (std::uint32_t(moves.reverse_mask(v)) >> 1);
        if (owed != 0) late_.emplace_back(v, owed);
      }
      continue;
    }
    if (nd < old) {
      t->value[k] = typename T::value_type(nd);
      t->entered[k] = bit;
      push(v, std::uint64_t(nd) + heuristic(x + kMoves[m].dx, y + kMoves[m].dy));
    } else if (nd == old) {
      t->entered[k] |= bit;
    }
  }
}

template <class T>
DistanceTable::Run DistanceTable::search(std::vector<T*>& tiles, CellId c,
                                         const Deadline* deadline) const {
  const GridMoves& moves = *moves_;
  const bool canonical = moves.connectivity() == 8 && !moves.directed();
  const std::uint32_t want = c == kNoCell ? 0 : moves.slot(c);
  for (std::uint32_t budget = 0;; ++budget) {
    if (c != kNoCell) {
      const T* t = find(tiles, want >> 6);
      if (t && (t->expanded >> (want & 63) & 1)) return Run::Done;
    }
    if (queued_ == 0) {
      finish();
      return Run::Done;
    }
    if (deadline && (budget & 4095) == 4095 && deadline->expired()) return Run::Expired;
    // Keys only grow (the heuristic is consistent) and lie within 2 * 41 of
    // the smallest: the next non-empty bucket holds the smallest.
    while (head_[min_key_ % kBuckets] == kNoEntry) ++min_key_;
    // Every value stored while expanding this key is at most key + 41.
    if constexpr (std::is_same_v<T, NarrowTile>)
      if (min_key_ + kDiagonalCost >= kNarrowUnreachable) return Run::Widen;
    std::uint32_t& head = head_[min_key_ % kBuckets];
    const std::uint32_t e = head;
    const CellId u = entries_[e].cell;
    head = entries_[e].next;
    entries_[e].next = free_entry_;
    free_entry_ = e;
    --queued_;
    const std::uint32_t su = moves.slot(u);
    T* t = find(tiles, su >> 6);
    const unsigned k = su & 63;
    if (t->expanded >> k & 1) continue;  // a stale entry
    t->expanded |= std::uint64_t(1) << k;
    ++expanded_;
    // Backwards from the goal: the cells that may move into u.
    std::uint32_t next = std::uint32_t(moves.reverse_mask(u)) >> 1;
    // 4-connected paths must turn where no diagonal does it for them, and
    // one-way corridors break the symmetry canonical orders rely on: no
    // pruning there.
    if (canonical) next &= kCanonical.of(t->entered[k], moves.blocked_around(u) >> 1);
    relax(tiles, u, t->value[k], next);
    while (!late_.empty()) {
      const auto [v, owed] = late_.back();
      late_.pop_back();
      const std::uint32_t sv = moves.slot(v);
      relax(tiles, v, find(tiles, sv >> 6)->value[sv & 63], owed);
    }
  }
}

bool DistanceTable::expand(CellId c, const Deadline* deadline) const {
  if (!started_) start(c);
  for (;;) {
    const Run r = wide_ ? search(wide_tiles_, c, deadline) : search(narrow_, c, deadline);
    if (r == Run::Widen) {
      widen();
      continue;
    }
    return r == Run::Done;
  }
}

std::uint32_t DistanceTable::settle(CellId c) const {
  if (!complete_) expand(c, nullptr);
  if (c == kNoCell) return kUnreachable;
  const std::uint32_t s = moves_->slot(c);
  if (complete_) return final_value(s);
  if (wide_) {
    const WideTile* t = find(wide_tiles_, s >> 6);
    return t && (t->expanded >> (s & 63) & 1) ? t->value[s & 63] : kUnreachable;
  }
  const NarrowTile* t = find(narrow_, s >> 6);
  return t && (t->expanded >> (s & 63) & 1) ? t->value[s & 63] : kUnreachable;
}

void DistanceTable::complete() const {
  if (!complete_) expand(kNoCell, nullptr);
}

bool DistanceTable::settle_before(CellId c, const Deadline& deadline) const {
  if (complete_) return true;
  return expand(c, &deadline);
}

}  // namespace taut::pibt8
