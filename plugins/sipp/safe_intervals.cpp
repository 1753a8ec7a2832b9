#include "safe_intervals.hpp"

#include <algorithm>
#include <cmath>

namespace taut::sipp {

namespace {
// Moving pieces are always bounded; anything longer is a caller's mistake.
constexpr double kFar = 1e12;
}  // namespace

void merge_intervals(std::vector<Interval>& v, double eps) {
  std::sort(v.begin(), v.end(), [](const Interval& x, const Interval& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi < y.hi;
  });
  std::size_t n = 0;
  for (const Interval& x : v) {
    if (n > 0 && x.lo <= v[n - 1].hi + eps) {
      v[n - 1].hi = std::max(v[n - 1].hi, x.hi);
    } else {
      v[n++] = x;
    }
  }
  v.resize(n);
}

std::vector<Interval> safe_intervals(const std::vector<ObstaclePiece>& pieces, const Vec2& p,
                                     double r, double from, double to, double margin) {
  std::vector<Interval> unsafe;
  for (const ObstaclePiece& o : pieces) {
    const double R = r + o.radius + margin;
    if (o.v.isZero()) {
      if ((o.p0 - p).norm() < R) unsafe.push_back({o.t0, o.t1});
      continue;
    }
    if (auto u = unsafe_interval({o.p0 - p, o.v, o.t1 - o.t0}, R))
      unsafe.push_back({o.t0 + u->lo, o.t0 + u->hi});
  }
  merge_intervals(unsafe, 0.0);
  std::vector<Interval> safe;
  double t = from;
  for (const Interval& u : unsafe) {
    if (u.hi <= t) continue;
    if (u.lo > t) safe.push_back({t, std::min(u.lo, to)});
    t = std::max(t, u.hi);
    if (t >= to) break;
  }
  if (t < to) safe.push_back({t, to});
  std::erase_if(safe, [](const Interval& s) { return !(s.lo < s.hi); });
  return safe;
}

std::optional<Interval> bad_departures(const Vec2& a, const Vec2& u, double d, double r,
                                       const ObstaclePiece& piece, double margin) {
  const double R = r + piece.radius + margin;
  const double R2 = R * R;
  if (piece.v.isZero()) {
    // A resting obstacle: the motion is in contact for sigma in (lo, hi), so
    // departures in (t0 - hi, t1 - lo) meet it.
    const auto c = unsafe_interval({a - piece.p0, u, d}, R);
    if (!c) return std::nullopt;
    return Interval{piece.t0 - c->hi, piece.t1 - c->lo};
  }
  const double s0 = piece.t0, s1 = piece.t1;
  const double T = s1 - s0;
  if (!(T >= 0.0) || !(T < kFar)) return std::nullopt;
  const Vec2 b = piece.at(s0);
  const Vec2& v = piece.v;
  // Offset at (sigma, q): D + u sigma - v q, sigma in [0, d], q in [0, T].
  const Vec2 D = a - b;
  auto inside = [&](double sg, double q) {
    return (D + u * sg - v * q).squaredNorm() <= R2 * (1.0 + 1e-12);
  };
  double fmin = kForever, fmax = -kForever;
  auto take = [&](double sg, double q) {
    fmin = std::min(fmin, q - sg);
    fmax = std::max(fmax, q - sg);
  };
  for (double sg : {0.0, d})
    for (double q : {0.0, T})
      if (inside(sg, q)) take(sg, q);
  // Roots of |E + w x|^2 = R^2 for x in [0, len].
  auto edge = [&](const Vec2& E, const Vec2& w, double len, auto&& emit) {
    const double A = w.squaredNorm();
    if (A == 0.0) return;
    const double B = 2.0 * E.dot(w), C = E.squaredNorm() - R2;
    const double disc = B * B - 4.0 * A * C;
    if (disc < 0.0) return;
    const double s = std::sqrt(disc);
    for (double x : {(-B - s) / (2.0 * A), (-B + s) / (2.0 * A)})
      if (x >= 0.0 && x <= len) emit(x);
  };
  for (double sg : {0.0, d}) edge(D + u * sg, -v, T, [&](double q) { take(sg, q); });
  for (double q : {0.0, T}) edge(D - v * q, u, d, [&](double sg) { take(sg, q); });
  // Tangent points of the ellipse in the direction of f = q - sigma: with
  // M = [u, -v], z = M^-1 (w - D) for |w| = R, f extreme at w = +-R k/|k|,
  // k = M^-T (-1, 1).
  const double det = u.x() * (-v.y()) - (-v.x()) * u.y();
  if (std::abs(det) > 1e-12) {
    // M^T = [[u.x, u.y], [-v.x, -v.y]]; solve M^T k = (-1, 1).
    const double kx = ((-1.0) * (-v.y()) - u.y() * 1.0) / det;
    const double ky = (u.x() * 1.0 - (-v.x()) * (-1.0)) / det;
    const Vec2 k(kx, ky);
    if (k.squaredNorm() > 0.0) {
      for (double sgn : {-1.0, 1.0}) {
        const Vec2 w = sgn * R * k.normalized() - D;
        // z = M^-1 w with M = [[u.x, -v.x], [u.y, -v.y]].
        const double sg = (w.x() * (-v.y()) - (-v.x()) * w.y()) / det;
        const double q = (u.x() * w.y() - u.y() * w.x()) / det;
        if (sg >= 0.0 && sg <= d && q >= 0.0 && q <= T) take(sg, q);
      }
    }
  }
  if (!(fmin < fmax)) return std::nullopt;
  return Interval{s0 + fmin, s0 + fmax};
}

}  // namespace taut::sipp
