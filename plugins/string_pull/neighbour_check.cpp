#include "neighbour_check.hpp"

#include <algorithm>
#include <cmath>

namespace taut::string_pull {

namespace {

// Finer than SIPP's default: a check asks about a thin strip over a short time.
constexpr int kBucketCells = 4;
constexpr double kWindow = 2.0;
constexpr double kBoundary = 1e-7;  // well inside one window, well above rounding

Vec2 lerp(const Waypoint& a, const Waypoint& b, double t) {
  return a.pos() + ((t - a.t) / (b.t - a.t)) * (b.pos() - a.pos());
}

// True iff the relative motion comes closer than R (piece_contact's
// first_contact, without the distances themselves).
bool comes_closer(const RelativeMotion& m, double R) {
  const double R2 = R * R;
  if (m.w0.squaredNorm() < R2) return true;
  const double a = m.v.squaredNorm();
  if (!(a > 0.0)) return false;
  const double tau = std::clamp(-m.w0.dot(m.v) / a, 0.0, m.duration);
  return (m.w0 + tau * m.v).squaredNorm() < R2;
}

// True iff `other` stays farther than R from the box [lo, hi] over [from, to]
// (its positions then lie in the box of its waypoints inside and its two ends).
bool apart(const Trajectory& other, const Vec2& lo, const Vec2& hi, double R, double from, double to) {
  const std::vector<Waypoint>& w = other.waypoints;
  auto later = [](double v, const Waypoint& p) { return v < p.t; };
  std::size_t k = std::upper_bound(w.begin(), w.end(), from, later) - w.begin();
  Vec2 olo = k == 0 ? w.front().pos() : k == w.size() ? w.back().pos() : lerp(w[k - 1], w[k], from);
  Vec2 ohi = olo;
  for (; k < w.size() && w[k].t <= to; ++k) {
    olo = olo.cwiseMin(w[k].pos());
    ohi = ohi.cwiseMax(w[k].pos());
  }
  if (k > 0 && k < w.size()) {
    const Vec2 e = lerp(w[k - 1], w[k], to);
    olo = olo.cwiseMin(e);
    ohi = ohi.cwiseMax(e);
  }
  const double gx = std::max({lo.x() - ohi.x(), olo.x() - hi.x(), 0.0});
  const double gy = std::max({lo.y() - ohi.y(), olo.y() - hi.y(), 0.0});
  return gx * gx + gy * gy > R * R;
}

}  // namespace

bool stretch_clear(const std::vector<Waypoint>& stretch, const Trajectory& other, double R, double from,
                   double to) {
  if (stretch.size() < 2 || other.empty()) return true;
  from = std::max(from, stretch.front().t);
  to = std::min(to, stretch.back().t);
  if (!(from <= to)) return true;
  const std::vector<Waypoint>& w = other.waypoints;
  const double threshold = R - 0.5 * kContactTolerance;
  auto later = [](double v, const Waypoint& p) { return v < p.t; };
  // i: the stretch's waypoint ending the piece at the current time s; k: the
  // first of other's waypoints later than s (0: before it starts, size: after
  // it ends).
  std::size_t i = std::upper_bound(stretch.begin(), stretch.end(), from, later) - stretch.begin();
  std::size_t k = std::upper_bound(w.begin(), w.end(), from, later) - w.begin();
  i = std::clamp<std::size_t>(i, 1, stretch.size() - 1);
  auto other_at = [&](double t) -> Vec2 {
    if (k == 0) return w.front().pos();
    if (k == w.size()) return w.back().pos();
    return lerp(w[k - 1], w[k], t);
  };
  double s = from;
  Vec2 pa = lerp(stretch[i - 1], stretch[i], s), pb = other_at(s);
  if ((pa - pb).norm() < threshold) return false;
  while (s < to) {
    double e = std::min(stretch[i].t, to);
    const bool other_cut = k < w.size() && w[k].t <= e;
    if (other_cut) e = w[k].t;
    const Vec2 qa = e == stretch[i].t ? stretch[i].pos() : lerp(stretch[i - 1], stretch[i], e);
    const Vec2 qb = other_cut ? w[k].pos() : other_at(e);
    const double dt = e - s;
    if (dt > 0.0) {
      const RelativeMotion m{pa - pb, ((qa - pa) - (qb - pb)) / dt, dt};
      if (comes_closer(m, threshold)) return false;
    }
    if (e == stretch[i].t && i + 1 < stretch.size()) ++i;
    if (other_cut) ++k;
    s = e;
    pa = qa;
    pb = qb;
  }
  return true;
}

NeighbourCheck::NeighbourCheck(const Grid& grid, const std::vector<Trajectory>& trajectories,
                               const std::vector<double>& radii, double t0)
    : trajectories_(trajectories), radii_(radii), index_(grid, trajectories, t0, kBucketCells, kWindow) {
  for (double r : radii) max_radius_ = std::max(max_radius_, r);
}

bool NeighbourCheck::clear(int agent, const std::vector<Waypoint>& stretch) {
  if (stretch.size() < 2) return true;
  const double r = radii_[agent];
  // The agent that refused this agent's previous candidate refuses most of
  // the next ones (the same neighbour, a nearby segment): test it first, over
  // the whole span. The answer is the same, only sooner.
  if (blocked_ != agent) blocker_ = -1;
  if (blocker_ >= 0) {
    ++pairs_tested_;
    if (!stretch_clear(stretch, trajectories_[blocker_], r + radii_[blocker_])) return false;
  }
  const double W = index_.window_length();
  const double ta = stretch.front().t, tb = stretch.back().t;
  // One query per index window: the stretch's part in that window is small
  // even when the whole stretch is long.
  std::size_t i = 1;
  for (double s = ta; s < tb;) {
    const double e = std::min(tb, index_.window_start(static_cast<std::int32_t>(std::floor((s - index_.t0()) / W)) + 1));
    const double end = e > s ? e : tb;  // guards against a window that does not advance
    while (i + 1 < stretch.size() && stretch[i].t <= s) ++i;
    Vec2 lo = lerp(stretch[i - 1], stretch[i], s), hi = lo;
    for (std::size_t k = i; k < stretch.size() && stretch[k].t < end; ++k) {
      lo = lo.cwiseMin(stretch[k].pos());
      hi = hi.cwiseMax(stretch[k].pos());
    }
    std::size_t j = i;
    while (j + 1 < stretch.size() && stretch[j].t < end) ++j;
    const Vec2 pe = lerp(stretch[j - 1], stretch[j], std::min(end, stretch[j].t));
    lo = lo.cwiseMin(pe);
    hi = hi.cwiseMax(pe);
    // A window's entries hold its pieces up to its closing boundary, so
    // [s, end) in windows alone is a superset for [s, end]; the next window
    // starts at end.
    index_.query(lo, hi, r + max_radius_, s, end < tb ? end - kBoundary : end, hits_);
    int last = -1;
    for (const IndexHit& h : hits_) {  // sorted by agent
      if (h.agent == last || h.agent == agent || h.agent == blocker_) continue;
      last = h.agent;
      const Trajectory& other = trajectories_[h.agent];
      const double R = r + radii_[h.agent];
      if (other.empty() || apart(other, lo, hi, R, s, end)) continue;
      ++pairs_tested_;
      if (!stretch_clear(stretch, other, R, s, end)) {
        blocked_ = agent;
        blocker_ = h.agent;
        return false;
      }
    }
    s = end;
  }
  return true;
}

}  // namespace taut::string_pull
