#pragma once
// Octile distance tables for PIBT's candidate ordering:
// the shortest-path distance from every cell to one goal over the legal
// moves (diagonal sqrt(2), no corner cutting; or 4-connected).
//
// Costs are integers, orthogonal 29 and diagonal 41 (41/29 = 1.41379 is
// within 0.03 % of sqrt(2)), so a distance in cells is value / 29.
//
// Lazy and goal-directed: a resumable reverse search (Silver, "Cooperative
// Pathfinding", AIIDE 2005, as lacam2 keeps its tables lazy). The search
// runs A* from the goal toward the first cell asked for (the agent's start),
// with the octile (or Manhattan) distance to that cell as its heuristic,
// which is consistent, so a cell's value is exact once it is expanded. A
// lookup of a cell not expanded yet resumes the same search until that cell
// is: a trip pays for a corridor around its shortest paths, not for the disk
// of cells as far from the goal as its start, and the values read are the
// exact distances whatever was expanded before (so the tables, and the plans,
// are the same for any order of lookups and any thread count). With a
// consistent heuristic and edge costs of at most 41, every queued key lies
// within 2 * 41 of the smallest, so the queue is a ring of buckets, each a
// last-in-first-out list (deeper nodes first among equal keys). On the
// 8-connected grid it expands only canonical successors (diagonals before
// orthogonal moves, Sturtevant and Rabin, IJCAI 2016): about two per cell
// instead of eight. With one-way corridors (grid_moves.hpp) the moves are
// directed: the search follows them backwards (GridMoves::reverse_mask)
// and expands every successor.
//
// Storage is sparse while the search runs: the map is cut into 8 x 8 tiles, and a tile's values
// (uint16, or uint32 once a distance may not fit), entering moves and
// expanded bits are
// allocated, from chunks owned by the table (taken from its cache's pools,
// chunk_pool.hpp, when it has one), when the search first reaches
// it, so a table costs memory, and first-touch page faults, only where its
// search went. A table whose search has ended is compacted into one flat
// array of values (2 bytes per cell, or 4 if wide), so complete tables kept
// for a long run cost no more than plain Dijkstra tables.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "chunk_pool.hpp"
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
  // values, entering moves and expanded bits (3.1), the tile pointers (0.1)
  // and the queue (under 2 on the maps it was sized on).
  static constexpr std::size_t kOpenBytesPerCell = 5;

  // Tile memory shared by the tables of one cache (it must outlive them).
  struct Pools {
    Pools();
    ChunkPool narrow, wide;
  };

  // A search from `goal`; nothing is expanded yet. `moves` (and `pools`, if
  // any; without, tiles come from operator new) must outlive it.
  DistanceTable(const GridMoves& moves, CellId goal, Pools* pools = nullptr);
  DistanceTable(DistanceTable&&) noexcept;
  DistanceTable& operator=(DistanceTable&&) noexcept;
  ~DistanceTable();

  CellId goal() const { return goal_; }
  // The exact integer distance of cell c to the goal, or kUnreachable.
  // Expands the search as far as needed: not safe to call on one table from
  // two threads at once.
  std::uint32_t at(CellId c) const {
    const std::uint32_t s = moves_->slot(c);
    if (complete_) return final_value(s);
    if (const std::uint32_t i = index_.get(s >> 6)) {
      if (!wide_) {
        const NarrowTile* t = narrow_[i - 1];
        if (t->expanded >> (s & 63) & 1) return t->value[s & 63];
      } else {
        const WideTile* t = wide_tiles_[i - 1];
        if (t->expanded >> (s & 63) & 1) return t->value[s & 63];
      }
    }
    return settle(c);
  }
  bool reachable(CellId c) const { return at(c) != kUnreachable; }
  // The distance in cell units (orthogonal step = 1).
  double cells(CellId c) const { return at(c) / double(kOrthogonalCost); }

  // Expands until c is final, or the deadline passes (checked every few
  // thousand cells); true iff c is final.
  bool settle_before(CellId c, const Deadline& deadline) const;
  // Expands everything (an eager table).
  void complete() const;
  bool is_complete() const { return complete_; }
  // Forgets everything searched (its memory goes back to the pools): the
  // next lookup searches again, to the same exact values.
  void reset() { *this = DistanceTable(*moves_, goal_, pools_); }
  // Bytes any table of `moves` holds before it searches (its tile index).
  static std::size_t fixed_bytes(const GridMoves& moves) { return TileIndex(moves.tiles()).bytes(); }
  bool wide() const { return wide_; }
  std::size_t bytes() const;

  // The map changed under the table (its GridMoves now describe the new
  // grid); `changed` are the cells whose moves in or out changed. Whether
  // the table still holds exact values: Untouched (nothing it searched is
  // near a change), Repaired (a complete table whose values were brought
  // up to date where the change moved them: the cells that lost their
  // shortest paths get new ones, the cells a new move shortens get them;
  // the rest keeps its values), or Stale (reset() it: a search still open
  // near a change, a change of more than a few hundred cells that reaches
  // it, or a repair that would cover much of the map).
  enum class Update { Untouched, Repaired, Stale };
  static constexpr std::size_t kRepairCells = 256;  // repaired only for changes of at most this many cells
  struct RepairScratch {
    std::vector<std::uint8_t> mark;  // by cell: 1 in the changed set, 2 queued
    std::vector<CellId> cells;
  };
  Update update(const std::vector<CellId>& changed, RepairScratch& scratch);
  // Cells expanded so far (each once).
  std::size_t expanded() const { return expanded_; }

 private:
  template <class Value>
  struct Tile {
    using value_type = Value;
    std::uint64_t expanded;     // bit k: cell k is final
    std::uint8_t entered[64];   // the moves cell k was reached by at its value
    Value value[64];
  };
  using NarrowTile = Tile<std::uint16_t>;
  using WideTile = Tile<std::uint32_t>;
  enum class Run { Done, Expired, Widen };
  // A chunk of tiles, returned to its pool (or deleted) with the table.
  template <class T>
  struct ChunkDeleter {
    ChunkPool* pool = nullptr;
    void operator()(T* p) const {
      if (pool)
        pool->release(p);
      else
        delete[] p;
    }
  };
  template <class T>
  using Chunk = std::unique_ptr<T[], ChunkDeleter<T>>;
  // Tile -> 1 + its place in the tiles reached (0: not reached), in 16 bits
  // where the map has few enough tiles (2 bytes per 64 cells per table).
  struct TileIndex {
    std::vector<std::uint16_t> small;
    std::vector<std::uint32_t> large;
    explicit TileIndex(std::size_t tiles);
    std::uint32_t get(std::uint32_t tile) const { return small.empty() ? large[tile] : small[tile]; }
    void set(std::uint32_t tile, std::uint32_t i);
    std::size_t bytes() const { return small.capacity() * 2 + large.capacity() * 4; }
  };
  static constexpr std::uint32_t kNoEntry = 0xFFFFFFFFu;
  static constexpr std::size_t kBuckets = 128;  // > 2 * kDiagonalCost
  struct Entry {
    CellId cell;
    std::uint32_t next;
  };

  std::uint32_t settle(CellId c) const;
  std::uint32_t final_value(std::uint32_t slot) const {
    if (wide_) return flat_wide_[slot];
    const std::uint16_t v = flat_[slot];
    return v == kNarrowUnreachable ? kUnreachable : v;
  }
  void compact() const;
  // Expands until c (kNoCell: nothing) is final or the queue is empty; false
  // if the deadline passed first.
  bool expand(CellId c, const Deadline* deadline) const;
  template <class T>
  T* find(const std::vector<T*>& tiles, std::uint32_t tile) const {
    const std::uint32_t i = index_.get(tile);
    return i ? tiles[i - 1] : nullptr;
  }
  template <class T>
  Run search(std::vector<T*>& tiles, CellId c, const Deadline* deadline) const;
  template <class T>
  void relax(std::vector<T*>& tiles, CellId u, std::uint32_t g, std::uint32_t moves) const;
  template <class T>
  T* tile(std::vector<T*>& tiles, std::vector<Chunk<T>>& chunks,
          std::uint32_t index) const;
  void start(CellId target) const;
  void widen() const;
  std::uint32_t heuristic(int x, int y) const;
  void push(CellId c, std::uint64_t key) const;
  void finish() const;
  std::uint32_t value_at(CellId c) const { return final_value(moves_->slot(c)); }
  bool set_value(CellId c, std::uint32_t v);

  const GridMoves* moves_;
  CellId goal_;
  Pools* pools_;
  // The search state, changed by the const lookups.
  mutable bool started_ = false, complete_ = false, wide_ = false;
  mutable int target_x_ = -1, target_y_ = -1;  // -1: no heuristic
  mutable TileIndex index_;
  mutable std::vector<NarrowTile*> narrow_;  // the tiles reached, in order
  mutable std::vector<WideTile*> wide_tiles_;
  mutable std::vector<Chunk<NarrowTile>> narrow_chunks_;
  mutable std::vector<Chunk<WideTile>> wide_chunks_;
  mutable std::size_t chunk_used_ = 0;  // tiles used in the last chunk
  mutable std::vector<Entry> entries_;  // the queue's lists, and free ones
  mutable std::uint32_t free_entry_ = kNoEntry;
  mutable std::array<std::uint32_t, kBuckets> head_{};
  mutable std::uint64_t min_key_ = 0;  // no queued key is smaller
  mutable std::size_t queued_ = 0;
  mutable std::size_t expanded_ = 0;
  // Cells reached again, after their expansion, by another move at the
  // same value, and the successors that move adds (see relax()).
  mutable std::vector<std::pair<CellId, std::uint32_t>> late_;
  // The values by slot once the search has ended (the tiles are freed).
  mutable std::vector<std::uint16_t> flat_;
  mutable std::vector<std::uint32_t> flat_wide_;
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
