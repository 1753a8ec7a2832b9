#include "grid_moves.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace taut::pibt8 {

GridMoves::GridMoves(const Grid& grid, int connectivity, const Lanes& lanes)
    : width_(grid.width()),
      height_(grid.height()),
      connectivity_(connectivity),
      cells_(grid.size() * 10),
      size_(grid.size()),
      mask_(cells_.at<std::uint16_t>(0)),
      blocked_(cells_.at<std::uint16_t>(grid.size() * 2)),
      slot_(cells_.at<std::uint32_t>(grid.size() * 4)),
      reverse_(cells_.at<std::uint16_t>(grid.size() * 8)) {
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
  if (lanes.on()) {
    Lanes fitted = lanes;  // corridor by corridor: numbered for this grid
    if (fitted.needs_fit()) fitted.fit(grid);
    cut_corridors(grid, fitted);
  }
  // The reverse masks: bit m of u iff the cell one move m away may move
  // into u (its move opposite to m is legal).
  for (CellId u = 0; u < CellId(size_); ++u) {
    if (!grid.free(u)) continue;
    std::uint16_t bits = 1;
    for (int m = 1; m < kMoveCount; ++m) {
      if (blocked_[u] >> m & 1u) continue;
      if (mask_[target(u, m)] >> opposite_move(m) & 1u) bits |= std::uint16_t(1u << m);
    }
    reverse_[u] = bits;
  }
  if (directed_) find_cut_off();
}

void GridMoves::cut_corridors(const Grid& grid, const Lanes& lanes) {
  for (CellId c = 0; c < CellId(size_); ++c) {
    if (mask_[c] == 0) continue;  // blocked
    for (int m = 1; m <= 4; ++m)
      if ((mask_[c] >> m & 1u) &&
          against_lane(grid, lanes, x_of(c), y_of(c), kMoves[m].dx, kMoves[m].dy)) {
        mask_[c] = std::uint16_t(mask_[c] & ~(1u << m));
        directed_ = true;
      }
  }
}

void GridMoves::find_cut_off() {
  // Each connected component (moves either way) must be strongly connected:
  // every cell reached from its first cell forwards and backwards.
  std::vector<std::uint8_t> seen(size_, 0);  // bit 0: component, 1: forward, 2: backward
  std::vector<CellId> stack, members;
  // Floods from `from` along mask (forward), reverse_mask (backward) or
  // both (either), marking `bit`.
  const auto flood = [&](CellId from, std::uint8_t bit, bool forward, bool either) {
    stack.assign(1, from);
    seen[std::size_t(from)] |= bit;
    while (!stack.empty()) {
      const CellId u = stack.back();
      stack.pop_back();
      if (either) members.push_back(u);
      const std::uint32_t bits =
          either ? std::uint32_t(mask_[u] | reverse_[u]) : forward ? mask_[u] : reverse_[u];
      for (std::uint32_t b = bits & ~1u; b != 0; b &= b - 1) {
        const int m = __builtin_ctz(b);
        const CellId v = target(u, m);
        if (seen[std::size_t(v)] & bit) continue;
        seen[std::size_t(v)] |= bit;
        stack.push_back(v);
      }
    }
  };
  for (CellId c = 0; c < CellId(size_); ++c) {
    if (mask_[c] == 0 || (seen[std::size_t(c)] & 1u)) continue;
    members.clear();
    flood(c, 1, true, true);
    flood(c, 2, true, false);
    flood(c, 4, false, false);
    // The cells reached both ways form c's strongly connected part; name a
    // cell outside it, or c itself when its part is the smaller one (c is
    // then in the dead end).
    std::size_t both = 0;
    CellId outside = kNoCell;
    for (const CellId m : members) {
      if ((seen[std::size_t(m)] & 6u) == 6u)
        ++both;
      else if (outside == kNoCell || m < outside)
        outside = m;
    }
    if (outside != kNoCell && cut_off_ == kNoCell) cut_off_ = 2 * both < members.size() ? c : outside;
  }
}

}  // namespace taut::pibt8
