#include "occupancy_index.hpp"

#include <algorithm>

#include "move_table.hpp"

namespace taut::pibt8 {

OccupancyIndex::OccupancyIndex(const GridMoves& moves, std::size_t agents)
    : moves_(moves),
      words_per_step_((moves.size() + 63) / 64 + 1),  // + 1: a row's bits may end past the map
      goal_bits_(words_per_step_, 0),
      moving_(agents * 64),
      resting_(moves.size(), -1),
      arrival_(agents, -1) {}

void OccupancyIndex::set_bit(std::int64_t t, CellId c, bool on) {
  const std::size_t word = std::size_t(t) * words_per_step_ + std::size_t(c) / 64;
  if (held_.size() <= word) held_.resize((std::size_t(t) + 1) * words_per_step_, 0);
  const std::uint64_t bit = std::uint64_t(1) << (std::size_t(c) % 64);
  held_[word] = on ? (held_[word] | bit) : (held_[word] & ~bit);
}

std::uint32_t OccupancyIndex::row_bits(const std::vector<std::uint64_t>& bits,
                                       std::size_t first_word, int x, int y) const {
  // Cells x - 2 .. x + 2 of row y, clipped to the row.
  const int lo = std::max(0, x - 2), hi = std::min(moves_.width() - 1, x + 2);
  const std::size_t c = std::size_t(y) * std::size_t(moves_.width()) + std::size_t(lo);
  const std::size_t w = first_word + c / 64, b = c % 64;
  if (w >= bits.size()) return 0;
  std::uint64_t v = bits[w] >> b;
  if (b > 0 && w + 1 < bits.size()) v |= bits[w + 1] << (64 - b);
  const std::uint32_t span = std::uint32_t(v & ((1u << (hi - lo + 1)) - 1));
  return span << (lo - (x - 2));
}

void OccupancyIndex::insert(int i, std::span<const CellId> path) {
  const std::int64_t a = std::int64_t(path.size()) - 1;
  for (std::int64_t t = 0; t < a; ++t) {
    moving_.put(CellTimeMap::key(t, std::uint32_t(path[t])),
                std::uint64_t(std::uint32_t(i)) << 32 | std::uint32_t(path[t + 1]));
    set_bit(t, path[t], true);
  }
  resting_[path.back()] = i;
  goal_bits_[std::size_t(path.back()) / 64] |= std::uint64_t(1) << (std::size_t(path.back()) % 64);
  arrival_[i] = a;
  if (arrivals_.size() <= std::size_t(a)) arrivals_.resize(std::size_t(a) + 1, 0);
  ++arrivals_[a];
}

void OccupancyIndex::erase(int i, std::span<const CellId> path) {
  const std::int64_t a = std::int64_t(path.size()) - 1;
  for (std::int64_t t = 0; t < a; ++t) {
    moving_.erase(CellTimeMap::key(t, std::uint32_t(path[t])));
    set_bit(t, path[t], false);
  }
  if (resting_[path.back()] == i) {
    resting_[path.back()] = -1;
    goal_bits_[std::size_t(path.back()) / 64] &= ~(std::uint64_t(1) << (std::size_t(path.back()) % 64));
  }
  arrival_[i] = -1;
  --arrivals_[a];
  while (!arrivals_.empty() && arrivals_.back() == 0) arrivals_.pop_back();
}

std::int64_t OccupancyIndex::horizon() const { return std::int64_t(arrivals_.size()) - 1; }

int OccupancyIndex::near(CellId c, std::int64_t t, Near* out) const {
  const int x = moves_.x_of(c), y = moves_.y_of(c);
  const int w = moves_.width(), h = moves_.height();
  const std::size_t step_word = std::size_t(t) * words_per_step_;
  const bool moving = step_word < held_.size();
  int n = 0;
  for (int dy = -2; dy <= 2; ++dy) {
    if (y + dy < 0 || y + dy >= h) continue;
    const std::uint32_t held = moving ? row_bits(held_, step_word, x, y + dy) : 0;
    const std::uint32_t goals = row_bits(goal_bits_, 0, x, y + dy) & ~held;
    for (std::uint32_t bits = held | goals; bits != 0; bits &= bits - 1) {
      const int dx = __builtin_ctz(bits) - 2;
      const CellId d = c + dy * w + dx;
      const int offset = MoveTable::offset_index(dx, dy);
      if ((held >> (dx + 2)) & 1u) {
        const std::uint64_t v = *moving_.find(CellTimeMap::key(t, std::uint32_t(d)));
        const CellId next = CellId(std::uint32_t(v));
        out[n++] = {int(v >> 32), offset,
                    move_index(moves_.x_of(next) - (x + dx), moves_.y_of(next) - (y + dy))};
        continue;
      }
      const int j = resting_[d];
      if (arrival_[j] <= t) out[n++] = {j, offset, kStay};
    }
  }
  return n;
}

}  // namespace taut::pibt8
