#include "occupancy_index.hpp"

#include "move_table.hpp"

namespace taut::pibt8 {

OccupancyIndex::OccupancyIndex(const GridMoves& moves, std::size_t agents)
    : moves_(moves), moving_(agents * 64), resting_(moves.size(), -1), arrival_(agents, -1) {}

void OccupancyIndex::insert(int i, std::span<const CellId> path) {
  const std::int64_t a = std::int64_t(path.size()) - 1;
  for (std::int64_t t = 0; t < a; ++t)
    moving_.put(CellTimeMap::key(t, std::uint32_t(path[t])),
                std::uint64_t(std::uint32_t(i)) << 32 | std::uint32_t(path[t + 1]));
  resting_[path.back()] = i;
  arrival_[i] = a;
  if (arrivals_.size() <= std::size_t(a)) arrivals_.resize(std::size_t(a) + 1, 0);
  ++arrivals_[a];
}

void OccupancyIndex::erase(int i, std::span<const CellId> path) {
  const std::int64_t a = std::int64_t(path.size()) - 1;
  for (std::int64_t t = 0; t < a; ++t) moving_.erase(CellTimeMap::key(t, std::uint32_t(path[t])));
  if (resting_[path.back()] == i) resting_[path.back()] = -1;
  arrival_[i] = -1;
  --arrivals_[a];
  while (!arrivals_.empty() && arrivals_.back() == 0) arrivals_.pop_back();
}

std::int64_t OccupancyIndex::horizon() const { return std::int64_t(arrivals_.size()) - 1; }

int OccupancyIndex::near(CellId c, std::int64_t t, Near* out) const {
  const int x = moves_.x_of(c), y = moves_.y_of(c);
  const int w = moves_.width(), h = moves_.height();
  int n = 0;
  for (int dy = -2; dy <= 2; ++dy) {
    if (y + dy < 0 || y + dy >= h) continue;
    for (int dx = -2; dx <= 2; ++dx) {
      if (x + dx < 0 || x + dx >= w) continue;
      const CellId d = c + dy * w + dx;
      if (moves_.mask(d) == 0) continue;  // blocked
      const int offset = MoveTable::offset_index(dx, dy);
      if (const std::uint64_t* v = moving_.find(CellTimeMap::key(t, std::uint32_t(d)))) {
        const int j = int(*v >> 32);
        const CellId next = CellId(std::uint32_t(*v));
        out[n++] = {j, offset, move_index(moves_.x_of(next) - (x + dx), moves_.y_of(next) - (y + dy))};
        continue;
      }
      const int j = resting_[d];
      if (j >= 0 && arrival_[j] <= t) out[n++] = {j, offset, kStay};
    }
  }
  return n;
}

}  // namespace taut::pibt8
