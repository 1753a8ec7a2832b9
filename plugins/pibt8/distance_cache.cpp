#include "distance_cache.hpp"

#include <sched.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <string>
#include <system_error>
#include <thread>

namespace taut::pibt8 {

namespace {
// FNV-1a over the size, the connectivity and the blocked cells.
std::uint64_t grid_fingerprint(const Grid& grid, int connectivity) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](std::uint64_t v) {
    h ^= v;
    h *= 1099511628211ull;
  };
  mix(std::uint64_t(grid.width()));
  mix(std::uint64_t(grid.height()));
  mix(std::uint64_t(connectivity));
  for (int y = 0; y < grid.height(); ++y) {
    std::uint64_t word = 0;
    for (int x = 0; x < grid.width(); ++x) {
      word = (word << 1) | (grid.blocked(x, y) ? 1u : 0u);
      if ((x & 63) == 63) {
        mix(word);
        word = 0;
      }
    }
    mix(word);
  }
  return h;
}
}  // namespace

unsigned available_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

void DistanceCache::attach(const Grid& grid, int connectivity, const Lanes& lanes) {
  const std::uint64_t f =
      grid_fingerprint(grid, connectivity) ^
      (lanes.on() ? (std::uint64_t(std::uint32_t(lanes.rows)) << 40 ^
                     std::uint64_t(std::uint32_t(lanes.columns)) << 20 ^ 1u)
                  : 0u);
  if (attached_ && f == fingerprint_ && moves_.width() == grid.width() &&
      moves_.height() == grid.height())
    return;
  const bool same_frame = attached_ && moves_.width() == grid.width() && moves_.height() == grid.height() &&
                          moves_.connectivity() == connectivity;
  fingerprint_ = f;
  attached_ = true;
  if (!same_frame) {
    slots_.clear();
    moves_ = GridMoves(grid, connectivity, lanes);
    held_ = 0;
    return;
  }
  // The same map with cells closed or reopened: the tables read the new
  // moves from here on, and only those the change touches are updated or
  // dropped (DistanceTable::update).
  GridMoves old = std::move(moves_);
  moves_ = GridMoves(grid, connectivity, lanes);
  std::vector<CellId> changed;
  for (CellId c = 0; c < CellId(moves_.size()); ++c)
    if (old.mask(c) != moves_.mask(c) || old.reverse_mask(c) != moves_.reverse_mask(c)) changed.push_back(c);
  DistanceTable::RepairScratch scratch;
  for (auto it = slots_.begin(); it != slots_.end();) {
    const DistanceTable::Update u =
        it->second.table ? it->second.table->update(changed, scratch) : DistanceTable::Update::Untouched;
    const bool many = changed.size() > DistanceTable::kRepairCells;
    if (u == DistanceTable::Update::Stale && many && it->second.table->is_complete() &&
        moves_.mask(it->first) != 0) {
      stale_ += !it->second.stale;
      it->second.stale = true;
      just_changed_ = true;
      ++it;
      continue;
    }
    if (u == DistanceTable::Update::Stale) {
      stale_ -= it->second.stale;
      it = slots_.erase(it);
      --held_;
      ++map_dropped_;
      continue;
    }
    map_repaired_ += u == DistanceTable::Update::Repaired;
    map_kept_ += u == DistanceTable::Update::Untouched;
    ++it;
  }
}

std::size_t DistanceCache::bytes() const {
  std::size_t total = 0;
  for (const auto& [goal, s] : slots_)
    if (s.table) total += s.table->bytes();
  return total;
}

bool DistanceCache::reserve(const std::vector<CellId>& goals, std::size_t budget_bytes,
                            std::size_t& needed, unsigned eager_threads) {
  std::vector<CellId> distinct(goals);
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  std::size_t fresh = 0, kept = 0;
  for (CellId g : distinct) {
    const auto it = slots_.find(g);
    if (it != slots_.end() && it->second.table) {
      it->second.last_used = epoch_;  // in use: never evicted below
      kept += it->second.table->bytes();
    } else {
      ++fresh;
    }
  }
  needed = kept + (eager_threads > 0
                       ? fresh * moves_.tiles() * 64 * sizeof(std::uint16_t) +
                             std::min<std::size_t>(fresh, eager_threads) * moves_.size() *
                                 DistanceTable::kOpenBytesPerCell
                       : fresh * DistanceTable::fixed_bytes(moves_));
  if (needed > budget_bytes) return false;
  evict(budget_bytes - (needed - kept));
  return true;
}

std::size_t DistanceCache::refresh_stale(const std::vector<CellId>& goals, const std::vector<CellId>& starts,
                                         std::size_t budget) {
  if (stale_ == 0) return 0;
  // The query right after the change pays for the change already: only the
  // tables it cannot do without.
  if (just_changed_) budget = 0;
  just_changed_ = false;
  std::size_t dropped = 0;
  auto drop = [&](CellId g) {
    const auto it = slots_.find(g);
    if (it == slots_.end() || !it->second.stale) return;
    slots_.erase(it);
    --held_;
    --stale_;
    ++dropped;
    ++map_dropped_;
  };
  for (std::size_t i = 0; i < goals.size(); ++i) {  // a start it does not reach: at once
    const auto it = slots_.find(goals[i]);
    if (it != slots_.end() && it->second.stale && !it->second.table->reachable(starts[i])) drop(goals[i]);
  }
  for (std::size_t i = 0; i < goals.size() && dropped < budget; ++i) drop(goals[i]);
  return dropped;
}

const DistanceTable& DistanceCache::get(CellId goal, bool& built) {
  Slot& s = slots_[goal];
  built = !s.table;
  if (built) {
    s.table = std::make_unique<DistanceTable>(moves_, goal, &pools_);
    ++held_;
  }
  s.last_used = epoch_;
  return *s.table;
}

Status DistanceCache::prefetch(const std::vector<CellId>& goals, const std::vector<CellId>& starts,
                               unsigned threads, const Deadline& deadline, bool complete) {
  // One task per distinct goal: its table, searched to each of its starts.
  std::vector<std::pair<CellId, CellId>> pairs;
  for (std::size_t i = 0; i < goals.size(); ++i) pairs.emplace_back(goals[i], starts[i]);
  std::sort(pairs.begin(), pairs.end());
  std::vector<std::size_t> first;  // task k: pairs[first[k], first[k + 1])
  for (std::size_t k = 0; k < pairs.size(); ++k)
    if (k == 0 || pairs[k].first != pairs[k - 1].first) first.push_back(k);
  first.push_back(pairs.size());
  const std::size_t tasks = first.size() - 1;
  std::vector<const DistanceTable*> table(tasks);
  for (std::size_t k = 0; k < tasks; ++k) {
    bool built = false;
    table[k] = &get(pairs[first[k]].first, built);
  }
  const unsigned workers = std::max(1u, std::min<unsigned>(threads, unsigned(tasks / 8)));
  std::atomic<bool> stop{false}, expired{false};
  // Tasks are taken one at a time by whichever worker is free (a worker
  // descheduled on a shared machine holds up no one); each table is
  // searched by one thread, and its values are exact, so the result is the
  // same for any count and any interleaving.
  std::atomic<std::size_t> next_task{0};
  std::vector<std::exception_ptr> errors(workers);
  auto work = [&](unsigned w) {
    try {
      for (std::size_t k = next_task++; k < tasks && !stop.load(std::memory_order_relaxed);
           k = next_task++) {
        if (deadline.expired()) {  // also before small tables, which finish between checks
          expired = true;
          stop = true;
          return;
        }
        for (std::size_t p = first[k]; p < first[k + 1]; ++p) {
          if (!table[k]->settle_before(pairs[p].second, deadline)) {
            expired = true;
            stop = true;
            return;
          }
        }
        if (complete) table[k]->complete();
      }
    } catch (...) {
      errors[w] = std::current_exception();
      stop = true;
    }
  };
  std::vector<std::thread> pool;
  try {
    for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work, w);
  } catch (const std::system_error&) {
    // No more threads: the ones started and this one do the work.
  }
  work(0);
  for (auto& t : pool) t.join();
  for (const std::exception_ptr& e : errors) {
    if (!e) continue;
    try {
      std::rethrow_exception(e);
    } catch (const std::bad_alloc&) {
      return Status::error(Code::OutOfMemory, "out of memory while building distance tables (" +
                                                  std::to_string(tasks) + " goals, " +
                                                  std::to_string(moves_.size()) + " cells each)");
    } catch (const std::exception& x) {
      return Status::error(Code::InternalError,
                           std::string("while building distance tables: ") + x.what());
    }
  }
  if (expired)
    return Status::error(deadline.cancelled() ? Code::Cancelled : Code::Timeout,
                         "deadline passed while building distance tables");
  return Status::success();
}

bool DistanceCache::relieve(std::size_t budget_bytes) {
  if (bytes() <= budget_bytes) {
    relieved_ = false;
    return true;
  }
  if (relieved_) return false;  // reset last time, and past the budget again
  evict(0);                     // every table of an earlier query
  std::vector<std::pair<std::size_t, CellId>> in_use;  // (bytes, goal), biggest first
  std::size_t total = 0;
  for (const auto& [goal, s] : slots_) {
    in_use.emplace_back(s.table->bytes(), goal);
    total += in_use.back().first;
  }
  std::sort(in_use.begin(), in_use.end(), std::greater<>());
  for (const auto& [held, goal] : in_use) {
    if (total <= budget_bytes / 2) break;
    DistanceTable& t = *slots_.at(goal).table;
    t.reset();
    total = total - held + t.bytes();
    ++resets_;
  }
  relieved_ = true;
  return true;
}

void DistanceCache::evict(std::size_t budget_bytes) {
  std::size_t total = bytes();
  if (total <= budget_bytes) return;
  std::vector<std::pair<std::uint64_t, CellId>> old;  // (last used, goal)
  for (const auto& [goal, s] : slots_)
    if (s.table && s.last_used < epoch_) old.emplace_back(s.last_used, goal);
  std::sort(old.begin(), old.end());
  for (const auto& [used, goal] : old) {
    if (total <= budget_bytes) break;
    const auto it = slots_.find(goal);
    total -= it->second.table->bytes();
    --held_;
    slots_.erase(it);
  }
}

}  // namespace taut::pibt8
