#include "taut/core/floor_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "taut/core/geometry.hpp"

namespace taut {

namespace {

constexpr double kForever = std::numeric_limits<double>::infinity();

struct Closure {
  double from = 0.0, until = kForever;  // closed during [from, until)
  int line = 0;
};

// Per cell, the times it is closed: events applied in step order (a block of
// a closed cell and an unblock of an open one change nothing).
std::vector<std::vector<Closure>> closures(const Grid& grid, std::vector<FloorEvent> events) {
  std::stable_sort(events.begin(), events.end(),
                   [](const FloorEvent& a, const FloorEvent& b) { return a.step < b.step; });
  std::vector<std::vector<Closure>> closed(grid.size());
  for (const FloorEvent& e : events) {
    if (e.kind == FloorEvent::Kind::Fail) continue;
    for (int y = std::max(0, e.y); y < std::min(grid.height(), e.y + e.h); ++y)
      for (int x = std::max(0, e.x); x < std::min(grid.width(), e.x + e.w); ++x) {
        auto& list = closed[std::size_t(grid.id(x, y))];
        const bool open = list.empty() || list.back().until != kForever;
        if (e.kind == FloorEvent::Kind::Block && open)
          list.push_back({double(e.step), kForever, e.line});
        else if (e.kind == FloorEvent::Kind::Unblock && !open)
          list.back().until = double(e.step);
      }
  }
  return closed;
}

// Does the disk of radius r moving a -> b over [t0, t1] overlap the cell's
// square at some time in [s0, s1]? The sub-segment over the common times.
bool overlaps(const Waypoint& p, const Waypoint& q, double r, int cx, int cy, double s0, double s1) {
  const double t0 = std::max(p.t, s0), t1 = std::min(q.t, s1);
  if (t1 < t0) return false;
  auto at = [&](double t) {
    if (p.x == q.x && p.y == q.y) return Vec2(p.x, p.y);  // at rest (also the unbounded end pieces)
    const double u = q.t > p.t ? (t - p.t) / (q.t - p.t) : 0.0;
    return Vec2(p.x + (q.x - p.x) * u, p.y + (q.y - p.y) * u);
  };
  return segment_cell_distance(at(t0), at(t1), cx, cy) < r - kContactTolerance;
}

bool overlaps_at(const Trajectory& tr, double r, int cx, int cy, double t) {
  const Vec2 p = tr.at(t);
  return segment_cell_distance(p, p, cx, cy) < r - kContactTolerance;
}

// The pieces of a trajectory, with its resting ends as pieces to infinity.
template <class F>
void for_each_piece(const Trajectory& tr, F&& f) {
  const auto& w = tr.waypoints;
  if (w.empty()) return;
  f(Waypoint{-kForever, w.front().x, w.front().y}, w.front());
  for (std::size_t k = 1; k < w.size(); ++k) f(w[k - 1], w[k]);
  f(w.back(), Waypoint{kForever, w.back().x, w.back().y});
}

}  // namespace

std::vector<FloorViolation> check_floor(const Grid& grid, const std::vector<Trajectory>& trajectories,
                                        const std::vector<double>& radii, const std::vector<FloorEvent>& events,
                                        const FloorCheckOptions& options) {
  std::vector<FloorViolation> out;
  auto full = [&] { return options.max_violations > 0 && out.size() >= options.max_violations; };
  const auto closed = closures(grid, events);
  for (std::size_t i = 0; i < trajectories.size() && !full(); ++i) {
    const Trajectory& tr = trajectories[i];
    const double r = radii[i];
    bool found = false;  // one violation an agent: its first
    for_each_piece(tr, [&](const Waypoint& p, const Waypoint& q) {
      if (found || full()) return;
      // The cells the swept disk can reach.
      const double t0 = std::isfinite(p.t) ? p.t : q.t;
      const int x0 = int(std::floor(std::min(p.x, q.x) - r + 0.5)), x1 = int(std::ceil(std::max(p.x, q.x) + r - 0.5));
      const int y0 = int(std::floor(std::min(p.y, q.y) - r + 0.5)), y1 = int(std::ceil(std::max(p.y, q.y) + r - 0.5));
      for (int cy = std::max(0, y0); cy <= std::min(grid.height() - 1, y1); ++cy)
        for (int cx = std::max(0, x0); cx <= std::min(grid.width() - 1, x1); ++cx)
          for (const Closure& c : closed[std::size_t(grid.id(cx, cy))]) {
            // Caught inside when it closed: the first `leave_within` steps are its way out.
            const bool caught = overlaps_at(tr, r, cx, cy, c.from);
            const double grace = caught ? std::min(c.until, c.from + options.leave_within) : c.from;
            if (caught && overlaps(p, q, r, cx, cy, grace, c.until) && grace < c.until) {
              out.push_back({FloorViolation::Kind::StayedInClosed, int(i), std::max(t0, grace), {cx, cy}, c.line});
              found = true;
              return;
            }
            if (!caught && overlaps(p, q, r, cx, cy, c.from, c.until) && (q.t > c.from || !std::isfinite(q.t))) {
              out.push_back({FloorViolation::Kind::EnteredClosed, int(i), std::max(t0, c.from), {cx, cy}, c.line});
              found = true;
              return;
            }
          }
    });
  }
  for (const FloorEvent& e : events) {
    if (e.kind != FloorEvent::Kind::Fail || full()) continue;
    if (e.agent < 0 || std::size_t(e.agent) >= trajectories.size()) continue;
    const Trajectory& tr = trajectories[std::size_t(e.agent)];
    const double from = double(e.step), until = e.duration < 0 ? kForever : from + e.duration;
    const Vec2 at = tr.at(from);
    for (const Waypoint& w : tr.waypoints)
      if (w.t > from && w.t <= until && (w.pos() - at).norm() > 1e-9) {
        out.push_back({FloorViolation::Kind::MovedWhileDown, e.agent, w.t, {-1, -1}, e.line});
        break;
      }
  }
  return out;
}

}  // namespace taut
