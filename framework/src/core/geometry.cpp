#include "taut/core/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace taut {

PieceContact piece_contact(const RelativeMotion& m, double R) {
  const double a = m.v.squaredNorm();
  const double b = 2.0 * m.w0.dot(m.v);
  const double c = m.w0.squaredNorm();
  const double T = m.duration;
  PieceContact out{};
  out.tau_min = a > 0.0 ? std::clamp(-m.w0.dot(m.v) / a, 0.0, T) : 0.0;
  out.min_distance = (m.w0 + out.tau_min * m.v).norm();
  const double R2 = R * R;
  if (R <= 0.0) return out;  // no distance is below a non-positive R
  if (c < R2) {
    out.first_contact = 0.0;
  } else if (a > 0.0 && out.min_distance < R) {
    const double disc = b * b - 4.0 * a * (c - R2);
    const double root = (-b - std::sqrt(std::max(0.0, disc))) / (2.0 * a);
    out.first_contact = std::clamp(root, 0.0, T);
  }
  return out;
}

std::optional<Interval> unsafe_interval(const RelativeMotion& m, double R) {
  const double a = m.v.squaredNorm();
  const double c = m.w0.squaredNorm();
  const double T = m.duration;
  const double R2 = R * R;
  if (R <= 0.0) return std::nullopt;
  if (a == 0.0) {
    if (c < R2) return Interval{0.0, T};
    return std::nullopt;
  }
  const double b = 2.0 * m.w0.dot(m.v);
  const double disc = b * b - 4.0 * a * (c - R2);
  if (disc <= 0.0) return std::nullopt;
  const double s = std::sqrt(disc);
  const double lo = std::max(0.0, (-b - s) / (2.0 * a));
  const double hi = std::min(T, (-b + s) / (2.0 * a));
  if (!(lo < hi)) return std::nullopt;
  return Interval{lo, hi};
}

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (a + s * d - p).norm();
}

namespace {

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

double segment_segment_distance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(a, b, c), d2 = cross(a, b, d), d3 = cross(c, d, a), d4 = cross(c, d, b);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return 0.0;
  return std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d), point_segment_distance(c, a, b),
                   point_segment_distance(d, a, b)});
}

namespace {

double point_box_distance(const Vec2& p, const Vec2& lo, const Vec2& hi) {
  const double dx = std::max({lo.x() - p.x(), 0.0, p.x() - hi.x()});
  const double dy = std::max({lo.y() - p.y(), 0.0, p.y() - hi.y()});
  return std::hypot(dx, dy);
}

// Liang-Barsky: does the segment meet the closed box?
bool segment_meets_box(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {a.x() - lo.x(), hi.x() - a.x(), a.y() - lo.y(), hi.y() - a.y()};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
    } else {
      const double r = q[i] / p[i];
      if (p[i] < 0.0) t0 = std::max(t0, r);
      else t1 = std::min(t1, r);
      if (t0 > t1) return false;
    }
  }
  return true;
}

// Calls f(cx, cy) for every in-bounds cell whose square may lie within
// `margin` of the segment [a, b]: one column strip at a time, so the work is
// proportional to the segment's length, not its bounding box.
template <class F>
bool for_cells_near(const Grid& g, const Vec2& a, const Vec2& b, double margin, F&& f) {
  const double xlo = std::min(a.x(), b.x()), xhi = std::max(a.x(), b.x());
  const int cx0 = std::max(0, static_cast<int>(std::floor(xlo - margin + 0.5)));
  const int cx1 = std::min(g.width() - 1, static_cast<int>(std::ceil(xhi + margin - 0.5)));
  const Vec2 d = b - a;
  for (int cx = cx0; cx <= cx1; ++cx) {
    // The part of the segment whose x lies in the column widened by margin.
    const double sx0 = std::max(xlo, cx - 0.5 - margin), sx1 = std::min(xhi, cx + 0.5 + margin);
    double ylo, yhi;
    if (d.x() == 0.0) {
      ylo = std::min(a.y(), b.y());
      yhi = std::max(a.y(), b.y());
    } else {
      const double y0 = a.y() + (sx0 - a.x()) / d.x() * d.y();
      const double y1 = a.y() + (sx1 - a.x()) / d.x() * d.y();
      ylo = std::min(y0, y1);
      yhi = std::max(y0, y1);
    }
    const int cy0 = std::max(0, static_cast<int>(std::floor(ylo - margin + 0.5)));
    const int cy1 = std::min(g.height() - 1, static_cast<int>(std::ceil(yhi + margin - 0.5)));
    for (int cy = cy0; cy <= cy1; ++cy)
      if (!f(cx, cy)) return false;
  }
  return true;
}

double border_clearance(const Grid& g, const Vec2& p) {
  return std::min({p.x() + 0.5, g.width() - 0.5 - p.x(), p.y() + 0.5, g.height() - 0.5 - p.y()});
}

}  // namespace

double segment_box_distance(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi) {
  if (segment_meets_box(a, b, lo, hi)) return 0.0;
  double best = std::min(point_box_distance(a, lo, hi), point_box_distance(b, lo, hi));
  for (double x : {lo.x(), hi.x()})
    for (double y : {lo.y(), hi.y()}) best = std::min(best, point_segment_distance(Vec2(x, y), a, b));
  return best;
}

double segment_cell_distance(const Vec2& a, const Vec2& b, int cx, int cy) {
  return segment_box_distance(a, b, Vec2(cx - 0.5, cy - 0.5), Vec2(cx + 0.5, cy + 0.5));
}

bool segment_clear(const Grid& g, const Vec2& a, const Vec2& b, double r) {
  const double need = r - kContactTolerance;
  if (border_clearance(g, a) < need || border_clearance(g, b) < need) return false;
  return for_cells_near(g, a, b, r, [&](int cx, int cy) {
    return !g.blocked(cx, cy) || segment_cell_distance(a, b, cx, cy) >= need;
  });
}

double segment_clearance(const Grid& g, const Vec2& a, const Vec2& b, double r) {
  double best = std::min(border_clearance(g, a), border_clearance(g, b));
  for_cells_near(g, a, b, r + 1.0, [&](int cx, int cy) {
    if (g.blocked(cx, cy)) best = std::min(best, segment_cell_distance(a, b, cx, cy));
    return true;
  });
  return best - r;
}

}  // namespace taut
