#pragma once
// Distance tables kept across generate() calls: one per distinct goal,
// shared by every agent with that goal. Windowed planning asks again with new
// goals on the same grid, so tables are reused, and the least recently used
// ones are dropped once the cache grows past its byte budget. Tables are lazy
// (distance_table.hpp): a query's tables are first searched, on several
// threads, only as far as the agents' starts, then grow as PIBT asks.
//
// The budget is on what the tables hold, not on what they might: a query is
// refused only when its tables, searched as far as the starts, do not fit.
// Past the budget while planning, relieve() drops the tables of earlier
// queries, then forgets the biggest of this query's searches (they are
// searched again, to the same values, when next asked).
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "distance_table.hpp"
#include "grid_moves.hpp"
#include "taut/core/deadline.hpp"
#include "taut/core/status.hpp"

namespace taut::pibt8 {

// The CPUs this process may run on (its affinity mask, so taskset and
// cgroup cpusets hold), at least 1.
unsigned available_cpus();

class DistanceCache {
 public:
  // Forgets every table unless `moves` describes the grid the cache was built
  // on (same size, connectivity, lanes and fingerprint of the blocked cells),
  // or the same map with cells closed or reopened (or lanes changed): then
  // each table is kept, repaired or dropped as the change touches it
  // (DistanceTable::update; counted in map_kept() and so on).
  void attach(const Grid& grid, int connectivity, const Lanes& lanes = {});
  const GridMoves& moves() const { return moves_; }

  // Starts a query: tables fetched from now on count as in use.
  void begin_query() { ++epoch_; }
  // Makes room for the tables of `goals` within `budget_bytes`, dropping
  // tables not in use; false (nothing changed) if even then they cannot
  // fit, with the bytes they would need in `needed`: the tables kept, and
  // what a new table holds before it searches. With `eager_threads` > 0 new
  // tables are completed as they are built (prefetch's `complete`), on that
  // many threads: each holds 2 bytes per cell, and only one open search per
  // thread exists at a time.
  bool reserve(const std::vector<CellId>& goals, std::size_t budget_bytes, std::size_t& needed,
               unsigned eager_threads = 0);
  // The table of `goal`, created (nothing expanded) if missing: `built`
  // says so. The reference stays valid until the next attach() or evict().
  const DistanceTable& get(CellId goal, bool& built);
  // Searches the tables of goals[i] until starts[i] is final, on up to
  // `threads` threads (one table per thread at a time, so the tables are
  // the same for any count). Timeout or Cancelled at the deadline (checked
  // every few thousand cells), OutOfMemory if a thread ran out of memory.
  // With `complete`, each table is then searched in full (eager).
  Status prefetch(const std::vector<CellId>& goals, const std::vector<CellId>& starts,
                  unsigned threads, const Deadline& deadline, bool complete = false);
  // Drops least recently used tables not fetched in this query until at most
  // `budget_bytes` are held.
  void evict(std::size_t budget_bytes);
  // Brings the tables back within `budget_bytes` when they hold more: drops
  // tables of earlier queries, then resets this query's biggest searches
  // until they hold at most half the budget. False when the budget cannot
  // hold the working set: the tables had been reset on the previous call
  // and have grown past it again since.
  bool relieve(std::size_t budget_bytes);
  // How many times relieve() has reset a table (tests, stats).
  std::size_t resets() const { return resets_; }

  std::size_t tables() const { return held_; }
  // A change of many cells (aisles closing) would have every table it
  // reaches searched again at once: those are kept stale instead (PIBT
  // ranks moves by them; the moves come from the new map, so plans stay
  // legal) and searched again over the next queries, at most `budget` a
  // query (none in the query right after the change), the tables whose
  // agents' starts they do not reach first, whatever the budget. Call
  // after begin_query(); returns how many were dropped to be searched anew.
  std::size_t refresh_stale(const std::vector<CellId>& goals, const std::vector<CellId>& starts,
                            std::size_t budget);
  std::size_t stale() const { return stale_; }
  // Tables through map changes so far: untouched, repaired, dropped.
  std::size_t map_kept() const { return map_kept_; }
  std::size_t map_repaired() const { return map_repaired_; }
  std::size_t map_dropped() const { return map_dropped_; }
  std::size_t bytes() const;

 private:
  struct Slot {
    std::unique_ptr<DistanceTable> table;
    std::uint64_t last_used = 0;
    bool stale = false;  // exact for the map before a change: searched again soon
  };
  std::uint64_t fingerprint_ = 0;
  bool attached_ = false;
  GridMoves moves_;
  DistanceTable::Pools pools_;  // before slots_: outlives the tables
  // By goal cell (a map, not a vector of all cells: a query touches only
  // the memory of its own goals).
  std::unordered_map<CellId, Slot> slots_;
  std::uint64_t epoch_ = 0;
  std::size_t held_ = 0;
  std::size_t resets_ = 0;
  bool relieved_ = false;  // the last relieve() call reset tables
  std::size_t map_kept_ = 0, map_repaired_ = 0, map_dropped_ = 0;
  std::size_t stale_ = 0;
  bool just_changed_ = false;  // the last attach() marked tables stale
};

}  // namespace taut::pibt8
