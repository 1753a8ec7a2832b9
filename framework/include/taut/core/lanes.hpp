#pragma once
// One-way corridors, the traffic rule of a warehouse whose aisles are one
// way (as the highways of Cohen, Uras and Koenig, SoCS 2015, made strict).
// A corridor cell is a free cell whose two neighbours across it are blocked
// (or off the map): for rows, the cells above and below; for columns, left
// and right. A move along a corridor, into or out of such a cell, must go
// the way of its row or column. Rows run alternately eastbound (x growing)
// and westbound, columns alternately southbound (y growing) and northbound:
// by bands of `rows` rows (`columns` columns), the first band eastbound
// (southbound); or, with kAlternate, row by row among the rows that hold a
// corridor, top to bottom, the first eastbound (columns likewise, left to
// right, the first southbound), so any aisle pitch alternates. Other moves
// (diagonals, moves in open areas and across an intersection) are free.
// Generators and resolvers that take lanes only make moves allowed here.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "taut/core/grid.hpp"

namespace taut {

struct Lanes {
  static constexpr int kAlternate = -1;  // rows or columns: corridor by corridor
  int rows = 0;     // rows per band, or kAlternate; 0: rows are two-way
  int columns = 0;  // columns per band, or kAlternate; 0: columns are two-way
  // With kAlternate, by row (column): 1 if eastbound (southbound); fit() fills them.
  std::vector<std::uint8_t> row_east, column_south;

  // True iff some corridor is one-way: rows or columns (or both) have lanes.
  bool on() const { return rows != 0 || columns != 0; }
  bool eastbound(int y) const {
    if (rows > 0) return (y / rows) % 2 == 0;
    return y >= 0 && y < int(row_east.size()) && row_east[std::size_t(y)];
  }
  bool southbound(int x) const {
    if (columns > 0) return (x / columns) % 2 == 0;
    return x >= 0 && x < int(column_south.size()) && column_south[std::size_t(x)];
  }
  // True iff kAlternate directions are still to be numbered for a grid.
  bool needs_fit() const {
    return (rows == kAlternate && row_east.empty()) ||
           (columns == kAlternate && column_south.empty());
  }
  // Numbers the corridor rows and columns of `g` for kAlternate (a no-op
  // for bands): a row holds a corridor if some free cell in it has both
  // cells above and below blocked and a free cell beside it. Any such row
  // counts (a one-wide doorway too), so on a map whose aisles are not a
  // regular lattice two neighbouring aisles may run the same way; bands
  // then give the directions instead.
  void fit(const Grid& g) {
    if (rows == kAlternate)
      row_east = alternate(g.height(), g.width(), [&](int y, int x) {
        return g.free(x, y) && g.blocked(x, y - 1) && g.blocked(x, y + 1) &&
               (g.free(x - 1, y) || g.free(x + 1, y));
      });
    if (columns == kAlternate)
      column_south = alternate(g.width(), g.height(), [&](int x, int y) {
        return g.free(x, y) && g.blocked(x - 1, y) && g.blocked(x + 1, y) &&
               (g.free(x, y - 1) || g.free(x, y + 1));
      });
  }
  // The lanes of a config: none unless `on`; a count of 0 rows (columns)
  // means corridor by corridor.
  static Lanes of(bool on, int rows, int columns) {
    Lanes lanes;
    if (!on) return lanes;
    lanes.rows = rows > 0 ? rows : kAlternate;
    lanes.columns = columns > 0 ? columns : kAlternate;
    return lanes;
  }

 private:
  // 1 for the lines (rows or columns, `count` of them, `length` cells each)
  // before which an even number of lines hold a corridor cell.
  template <class Corridor>
  static std::vector<std::uint8_t> alternate(int count, int length, Corridor corridor) {
    std::vector<std::uint8_t> first(std::size_t(count), 0);
    int k = 0;
    for (int line = 0; line < count; ++line) {
      first[std::size_t(line)] = std::uint8_t(k % 2 == 0);
      for (int cell = 0; cell < length; ++cell)
        if (corridor(line, cell)) {
          ++k;
          break;
        }
    }
    return first;
  }
};

// True iff the move (dx, dy) from (x, y) runs along a one-wide corridor
// against its band. False for diagonals, stays and without lanes.
inline bool against_lane(const Grid& g, const Lanes& lanes, int x, int y, int dx, int dy) {
  if (!lanes.on() || (dx != 0) == (dy != 0)) return false;
  if (dy == 0) {
    if (lanes.rows == 0) return false;
    const bool corridor = (g.blocked(x, y - 1) && g.blocked(x, y + 1)) ||
                          (g.blocked(x + dx, y - 1) && g.blocked(x + dx, y + 1));
    return corridor && (dx > 0) != lanes.eastbound(y);
  }
  if (lanes.columns == 0) return false;
  const bool corridor = (g.blocked(x - 1, y) && g.blocked(x + 1, y)) ||
                        (g.blocked(x - 1, y + dy) && g.blocked(x + 1, y + dy));
  return corridor && (dy > 0) != lanes.southbound(x);
}

}  // namespace taut
