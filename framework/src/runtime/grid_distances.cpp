#include "taut/runtime/grid_distances.hpp"

#include <algorithm>
#include <cmath>
#include <queue>

#include "taut/core/moves.hpp"

namespace taut {

GridDistances::GridDistances(const Grid& grid, int connectivity, std::size_t budget_bytes)
    : grid_(grid), connectivity_(connectivity), budget_(budget_bytes) {}

CellId GridDistances::search(CellId source, std::vector<float>& dist,
                             const std::function<bool(CellId)>* accept, float max_distance) {
  using Item = std::pair<float, CellId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  if (!grid_.free(source)) return kNoCell;
  dist[source] = 0.0f;
  touched_.push_back(source);
  open.push({0.0f, source});
  const int moves = connectivity_ == 4 ? 5 : 9;
  while (!open.empty()) {
    const auto [d, c] = open.top();
    open.pop();
    if (d > dist[c]) continue;
    if (d > max_distance) break;
    if (accept && (*accept)(c)) return c;
    const int x = grid_.x_of(c), y = grid_.y_of(c);
    for (int m = 1; m < moves; ++m) {
      const auto [dx, dy] = kMoves[m];
      if (!move_allowed(grid_, x, y, dx, dy)) continue;
      const CellId n = grid_.id(x + dx, y + dy);
      const float nd = d + (m <= 4 ? 1.0f : float(M_SQRT2));
      if (nd < dist[n]) {
        if (dist[n] == kUnreachable) touched_.push_back(n);
        dist[n] = nd;
        open.push({nd, n});
      }
    }
  }
  return kNoCell;
}

const std::vector<float>& GridDistances::table(CellId target) {
  auto it = cache_.find(target);
  if (it != cache_.end()) {
    ++reused_;
    it->second.last_used = ++clock_;
    return it->second.table;
  }
  evict();
  Slot slot;
  slot.table.assign(grid_.size(), kUnreachable);
  touched_.clear();
  search(target, slot.table, nullptr, kUnreachable);
  slot.last_used = ++clock_;
  ++built_;
  return cache_.emplace(target, std::move(slot)).first->second.table;
}

float GridDistances::distance(CellId from, CellId target) {
  if (from < 0 || target < 0) return kUnreachable;
  return table(target)[from];
}

CellId GridDistances::nearest(CellId from, const std::function<bool(CellId)>& accept,
                              float max_distance) {
  if (scratch_.size() != grid_.size()) scratch_.assign(grid_.size(), kUnreachable);
  touched_.clear();
  const CellId found = search(from, scratch_, &accept, max_distance);
  for (CellId c : touched_) scratch_[c] = kUnreachable;  // cost proportional to the search
  return found;
}

void GridDistances::evict() {
  const std::size_t per_table = std::max<std::size_t>(1, grid_.size() * sizeof(float));
  const std::size_t keep = std::max<std::size_t>(1, budget_ / per_table);
  while (cache_.size() >= keep) {
    auto oldest = cache_.begin();
    for (auto it = cache_.begin(); it != cache_.end(); ++it)
      if (it->second.last_used < oldest->second.last_used) oldest = it;
    cache_.erase(oldest);
  }
}

std::size_t GridDistances::forget(const std::vector<CellId>& changed) {
  std::size_t dropped = 0;
  for (auto it = cache_.begin(); it != cache_.end();) {
    bool touched = false;
    for (std::size_t k = 0; k < changed.size() && !touched; ++k) {
      const int x = grid_.x_of(changed[k]), y = grid_.y_of(changed[k]);
      for (int dy = -1; dy <= 1 && !touched; ++dy)
        for (int dx = -1; dx <= 1 && !touched; ++dx)
          touched = grid_.in_bounds(x + dx, y + dy) &&
                    it->second.table[std::size_t(grid_.id(x + dx, y + dy))] != kUnreachable;
    }
    if (touched) {
      it = cache_.erase(it);
      ++dropped;
    } else {
      ++it;
    }
  }
  return dropped;
}

}  // namespace taut
