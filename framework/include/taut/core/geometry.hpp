#pragma once
// Exact continuous-time geometry of disks moving on straight segments.
//
// Two agents collide iff at some real time their centres are closer than
// r_i + r_j - kContactTolerance (open disks). An agent hits the map iff its
// disk overlaps a blocked cell or leaves the map.
#include <optional>

#include <Eigen/Core>

#include "taut/core/export.hpp"
#include "taut/core/grid.hpp"

namespace taut {

using Vec2 = Eigen::Vector2d;

inline constexpr double kContactTolerance = 1e-6;

// Relative motion over a piece of duration T: offset w(tau) = w0 + v * tau,
// tau in [0, T].
struct RelativeMotion {
  Vec2 w0;
  Vec2 v;
  double duration;
};

struct PieceContact {
  double min_distance;  // min over tau in [0, T] of |w(tau)|
  double tau_min;       // where that minimum is reached
  std::optional<double> first_contact;  // first tau with |w(tau)| < R, if any
};

// Minimum distance and first contact at combined radius R on one linear piece.
TAUT_API PieceContact piece_contact(const RelativeMotion& m, double R);

// The open interval of tau in [0, T] during which |w(tau)| < R, or nothing.
// This is the unsafe interval of a disk moving on a segment relative to
// another (SIPP's moving obstacles).
struct Interval {
  double lo;
  double hi;
};
TAUT_API std::optional<Interval> unsafe_interval(const RelativeMotion& m, double R);

// Distance from the point p to the segment [a, b].
TAUT_API double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b);

// Distance between the segments [a, b] and [c, d]; zero if they cross.
TAUT_API double segment_segment_distance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

// Distance from the segment [a, b] to the closed axis-aligned box [lo, hi];
// zero if they meet.
TAUT_API double segment_box_distance(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi);

// Distance from the segment [a, b] to the closed square of cell (cx, cy);
// zero if the segment meets the square.
TAUT_API double segment_cell_distance(const Vec2& a, const Vec2& b, int cx, int cy);

// True iff a disk of radius r swept along [a, b] overlaps no blocked cell and
// stays inside the map.
TAUT_API bool segment_clear(const Grid& grid, const Vec2& a, const Vec2& b, double r);

// The smallest clearance (distance to the nearest blocked cell or map border,
// minus r) of a disk of radius r swept along [a, b]; negative means overlap.
// Cells farther than r + 1 from the segment are not examined.
TAUT_API double segment_clearance(const Grid& grid, const Vec2& a, const Vec2& b, double r);

inline Vec2 cell_centre(const Grid& g, CellId c) {
  return {static_cast<double>(g.x_of(c)), static_cast<double>(g.y_of(c))};
}

}  // namespace taut
