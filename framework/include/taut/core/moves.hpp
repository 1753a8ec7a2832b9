#pragma once
// Grid moves: 8-connected with no corner cutting (a diagonal move needs both
// orthogonal cells free), or 4-connected. A move takes one time unit.
#include <array>

#include "taut/core/grid.hpp"

namespace taut {

struct Move {
  int dx;
  int dy;
};

// Index 0 is "stay"; 1-4 orthogonal; 5-8 diagonal.
inline constexpr std::array<Move, 9> kMoves{{{0, 0},
                                             {1, 0},
                                             {0, 1},
                                             {-1, 0},
                                             {0, -1},
                                             {1, 1},
                                             {-1, 1},
                                             {-1, -1},
                                             {1, -1}}};

inline bool move_allowed(const Grid& g, int x, int y, int dx, int dy) {
  if (g.blocked(x + dx, y + dy)) return false;
  if (dx != 0 && dy != 0) return g.free(x + dx, y) && g.free(x, y + dy);
  return true;
}

// True iff a and b are the same cell or one legal move apart.
inline bool adjacent_or_same(const Grid& g, CellId a, CellId b, int connectivity) {
  const int dx = g.x_of(b) - g.x_of(a);
  const int dy = g.y_of(b) - g.y_of(a);
  if (dx < -1 || dx > 1 || dy < -1 || dy > 1) return false;
  if (connectivity == 4 && dx != 0 && dy != 0) return false;
  return move_allowed(g, g.x_of(a), g.y_of(a), dx, dy);
}

}  // namespace taut
