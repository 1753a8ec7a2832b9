#include "interaction_index.hpp"

#include <cstdlib>

namespace taut::string_pull {

namespace {

std::size_t pow2_at_least(std::size_t n) {
  std::size_t p = 1;
  while (p < n) p <<= 1;
  return p;
}

std::size_t hash_slot(std::int32_t bucket, std::size_t mask) {
  return (static_cast<std::uint32_t>(bucket) * 2654435761u) & mask;
}

}  // namespace

InteractionIndex::InteractionIndex(const Grid& grid, const DiscretePlan& plan, int interaction_hops,
                                   int region_hops)
    : grid_(grid),
      plan_(plan),
      interaction_hops_(interaction_hops),
      half_block_(region_hops + 0.5),
      n_(plan.agents()),
      steps_(plan.steps()) {
  buckets_x_ = (grid.width() + kBucket - 1) / kBucket;
  buckets_y_ = (grid.height() + kBucket - 1) / kBucket;
  const std::size_t buckets = std::size_t(buckets_x_) * buckets_y_;
  const std::size_t cap = pow2_at_least(2 * std::max<std::size_t>(1, std::min(n_, buckets)));
  const std::size_t layers = std::size_t(steps_) + 1;
  agents_.resize(layers * n_);
  slots_.resize(layers * cap);
  slot_begin_.resize(layers + 1);
  std::vector<std::size_t> slot_of(n_);
  for (std::size_t s = 0; s < layers; ++s) {
    slot_begin_[s] = s * cap;
    Slot* table = &slots_[s * cap];
    const Configuration& config = plan.configs[s];
    // Count the agents of each bucket, then lay the buckets out one after
    // the other in agents_ and place every agent in its bucket's range.
    for (std::size_t i = 0; i < n_; ++i) {
      const std::int32_t b = (grid.y_of(config[i]) / kBucket) * buckets_x_ + grid.x_of(config[i]) / kBucket;
      std::size_t k = hash_slot(b, cap - 1);
      while (table[k].bucket != -1 && table[k].bucket != b) k = (k + 1) & (cap - 1);
      table[k].bucket = b;
      ++table[k].count;
      slot_of[i] = k;
    }
    std::int32_t next = 0;
    for (std::size_t k = 0; k < cap; ++k) {
      table[k].begin = next;
      next += table[k].count;
      table[k].count = 0;
    }
    for (std::size_t i = 0; i < n_; ++i) {
      Slot& slot = table[slot_of[i]];
      agents_[s * n_ + slot.begin + slot.count++] = static_cast<std::int32_t>(i);
    }
  }
  slot_begin_[layers] = layers * cap;

  // Nearest other agent, from the 3 x 3 buckets around each agent: anyone
  // outside them is at least kBucket + 1 cells away.
  nearest_.assign(layers * n_, kNearCap);
  for (std::size_t s = 0; s < layers; ++s) {
    const Configuration& config = plan.configs[s];
    for (std::size_t i = 0; i < n_; ++i) {
      const int x = grid.x_of(config[i]), y = grid.y_of(config[i]);
      int best = kNearCap;
      const double reach = kBucket;
      for_each_in_box(static_cast<int>(s), x - reach, y - reach, x + reach, y + reach, [&](int j) {
        if (j != static_cast<int>(i)) {
          const int d = std::max(std::abs(grid.x_of(config[j]) - x), std::abs(grid.y_of(config[j]) - y));
          best = std::min(best, d);
        }
        return true;
      });
      nearest_[s * n_ + i] = static_cast<std::uint8_t>(best);
    }
  }
}

const InteractionIndex::Slot* InteractionIndex::find(int step, std::int32_t bucket) const {
  const std::size_t first = slot_begin_[step];
  const std::size_t mask = slot_begin_[step + 1] - first - 1;
  for (std::size_t k = hash_slot(bucket, mask);; k = (k + 1) & mask) {
    const Slot& s = slots_[first + k];
    if (s.bucket == bucket) return &s;
    if (s.bucket == -1) return nullptr;
  }
}

bool InteractionIndex::step_clear(int agent, int step, const Vec2& a, const Vec2& b, double r) const {
  if (step > steps_) step = steps_;  // everyone stays put after the plan ends
  const CellId own = plan_.configs[step][agent];
  const Vec2 c(grid_.x_of(own), grid_.y_of(own));
  // Cheap test first: every other agent is at least nearest() cells from the
  // agent's own cell (Chebyshev), and the segment is at most e from it.
  const double e = std::max((a - c).cwiseAbs().maxCoeff(), (b - c).cwiseAbs().maxCoeff());
  if (nearest(step, agent) - e - half_block_ >= r) return true;
  const double reach = half_block_ + r;
  const double x0 = std::min(a.x(), b.x()) - reach, x1 = std::max(a.x(), b.x()) + reach;
  const double y0 = std::min(a.y(), b.y()) - reach, y1 = std::max(a.y(), b.y()) + reach;
  const Vec2 half(half_block_, half_block_);
  bool ok = true;
  for_each_in_box(step, x0, y0, x1, y1, [&](int other) {
    if (other == agent) return true;
    const CellId cell = plan_.configs[step][other];
    const Vec2 o(grid_.x_of(cell), grid_.y_of(cell));
    if (o.x() < x0 || o.x() > x1 || o.y() < y0 || o.y() > y1) return true;
    ok = segment_box_distance(a, b, o - half, o + half) >= r - kContactTolerance;
    return ok;
  });
  return ok;
}

bool InteractionIndex::clear(int agent, int step, const Vec2& a, const Vec2& b, double r) const {
  return step_clear(agent, step, a, b, r) && step_clear(agent, step + 1, a, b, r);
}

}  // namespace taut::string_pull
