#include "grid_moves.hpp"

namespace taut::pibt8 {

GridMoves::GridMoves(const Grid& grid, int connectivity)
    : width_(grid.width()),
      height_(grid.height()),
      connectivity_(connectivity),
      mask_(grid.size(), 0),
      blocked_(grid.size(), 0),
      slot_(grid.size()) {
  const std::size_t tile_columns = (std::size_t(width_) + 7) / 8;
  tiles_ = tile_columns * ((std::size_t(height_) + 7) / 8);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x)
      slot_[grid.id(x, y)] = std::uint32_t((std::size_t(y / 8) * tile_columns + std::size_t(x / 8)) << 6 |
                                           std::size_t((y % 8) * 8 + x % 8));
  const int moves = connectivity == 4 ? 5 : kMoveCount;
  for (int m = 0; m < kMoveCount; ++m) delta_[m] = kMoves[m].dy * width_ + kMoves[m].dx;
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      if (grid.blocked(x, y)) continue;
      std::uint16_t bits = 1;  // stay
      for (int m = 1; m < moves; ++m)
        if (move_allowed(grid, x, y, kMoves[m].dx, kMoves[m].dy)) bits |= std::uint16_t(1u << m);
      mask_[grid.id(x, y)] = bits;
      std::uint16_t around = 0;
      for (int m = 1; m < kMoveCount; ++m)
        if (grid.blocked(x + kMoves[m].dx, y + kMoves[m].dy)) around |= std::uint16_t(1u << m);
      blocked_[grid.id(x, y)] = around;
    }
  }
}

}  // namespace taut::pibt8
