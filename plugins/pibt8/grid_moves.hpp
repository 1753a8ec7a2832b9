#pragma once
// The legal grid moves of every cell, as bit masks over taut::kMoves: bit m
// of mask(c) is set iff move m is legal from cell c (8-connected without
// corner cutting, or 4-connected). Bit 0 (stay) is always set on free cells.
// The hot loops of the distance tables and of PIBT read these masks instead
// of testing the grid, so they need no bounds checks.
// The slots of tiled storage are here too (distance_table.hpp).
//
// One-way corridors (taut/core/lanes.hpp, numbered for the grid here when
// they go corridor by corridor): moves against a corridor's lane are
// dropped. The moves are then directed, so the distance tables search
// backwards along reverse_mask().
#include <array>
#include <cstdint>
#include <vector>

#include "huge_buffer.hpp"
#include "taut/core/grid.hpp"
#include "taut/core/lanes.hpp"
#include "taut/core/moves.hpp"

namespace taut::pibt8 {

inline constexpr int kStay = 0;
inline constexpr int kMoveCount = 9;

inline bool is_diagonal(int m) { return m >= 5; }

// Index into kMoves of the move (dx, dy), each in -1..1.
inline int move_index(int dx, int dy) {
  static constexpr std::array<std::int8_t, 9> table{7, 4, 8, 3, 0, 1, 6, 2, 5};
  return table[(dy + 1) * 3 + (dx + 1)];
}

class GridMoves {
 public:
  GridMoves() = default;
  GridMoves(const Grid& grid, int connectivity, const Lanes& lanes = {});

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t size() const { return size_; }
  int connectivity() const { return connectivity_; }

  int x_of(CellId c) const { return c % width_; }
  int y_of(CellId c) const { return c / width_; }
  std::uint16_t mask(CellId c) const { return mask_[c]; }
  // Bit m set iff the cell one move m away may move into c (the reverse
  // moves of mask; the same as mask() without lanes).
  std::uint16_t reverse_mask(CellId c) const { return reverse_[c]; }
  // True iff some move is legal one way only (lanes cut a corridor).
  bool directed() const { return directed_; }
  // With lanes, a free cell that cannot reach, or be reached from, the most
  // of its connected component (the lanes cut the map: the cell is in the
  // part cut off), else kNoCell.
  CellId cut_off() const { return cut_off_; }
  // Bit m set iff the cell one move m away is blocked or off the map.
  std::uint16_t blocked_around(CellId c) const { return blocked_[c]; }
  // The cell that move m leads to from c (only meaningful if legal).
  CellId target(CellId c, int m) const { return c + delta_[m]; }
  int delta(int m) const { return delta_[m]; }
  // The map cut into 8 x 8 tiles (row-major): slot(c) is c's tile << 6 |
  // its index in the tile (row-major), for tables stored by tile.
  std::uint32_t slot(CellId c) const { return slot_[c]; }
  std::size_t tiles() const { return tiles_; }

 private:
  int width_ = 0;
  int height_ = 0;
  int connectivity_ = 8;
  bool directed_ = false;
  CellId cut_off_ = kNoCell;
  std::array<int, kMoveCount> delta_{};
  // mask, blocked, slot and reverse mask by cell, in one block
  // (huge_buffer.hpp).
  HugeBuffer cells_;
  std::size_t size_ = 0;
  std::uint16_t* mask_ = nullptr;
  std::uint16_t* blocked_ = nullptr;
  std::uint32_t* slot_ = nullptr;
  std::uint16_t* reverse_ = nullptr;
  std::size_t tiles_ = 0;

  void cut_corridors(const Grid& grid, const Lanes& lanes);
  void find_cut_off();
};

// The move opposite to m (stay for stay).
inline int opposite_move(int m) {
  static constexpr std::array<std::int8_t, kMoveCount> table{0, 3, 4, 1, 2, 7, 8, 5, 6};
  return table[m];
}

}  // namespace taut::pibt8
