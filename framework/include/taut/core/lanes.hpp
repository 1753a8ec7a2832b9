#pragma once
// One-way corridors, the traffic rule of a warehouse whose aisles are one
// way (as the highways of Cohen, Uras and Koenig, SoCS 2015, made strict).
// A corridor cell is a free cell whose two neighbours across it are blocked
// (or off the map): for rows, the cells above and below; for columns, left
// and right. A move along a corridor, into or out of such a cell, must go
// the way of its band: rows are cut into bands of `rows` rows, alternately
// eastbound (x growing; the first band) and westbound; columns into bands of
// `columns` columns, alternately southbound (y growing; the first band) and
// northbound. Other moves (diagonals, moves in open areas and across an
// intersection) are free. Generators and resolvers that take lanes only
// make moves allowed here.
#include "taut/core/grid.hpp"

namespace taut {

struct Lanes {
  int rows = 0;     // rows per band; 0 (with columns 0): no lanes
  int columns = 0;  // columns per band
  bool on() const { return rows > 0 && columns > 0; }
};

// True iff the move (dx, dy) from (x, y) runs along a one-wide corridor
// against its band. False for diagonals, stays and without lanes.
inline bool against_lane(const Grid& g, const Lanes& lanes, int x, int y, int dx, int dy) {
  if (!lanes.on() || (dx != 0) == (dy != 0)) return false;
  if (dy == 0) {
    const bool corridor = (g.blocked(x, y - 1) && g.blocked(x, y + 1)) ||
                          (g.blocked(x + dx, y - 1) && g.blocked(x + dx, y + 1));
    return corridor && (dx > 0) != ((y / lanes.rows) % 2 == 0);
  }
  const bool corridor = (g.blocked(x - 1, y) && g.blocked(x + 1, y)) ||
                        (g.blocked(x - 1, y + dy) && g.blocked(x + 1, y + dy));
  return corridor && (dy > 0) != ((x / lanes.columns) % 2 == 0);
}

}  // namespace taut
