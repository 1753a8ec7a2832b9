#include "contact.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace taut::sipp {

namespace {

// Calls f(s, e, relative motion) for every common linear piece [s, e] of a and
// b inside [from, to], in time order, until f returns false. Resting pieces
// (before both start, after both end) have zero velocity and may be
// unbounded (s = -inf or e = +inf).
template <class F>
void for_common_pieces(const Trajectory& a, const Trajectory& b, double from, double to, F&& f) {
  if (a.empty() || b.empty() || !(from <= to)) return;
  const double first = std::min(a.start_time(), b.start_time());
  const double rest = std::max(a.end_time(), b.end_time());
  auto rest_piece = [&](double s, double e) {
    return f(s, e, RelativeMotion{a.at(s == -kForever ? e : s) - b.at(s == -kForever ? e : s),
                                  Vec2::Zero(), e - s});
  };
  if (from < first && !rest_piece(from, std::min(first, to))) return;
  const double lo = std::max(from, first), hi = std::min(to, rest);
  if (lo < hi) {
    std::vector<double> cuts{lo, hi};
    for (const Trajectory* tr : {&a, &b})
      for (const Waypoint& w : tr->waypoints)
        if (w.t > lo && w.t < hi) cuts.push_back(w.t);
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    Vec2 pa = a.at(lo), pb = b.at(lo);
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      const double s = cuts[i], e = cuts[i + 1];
      const Vec2 qa = a.at(e), qb = b.at(e);
      const double dt = e - s;
      if (!f(s, e, RelativeMotion{pa - pb, ((qa - pa) - (qb - pb)) / dt, dt})) return;
      pa = qa;
      pb = qb;
    }
  }
  if (to > rest) rest_piece(std::max(from, rest), to);
}

}  // namespace

std::optional<double> first_contact(const Trajectory& a, const Trajectory& b, double R, double from,
                                    double to, double tolerance) {
  std::optional<double> hit;
  for_common_pieces(a, b, from, to, [&](double s, double e, const RelativeMotion& m) {
    const PieceContact c = piece_contact(m, R - tolerance);
    if (c.first_contact) hit = std::isfinite(s) ? s + *c.first_contact : e;
    return !hit;
  });
  return hit;
}

double min_distance(const Trajectory& a, const Trajectory& b, double from, double to) {
  double best = kForever;
  for_common_pieces(a, b, from, to, [&](double, double, const RelativeMotion& m) {
    best = std::min(best, piece_contact(m, 0.0).min_distance);
    return true;
  });
  return best;
}

}  // namespace taut::sipp
