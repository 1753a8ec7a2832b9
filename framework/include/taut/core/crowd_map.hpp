#pragma once
// Where the fleet is packed: for every free cell, the share of the free
// cells in the (2 radius + 1)^2 square around it that an agent stands on.
// Two summed-area tables make a measurement linear in the map, whatever the
// radius. pibt8's guidance uses it to steer guide paths round jams; a task
// assigner or a planner of one's own may read it too.
#include <cstdint>
#include <span>
#include <vector>

#include "taut/core/export.hpp"
#include "taut/core/grid.hpp"

namespace taut {

class TAUT_API CrowdMap {
 public:
  // Measures the squares of half-width `radius` around every cell with
  // agents on `positions` (free cells of `grid`).
  void measure(const Grid& grid, std::span<const CellId> positions, int radius);
  // The share of occupied free cells around c, in [0, 1] (0 on blocked cells
  // and before any measurement).
  float share(CellId c) const { return c >= 0 && std::size_t(c) < share_.size() ? share_[c] : 0.0f; }
  std::size_t size() const { return share_.size(); }

 private:
  std::vector<float> share_;
  std::vector<std::int32_t> occupied_sum_, free_sum_;  // (width + 1) x (height + 1)
  std::vector<std::uint8_t> taken_;
};

}  // namespace taut
