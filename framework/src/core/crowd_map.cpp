#include "taut/core/crowd_map.hpp"

#include <algorithm>

namespace taut {

void CrowdMap::measure(const Grid& grid, std::span<const CellId> positions, int radius) {
  const int w = grid.width(), h = grid.height();
  const std::size_t stride = std::size_t(w) + 1;
  share_.assign(grid.size(), 0.0f);
  occupied_sum_.assign(stride * std::size_t(h + 1), 0);
  free_sum_.assign(stride * std::size_t(h + 1), 0);
  taken_.assign(grid.size(), 0);
  for (CellId c : positions)
    if (grid.free(c)) taken_[c] = 1;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const CellId c = grid.id(x, y);
      const std::size_t k = std::size_t(y + 1) * stride + std::size_t(x + 1);
      occupied_sum_[k] = taken_[c] + occupied_sum_[k - 1] + occupied_sum_[k - stride] -
                         occupied_sum_[k - stride - 1];
      free_sum_[k] = int(grid.free(c)) + free_sum_[k - 1] + free_sum_[k - stride] - free_sum_[k - stride - 1];
    }
  radius = std::max(radius, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const CellId c = grid.id(x, y);
      if (!grid.free(c)) continue;
      const std::size_t x0 = std::size_t(std::max(0, x - radius)), x1 = std::size_t(std::min(w, x + radius + 1));
      const std::size_t y0 = std::size_t(std::max(0, y - radius)), y1 = std::size_t(std::min(h, y + radius + 1));
      auto box = [&](const std::vector<std::int32_t>& s) {
        return s[y1 * stride + x1] - s[y0 * stride + x1] - s[y1 * stride + x0] + s[y0 * stride + x0];
      };
      share_[c] = float(box(occupied_sum_)) / float(box(free_sum_));  // c itself is free: > 0
    }
}

}  // namespace taut
