#include "neighbour_check.hpp"

#include <algorithm>
#include <cmath>

namespace taut::string_pull {

namespace {

// Finer than SIPP's default: a check asks about a thin strip over a short time.
constexpr int kBucketCells = 4;
constexpr double kWindow = 2.0;
constexpr double kBoundary = 1e-7;  // well inside one window, well above rounding
constexpr double kBoxSlack = 1e-6;  // a window's box covers a little more than the window
constexpr double kMaxBoxes = 1 << 21;  // 32 MB of window boxes at most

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

// The box of `other`'s positions over [from, to]: its waypoints inside and
// its two ends (it rests at its first and last waypoint outside its span).
// `k` starts at most at the first waypoint later than `from` and is left
// there, so boxes of later spans can go on from it.
void position_box(const Trajectory& other, double from, double to, Vec2& olo, Vec2& ohi, std::size_t& k0) {
  const std::vector<Waypoint>& w = other.waypoints;
  while (k0 < w.size() && w[k0].t <= from) ++k0;
  std::size_t k = k0;
  olo = k == 0 ? w.front().pos() : k == w.size() ? w.back().pos() : lerp(w[k - 1], w[k], from);
  ohi = olo;
  for (; k < w.size() && w[k].t <= to; ++k) {
    olo = olo.cwiseMin(w[k].pos());
    ohi = ohi.cwiseMax(w[k].pos());
  }
  if (k > 0 && k < w.size()) {
    const Vec2 e = lerp(w[k - 1], w[k], to);
    olo = olo.cwiseMin(e);
    ohi = ohi.cwiseMax(e);
  }
}

// True iff the boxes [lo, hi] and [olo, ohi] are farther apart than R.
bool boxes_apart(const Vec2& lo, const Vec2& hi, const Vec2& olo, const Vec2& ohi, double R) {
  const double gx = std::max({lo.x() - ohi.x(), olo.x() - hi.x(), 0.0});
  const double gy = std::max({lo.y() - ohi.y(), olo.y() - hi.y(), 0.0});
  return gx * gx + gy * gy > R * R;
}

// True iff `other` stays farther than R from the box [lo, hi] over [from, to].
bool apart(const Trajectory& other, const Vec2& lo, const Vec2& hi, double R, double from, double to) {
  Vec2 olo, ohi;
  auto later = [](double v, const Waypoint& p) { return v < p.t; };
  std::size_t k = std::upper_bound(other.waypoints.begin(), other.waypoints.end(), from, later) -
                  other.waypoints.begin();
  position_box(other, from, to, olo, ohi, k);
  return boxes_apart(lo, hi, olo, ohi, R);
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
    : trajectories_(trajectories), radii_(radii), index_(grid, trajectories, t0, kBucketCells, kWindow),
      seen_(trajectories.size(), 0) {
  for (double r : radii) max_radius_ = std::max(max_radius_, r);
  double end = t0;
  for (const Trajectory& t : trajectories)
    if (!t.empty()) end = std::max(end, t.end_time());
  const double agents = std::max<double>(1.0, static_cast<double>(trajectories.size()));
  windows_ = static_cast<std::int32_t>(std::min(std::floor((end - t0) / kWindow) + 1.0, std::floor(kMaxBoxes / agents)));
  boxes_.resize(trajectories.size() * static_cast<std::size_t>(windows_));
  for (int a = 0; a < static_cast<int>(trajectories.size()); ++a) refresh_boxes(a, t0, end);
}

void NeighbourCheck::refresh_boxes(int agent, double from, double to) {
  const Trajectory& t = trajectories_[agent];
  if (t.empty()) return;
  const double W = index_.window_length();
  const auto first = static_cast<std::int32_t>(std::max(0.0, std::floor((from - index_.t0()) / W) - 1.0));
  const auto last = static_cast<std::int32_t>(std::min<double>(windows_ - 1, std::floor((to - index_.t0()) / W) + 1.0));
  std::size_t k = 0;  // one walk along the trajectory for all the windows
  if (first > 0) {
    auto later = [](double v, const Waypoint& p) { return v < p.t; };
    k = std::upper_bound(t.waypoints.begin(), t.waypoints.end(), index_.window_start(first) - kBoxSlack, later) -
        t.waypoints.begin();
  }
  for (std::int32_t w = first; w <= last; ++w) {
    Vec2 lo, hi;
    position_box(t, index_.window_start(w) - kBoxSlack, index_.window_start(w + 1) + kBoxSlack, lo, hi, k);
    Box& b = boxes_[static_cast<std::size_t>(agent) * windows_ + w];
    for (int d = 0; d < 2; ++d) {
      b.lo[d] = std::nextafter(static_cast<float>(lo[d]), -INFINITY);
      b.hi[d] = std::nextafter(static_cast<float>(hi[d]), INFINITY);
    }
  }
}

const std::vector<int>& NeighbourCheck::candidates(std::int32_t window, const TrajectoryIndex::Buckets& box,
                                                   double from, double to) {
  // The same window, buckets and times give the same answer until the index
  // changes: the timings of one shortcut and the ends tried from one start
  // share most windows.
  Memo& m = memo_[static_cast<std::size_t>(window) & (memo_.size() - 1)];
  if (m.generation == generation_ && m.window == window && m.from == from && m.to == to && m.box == box)
    return m.agents;
  m.generation = generation_;
  m.window = window;
  m.from = from;
  m.to = to;
  m.box = box;
  index_.query_agents(box, from, to, m.agents, seen_);
  return m.agents;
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
    // The window's position boxes answer most "apart" tests without a search
    // (they cover [s, end], so they say "apart" only when the exact box does).
    const std::int32_t wi = static_cast<std::int32_t>(std::floor((s - index_.t0()) / W));
    const bool boxed = wi >= 0 && wi < windows_ && index_.window_start(wi) <= s &&
                       end <= index_.window_start(wi + 1);
    for (int j : candidates(wi, index_.buckets(lo, hi, r + max_radius_), s, end < tb ? end - kBoundary : end)) {
      if (j == agent || j == blocker_) continue;
      const Trajectory& other = trajectories_[j];
      const double R = r + radii_[j];
      if (other.empty()) continue;
      if (boxed) {
        const Box& b = boxes_[static_cast<std::size_t>(j) * windows_ + wi];
        if (boxes_apart(lo, hi, Vec2(b.lo[0], b.lo[1]), Vec2(b.hi[0], b.hi[1]), R)) continue;
      }
      if (apart(other, lo, hi, R, s, end)) continue;
      ++pairs_tested_;
      if (!stretch_clear(stretch, other, R, s, end)) {
        blocked_ = agent;
        blocker_ = j;
        return false;
      }
    }
    s = end;
  }
  return true;
}

}  // namespace taut::string_pull
