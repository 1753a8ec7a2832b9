#pragma once
// Distance tables kept across generate() calls: one per distinct goal,
// shared by every agent with that goal. Windowed planning asks again with new
// goals on the same grid, so tables are reused, and the least recently used
// ones are dropped once the cache grows past its byte budget.
#include <cstdint>
#include <memory>
#include <vector>

#include "distance_table.hpp"
#include "grid_moves.hpp"

namespace taut::pibt8 {

class DistanceCache {
 public:
  // Forgets every table unless `moves` describes the grid the cache was built
  // on (same size, connectivity and fingerprint of the blocked cells).
  void attach(const Grid& grid, int connectivity);
  const GridMoves& moves() const { return moves_; }

  // Starts a query: tables fetched from now on count as in use.
  void begin_query() { ++epoch_; }
  // The table of `goal`, built if missing (`built` says so). The reference
  // stays valid until the next attach() or evict().
  const DistanceTable& get(CellId goal, bool& built);
  // Builds the missing tables of `goals` on up to `threads` threads (tables
  // are independent, so the result is the same for any thread count).
  // Returns how many were built.
  std::size_t prefetch(const std::vector<CellId>& goals, unsigned threads);
  // Drops least recently used tables not fetched in this query until at most
  // `budget_bytes` are held.
  void evict(std::size_t budget_bytes);

  std::size_t tables() const { return held_; }
  std::size_t bytes() const { return bytes_; }

 private:
  struct Slot {
    std::unique_ptr<DistanceTable> table;
    std::uint64_t last_used = 0;
  };
  std::uint64_t fingerprint_ = 0;
  bool attached_ = false;
  GridMoves moves_;
  DistanceTableBuilder builder_;
  std::vector<Slot> slots_;  // indexed by goal cell
  std::uint64_t epoch_ = 0;
  std::size_t held_ = 0;
  std::size_t bytes_ = 0;
};

}  // namespace taut::pibt8
