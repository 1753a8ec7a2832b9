#pragma once
// Who is near whom at every step of a grid plan, for safety-aware string
// pulling (Chakravarty et al., "A Scalable Post-Processing Pipeline for
// Large-Scale Free-Space Multi-Agent Path Planning with PiBT", Sec. 3.2):
//
// - agents within `interaction_hops` (Chebyshev distance between their cells,
//   2 in the paper) at step t are directly interacting at t;
// - the cells within `region_hops` of an agent at step t (its 3 x 3 block for
//   1 hop) are critical at t for every other agent: a pulled string must not
//   enter them at that time.
//
// Agents are bucketed per step in a spatial hash (8 x 8 cell buckets, one
// small open-addressing table per step), built in O(N) per step; storage is
// O(N) per step, never a map-sized mask.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "taut/core/geometry.hpp"
#include "taut/core/plan.hpp"

namespace taut::string_pull {

class InteractionIndex {
 public:
  static constexpr int kBucket = 8;
  // nearest() is exact up to this many cells and reports this value beyond.
  static constexpr int kNearCap = kBucket + 1;

  InteractionIndex(const Grid& grid, const DiscretePlan& plan, int interaction_hops = 2,
                   int region_hops = 1);

  int steps() const { return steps_; }
  // Chebyshev distance from agent i's cell at step s to the nearest other
  // agent's cell at s, capped at kNearCap.
  int nearest(int step, int agent) const { return nearest_[std::size_t(step) * n_ + agent]; }
  bool interacting(int step, int agent) const { return nearest(step, agent) <= interaction_hops_; }

  // True iff a disk of radius r swept along [a, b] (the agent's motion during
  // [s, s + 1]) overlaps no cell critical for `agent` at step s or s + 1.
  bool clear(int agent, int step, const Vec2& a, const Vec2& b, double r) const;

  // Calls f(other) for every agent whose cell at `step` lies in the closed box
  // [x0, x1] x [y0, y1], and for some others near it (whole buckets are
  // visited), until f returns false.
  template <class F>
  void for_each_in_box(int step, double x0, double y0, double x1, double y1, F&& f) const;

 private:
  struct Slot {
    std::int32_t bucket = -1;  // -1: empty
    std::int32_t begin = 0;  // within the step's N entries of agents_
    std::int32_t count = 0;
  };
  const Slot* find(int step, std::int32_t bucket) const;
  bool step_clear(int agent, int step, const Vec2& a, const Vec2& b, double r) const;

  const Grid& grid_;
  const DiscretePlan& plan_;
  int interaction_hops_;
  double half_block_;  // region_hops + 1/2: half the side of an agent's critical block
  std::size_t n_ = 0;
  int steps_ = 0;
  int buckets_x_ = 0;
  int buckets_y_ = 0;
  std::vector<std::uint8_t> nearest_;   // (steps + 1) x N
  std::vector<std::int32_t> agents_;    // per step, agents grouped by bucket
  std::vector<Slot> slots_;             // per step, a table of 2^k slots
  std::vector<std::size_t> slot_begin_; // first slot of each step (steps + 2 entries)
};

template <class F>
void InteractionIndex::for_each_in_box(int step, double x0, double y0, double x1, double y1,
                                       F&& f) const {
  auto bucket_of = [](double v) { return std::max(0, static_cast<int>(std::floor(v))) / kBucket; };
  const int bx0 = bucket_of(x0), by0 = bucket_of(y0);
  const int bx1 = std::min(buckets_x_ - 1, bucket_of(x1)), by1 = std::min(buckets_y_ - 1, bucket_of(y1));
  for (int by = by0; by <= by1; ++by)
    for (int bx = bx0; bx <= bx1; ++bx)
      if (const Slot* s = find(step, by * buckets_x_ + bx)) {
        const std::int32_t* first = &agents_[std::size_t(step) * n_ + s->begin];
        for (std::int32_t k = 0; k < s->count; ++k)
          if (!f(first[k])) return;
      }
}

}  // namespace taut::string_pull
