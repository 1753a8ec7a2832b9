#pragma once
// True shortest-path distances on the grid (octile: straight 1, diagonal
// sqrt 2, no corner cutting; or 4-connected) for the lifelong runner: whole
// tables per target cell, kept in a least-recently-used cache under a byte
// budget, and bounded searches for "the nearest cell with property P".
// Moves are symmetric, so a table of `target` gives distance(c, target).
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <unordered_map>
#include <vector>

#include "taut/core/grid.hpp"

namespace taut {

class TAUT_API GridDistances {
 public:
  static constexpr float kUnreachable = std::numeric_limits<float>::infinity();

  GridDistances(const Grid& grid, int connectivity, std::size_t budget_bytes);

  // Distance from `from` to `target` in cells (kUnreachable if none); builds
  // target's table if it is not cached.
  float distance(CellId from, CellId target);
  // The table of `target`, one float per cell; valid until the next call.
  const std::vector<float>& table(CellId target);

  // The cell nearest to `from` (by the same metric) for which accept(c) is
  // true, searching no farther than `max_distance`; kNoCell if none.
  CellId nearest(CellId from, const std::function<bool(CellId)>& accept,
                 float max_distance = kUnreachable);

  // The grid's cells `changed` (blocked or freed since): drops the tables
  // they touch (a table reaching one of them or a neighbour); returns how
  // many were dropped.
  std::size_t forget(const std::vector<CellId>& changed);

  int connectivity() const { return connectivity_; }
  std::size_t tables_built() const { return built_; }
  std::size_t tables_reused() const { return reused_; }
  std::size_t bytes() const { return cache_.size() * grid_.size() * sizeof(float); }

 private:
  struct Slot {
    std::vector<float> table;
    std::uint64_t last_used = 0;
  };
  // Dijkstra from `source`; stops early once accept() holds (if given).
  CellId search(CellId source, std::vector<float>& dist, const std::function<bool(CellId)>* accept,
                float max_distance);
  void evict();

  const Grid& grid_;
  int connectivity_;
  std::size_t budget_;
  std::unordered_map<CellId, Slot> cache_;
  std::uint64_t clock_ = 0;
  std::size_t built_ = 0, reused_ = 0;
  std::vector<float> scratch_;
  std::vector<CellId> touched_;
};

}  // namespace taut
