#include "parking.hpp"

namespace taut {

Parking::Parking(const Grid& grid) : needed_(grid.size(), 0), aisle_(grid.size(), 0) {
  // A straight one-wide aisle: free on exactly two opposite sides.
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x) {
      if (grid.blocked(x, y)) continue;
      const bool e = grid.free(x + 1, y), w = grid.free(x - 1, y);
      const bool s = grid.free(x, y + 1), n = grid.free(x, y - 1);
      aisle_[grid.id(x, y)] = (e && w && !s && !n) || (s && n && !e && !w);
    }
}

}  // namespace taut
