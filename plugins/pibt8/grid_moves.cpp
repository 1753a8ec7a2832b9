#include "grid_moves.hpp"

#include <cstddef>

namespace taut::pibt8 {

GridMoves::GridMoves(const Grid& grid, int connectivity)
    : width_(grid.width()),
      height_(grid.height()),
      connectivity_(connectivity),
      cells_(grid.size() * 8),
      size_(grid.size()),
      mask_(cells_.at<std::uint16_t>(0)),
      blocked_(cells_.at<std::uint16_t>(grid.size() * 2)),
      slot_(cells_.at<std::uint32_t>(grid.size() * 4)) {
  const std::size_t tile_columns = (std::size_t(width_) + 7) / 8;
  tiles_ = tile_columns * ((std::size_t(height_) + 7) / 8);
  for (int y = 0, c = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x, ++c)
      slot_[c] = std::uint32_t((std::size_t(y >> 3) * tile_columns + std::size_t(x >> 3)) << 6 |
                               std::size_t((y & 7) << 3 | (x & 7)));
  for (int m = 0; m < kMoveCount; ++m) delta_[m] = kMoves[m].dy * width_ + kMoves[m].dx;
  // The legal moves follow from the blocked neighbours alone: a table over
  // the 256 patterns of blocked_around >> 1 (moves 1..8 as bits 0..7).
  std::array<std::uint16_t, 256> legal{};
  const int moves = connectivity == 4 ? 5 : kMoveCount;
  for (std::uint32_t around = 0; around < 256; ++around) {
    const auto blocked = [&](int dx, int dy) { return (around >> (move_index(dx, dy) - 1)) & 1u; };
    std::uint16_t bits = 1;  // stay
    for (int m = 1; m < moves; ++m) {
      const int dx = kMoves[m].dx, dy = kMoves[m].dy;
      if (blocked(dx, dy)) continue;
      if (dx != 0 && dy != 0 && (blocked(dx, 0) || blocked(0, dy))) continue;  // no corner cutting
      bits |= std::uint16_t(1u << m);
    }
    legal[around] = bits;
  }
  // Rows padded with a blocked border, so neighbours need no bounds tests.
  const std::size_t padded = std::size_t(width_) + 2;
  std::vector<std::uint8_t> rows(padded * (std::size_t(height_) + 2), 1);
  for (CellId c = 0; c < CellId(grid.size()); ++c)
    rows[std::size_t(c / width_ + 1) * padded + std::size_t(c % width_ + 1)] = grid.free(c) ? 0 : 1;
  // Neighbour offsets in the padded rows, by move.
  std::array<std::ptrdiff_t, kMoveCount> step{};
  for (int m = 1; m < kMoveCount; ++m)
    step[m] = std::ptrdiff_t(kMoves[m].dy) * std::ptrdiff_t(padded) + kMoves[m].dx;
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* row = &rows[std::size_t(y + 1) * padded + 1];
    const std::size_t base = std::size_t(y) * std::size_t(width_);
    for (int x = 0; x < width_; ++x) {
      const std::uint8_t* at = row + x;
      if (*at) continue;
      const auto around = std::uint16_t(
          at[step[1]] << 1 | at[step[2]] << 2 | at[step[3]] << 3 | at[step[4]] << 4 |
          at[step[5]] << 5 | at[step[6]] << 6 | at[step[7]] << 7 | at[step[8]] << 8);
      blocked_[base + std::size_t(x)] = around;
      mask_[base + std::size_t(x)] = legal[around >> 1];
    }
  }
}

}  // namespace taut::pibt8
