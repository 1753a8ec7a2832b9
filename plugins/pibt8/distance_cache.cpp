#include "distance_cache.hpp"

#include <algorithm>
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

void DistanceCache::attach(const Grid& grid, int connectivity) {
  const std::uint64_t f = grid_fingerprint(grid, connectivity);
  if (attached_ && f == fingerprint_ && moves_.width() == grid.width() &&
      moves_.height() == grid.height())
    return;
  fingerprint_ = f;
  attached_ = true;
  moves_ = GridMoves(grid, connectivity);
  slots_.clear();
  slots_.resize(grid.size());
  held_ = 0;
  bytes_ = 0;
}

const DistanceTable& DistanceCache::get(CellId goal, bool& built) {
  Slot& s = slots_[goal];
  built = !s.table;
  if (built) {
    s.table = std::make_unique<DistanceTable>(builder_.build(moves_, goal));
    ++held_;
    bytes_ += s.table->bytes();
  }
  s.last_used = epoch_;
  return *s.table;
}

std::size_t DistanceCache::prefetch(const std::vector<CellId>& goals, unsigned threads) {
  std::vector<CellId> missing;
  for (CellId g : goals)
    if (!slots_[g].table) missing.push_back(g);
  std::sort(missing.begin(), missing.end());
  missing.erase(std::unique(missing.begin(), missing.end()), missing.end());
  std::vector<std::unique_ptr<DistanceTable>> built(missing.size());
  const unsigned workers = std::max(1u, std::min<unsigned>(threads, unsigned(missing.size() / 8)));
  auto work = [&](unsigned w, DistanceTableBuilder& builder) {
    for (std::size_t k = w; k < missing.size(); k += workers)
      built[k] = std::make_unique<DistanceTable>(builder.build(moves_, missing[k]));
  };
  std::vector<DistanceTableBuilder> builders(workers - 1);
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work, w, std::ref(builders[w - 1]));
  work(0, builder_);
  for (auto& t : pool) t.join();
  for (std::size_t k = 0; k < missing.size(); ++k) {
    bytes_ += built[k]->bytes();
    ++held_;
    slots_[missing[k]].table = std::move(built[k]);
  }
  return missing.size();
}

void DistanceCache::evict(std::size_t budget_bytes) {
  if (bytes_ <= budget_bytes) return;
  std::vector<CellId> old;
  for (CellId c = 0; c < CellId(slots_.size()); ++c)
    if (slots_[c].table && slots_[c].last_used < epoch_) old.push_back(c);
  std::sort(old.begin(), old.end(), [this](CellId a, CellId b) {
    return slots_[a].last_used < slots_[b].last_used ||
           (slots_[a].last_used == slots_[b].last_used && a < b);
  });
  for (CellId c : old) {
    if (bytes_ <= budget_bytes) break;
    bytes_ -= slots_[c].table->bytes();
    --held_;
    slots_[c].table.reset();
  }
}

}  // namespace taut::pibt8
