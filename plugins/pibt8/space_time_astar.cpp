#include "space_time_astar.hpp"

#include <algorithm>

namespace taut::pibt8 {

namespace {
// A min-heap on f, deeper (larger g) first among equal f, then the older node.
bool later(std::int64_t fa, std::int64_t ga, std::int32_t na, std::int64_t fb, std::int64_t gb,
           std::int32_t nb) {
  if (fa != fb) return fa > fb;
  if (ga != gb) return ga < gb;
  return na > nb;
}
}  // namespace

bool SpaceTimeAstar::safe(const OccupancyIndex::Near* near, int count, const MoveTable& table,
                          int m) {
  for (int k = 0; k < count; ++k)
    if (table.collide(near[k].offset, m, near[k].move)) return false;
  return true;
}

std::int64_t SpaceTimeAstar::earliest_rest(CellId goal, const OccupancyIndex& index) const {
  OccupancyIndex::Near near[OccupancyIndex::kMaxNear];
  for (std::int64_t t = index.horizon(); t >= 0; --t) {
    const int n = index.near(goal, t, near);
    if (!safe(near, n, collisions_, kStay)) return t + 1;
  }
  return 0;
}

bool SpaceTimeAstar::fits(const std::vector<CellId>& path, const OccupancyIndex& index) const {
  OccupancyIndex::Near near[OccupancyIndex::kMaxNear];
  for (std::size_t t = 0; t + 1 < path.size(); ++t) {
    const int n = index.near(path[t], std::int64_t(t), near);
    const int m = move_index(moves_.x_of(path[t + 1]) - moves_.x_of(path[t]),
                             moves_.y_of(path[t + 1]) - moves_.y_of(path[t]));
    if (!safe(near, n, collisions_, m)) return false;
  }
  return earliest_rest(path.back(), index) <= std::int64_t(path.size()) - 1;
}

bool SpaceTimeAstar::plan(CellId start, CellId goal, const DistanceTable& table,
                          const OccupancyIndex& index, std::int64_t cost_bound,
                          std::int64_t max_expansions, const Deadline& deadline,
                          std::vector<CellId>& path, std::int64_t& cost) {
  const std::int64_t rest = earliest_rest(goal, index);
  const std::int64_t horizon = std::max<std::int64_t>(index.horizon(), rest);
  const std::uint32_t h0 = table.at(start);
  if (h0 == DistanceTable::kUnreachable || std::int64_t(h0) > cost_bound) return false;
  nodes_.clear();
  open_.clear();
  seen_.clear();
  const auto heap_later = [](const Open& a, const Open& b) {
    return later(a.f, a.g, a.node, b.f, b.g, b.node);
  };
  const auto push = [&](CellId c, std::int32_t parent, std::int64_t t, std::int64_t g,
                        std::int64_t f) {
    const std::uint64_t k = CellTimeMap::key(std::min(t, horizon + 1), std::uint32_t(c));
    if (std::uint64_t* seen = seen_.find(k)) {
      Node& old = nodes_[*seen];
      if (old.g <= g) return;
      old = {c, parent, t, g};  // cheaper: the stale heap entry is skipped
      open_.push_back({f, g, std::int32_t(*seen)});
    } else {
      seen_.put(k, nodes_.size());
      nodes_.push_back({c, parent, t, g});
      open_.push_back({f, g, std::int32_t(nodes_.size() - 1)});
    }
    std::push_heap(open_.begin(), open_.end(), heap_later);
  };
  push(start, -1, 0, 0, h0);
  OccupancyIndex::Near near[OccupancyIndex::kMaxNear];
  std::int64_t local = 0;
  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), heap_later);
    const Open top = open_.back();
    open_.pop_back();
    const Node n = nodes_[top.node];
    if (top.g != n.g) continue;  // stale
    if (n.cell == goal && n.t >= rest) {
      path.clear();
      for (std::int32_t k = top.node; k >= 0; k = nodes_[k].parent) path.push_back(nodes_[k].cell);
      std::reverse(path.begin(), path.end());
      // Waits at the goal before the arrival cost nothing and are dropped
      // only if the path ends there anyway: keep the times as planned.
      cost = n.g;
      ++expansions_;
      return true;
    }
    if (++local > max_expansions && max_expansions > 0) return false;
    ++expansions_;
    if ((local & 1023) == 0 && deadline.expired()) return false;
    const int count = index.near(n.cell, n.t, near);
    for (std::uint32_t mask = moves_.mask(n.cell); mask != 0; mask &= mask - 1) {
      const int m = __builtin_ctz(mask);
      if (!safe(near, count, collisions_, m)) continue;
      const CellId v = moves_.target(n.cell, m);
      const std::uint32_t h = table.at(v);
      if (h == DistanceTable::kUnreachable) continue;
      const std::int64_t g = n.g + step_cost(moves_, goal, n.cell, v);
      if (g + std::int64_t(h) > cost_bound) continue;
      push(v, top.node, n.t + 1, g, g + h);
    }
  }
  return false;
}

}  // namespace taut::pibt8
