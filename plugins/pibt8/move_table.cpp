#include "move_table.hpp"

#include "taut/core/geometry.hpp"
#include "taut/core/moves.hpp"

namespace taut::pibt8 {

double MoveTable::min_distance(int dx, int dy, int mi, int mj) {
  // Offset of j relative to i: w(tau) = (dx, dy) + tau * (m_j - m_i).
  const RelativeMotion rel{Vec2(dx, dy),
                           Vec2(kMoves[mj].dx - kMoves[mi].dx, kMoves[mj].dy - kMoves[mi].dy), 1.0};
  return piece_contact(rel, 0.0).min_distance;
}

MoveTable::MoveTable(double radius_sum) : radius_sum_(radius_sum) {
  for (int dy = -2; dy <= 2; ++dy) {
    for (int dx = -2; dx <= 2; ++dx) {
      const int o = offset_index(dx, dy);
      for (int mi = 0; mi < 9; ++mi) {
        std::uint16_t bits = 0;
        for (int mj = 0; mj < 9; ++mj) {
          // The same cell (dx = dy = 0) is never a real pair: mark it unsafe.
          const bool hit =
              (dx == 0 && dy == 0) || min_distance(dx, dy, mi, mj) < radius_sum - kContactTolerance;
          if (hit) bits |= std::uint16_t(1u << mj);
        }
        bits_[o][mi] = bits;
      }
    }
  }
}

}  // namespace taut::pibt8
