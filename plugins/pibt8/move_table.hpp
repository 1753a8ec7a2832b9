#pragma once
// Disk-safe move pairs for 8-connected PIBT (the paper's Section 3.1,
// "Eight connected PiBT").
//
// Vertex and swap conflicts are not enough for disks on an 8-connected grid:
// two diagonals crossing inside a 2x2 block collide, and so does a diagonal
// with an orthogonal move into the cell it vacates (the centres come within
// 0.447). The exact test: agent i moves linearly from p_i to p_i + m_i and
// agent j from p_j to p_j + m_j over one time unit; they collide iff the
// minimum distance between the centres is below R - kContactTolerance,
// R = r_i + r_j. Agents whose cells are more than two apart (Chebyshev) never
// collide within one step, so the whole test is a table over the relative
// offset p_j - p_i in [-2, 2]^2 and the two moves, built once per query for a
// uniform radius sum R (twice the largest radius: conservative for all pairs).
#include <array>
#include <cstdint>

namespace taut::pibt8 {

class MoveTable {
 public:
  static constexpr int kOffsets = 25;

  MoveTable() = default;
  explicit MoveTable(double radius_sum);

  double radius_sum() const { return radius_sum_; }
  // Index of the offset (dx, dy) = p_j - p_i, each in -2..2.
  static int offset_index(int dx, int dy) { return (dy + 2) * 5 + (dx + 2); }
  // Bit mj is set iff i moving mi and j (at `offset` from i) moving mj collide.
  std::uint16_t conflicts(int offset, int mi) const { return bits_[offset][mi]; }
  bool collide(int offset, int mi, int mj) const { return (bits_[offset][mi] >> mj) & 1u; }
  // The minimum centre distance of that pair of moves (exact).
  static double min_distance(int dx, int dy, int mi, int mj);

 private:
  double radius_sum_ = 0.0;
  std::array<std::array<std::uint16_t, 9>, kOffsets> bits_{};
};

}  // namespace taut::pibt8
