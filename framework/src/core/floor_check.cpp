#include "taut/core/floor_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>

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

Vec2 along(const Waypoint& p, const Waypoint& q, double t) {
  if (p.x == q.x && p.y == q.y) return Vec2(p.x, p.y);  // at rest (also the unbounded pieces)
  const double u = (t - p.t) / (q.t - p.t);
  return Vec2(p.x + (q.x - p.x) * u, p.y + (q.y - p.y) * u);
}

// Does the disk moving p -> q overlap the cell's square at some time in [s0, s1]?
bool overlaps(const Waypoint& p, const Waypoint& q, double r, int cx, int cy, double s0, double s1) {
  const double t0 = std::max(p.t, s0), t1 = std::min(q.t, s1);
  if (t1 < t0 || (t1 == t0 && s1 == t1 && s1 > s0)) return false;  // [s0, s1) is half open
  return segment_cell_distance(along(p, q, t0), along(p, q, t1), cx, cy) < r - kContactTolerance;
}

// The pieces of a trajectory within [t0, t1], its resting ends included.
template <class F>
void for_each_piece(const Trajectory& tr, double t0, double t1, F&& f) {
  const auto& w = tr.waypoints;
  if (w.empty()) return;
  const Waypoint before{-kForever, w.front().x, w.front().y}, after{kForever, w.back().x, w.back().y};
  auto clip = [&](const Waypoint& p, const Waypoint& q) {
    if (q.t < t0 || p.t > t1) return;
    Waypoint a = p, b = q;
    if (a.t < t0) a = {t0, along(p, q, t0).x(), along(p, q, t0).y()};
    if (b.t > t1) b = {t1, along(p, q, t1).x(), along(p, q, t1).y()};
    f(a, b);
  };
  clip(before, w.front());
  for (std::size_t k = 1; k < w.size(); ++k) clip(w[k - 1], w[k]);
  clip(w.back(), after);
}

std::uint64_t key(std::size_t agent, CellId cell) { return (std::uint64_t(agent) << 32) | std::uint32_t(cell); }

}  // namespace

struct FloorChecker::Impl {
  const Grid& grid;
  std::vector<double> radii;
  std::vector<FloorEvent> fails;
  FloorCheckOptions options;
  std::vector<std::vector<Closure>> closed;
  std::vector<double> starts;              // distinct closing times
  std::unordered_set<std::uint64_t> caught;  // (agent, closing time's index): in a cell closing then
  std::vector<std::uint8_t> reported;      // one violation an agent: its first
  std::vector<FloorViolation> out;

  bool full() const { return options.max_violations > 0 && out.size() >= options.max_violations; }
  void report(FloorViolation v) {
    if (reported[std::size_t(v.agent)] || full()) return;
    reported[std::size_t(v.agent)] = 1;
    out.push_back(v);
  }

  // Agents whose disk is in a cell at the moment it closes, in [t0, t1]:
  // caught by that closing time.
  void mark_caught(const std::vector<Trajectory>& window, double t0, double t1) {
    for (std::size_t k = 0; k < starts.size(); ++k) {
      const double s = starts[k];
      if (s < t0 || s > t1) continue;
      for (std::size_t i = 0; i < window.size(); ++i) {
        if (window[i].empty() || caught.count(key(i, CellId(k)))) continue;
        const Vec2 p = window[i].at(s);
        const double r = radii[i];
        for (int cy = int(std::floor(p.y() - r + 0.5)); cy <= int(std::ceil(p.y() + r - 0.5)); ++cy)
          for (int cx = int(std::floor(p.x() - r + 0.5)); cx <= int(std::ceil(p.x() + r - 0.5)); ++cx) {
            if (!grid.in_bounds(cx, cy) || segment_cell_distance(p, p, cx, cy) >= r - kContactTolerance) continue;
            for (const Closure& c : closed[std::size_t(grid.id(cx, cy))])
              if (c.from == s) caught.insert(key(i, CellId(k)));
          }
      }
    }
  }

  // Caught by the closing at `from`: it may cross every cell closing then.
  bool is_caught(std::size_t agent, double from) const {
    const auto it = std::lower_bound(starts.begin(), starts.end(), from);
    return it != starts.end() && *it == from && caught.count(key(agent, CellId(it - starts.begin()))) > 0;
  }

  void check_piece(std::size_t i, const Waypoint& p, const Waypoint& q) {
    const double r = radii[i];
    const int x0 = int(std::floor(std::min(p.x, q.x) - r + 0.5)), x1 = int(std::ceil(std::max(p.x, q.x) + r - 0.5));
    const int y0 = int(std::floor(std::min(p.y, q.y) - r + 0.5)), y1 = int(std::ceil(std::max(p.y, q.y) + r - 0.5));
    for (int cy = std::max(0, y0); cy <= std::min(grid.height() - 1, y1); ++cy)
      for (int cx = std::max(0, x0); cx <= std::min(grid.width() - 1, x1); ++cx)
        for (const Closure& c : closed[std::size_t(grid.id(cx, cy))]) {
          // Caught inside when it closed: the first `leave_within` steps are its way out.
          const bool in = is_caught(i, c.from);
          const double from = in ? std::min(c.until, c.from + options.leave_within) : c.from;
          if (from < c.until && overlaps(p, q, r, cx, cy, from, c.until)) {
            const auto kind = in ? FloorViolation::Kind::StayedInClosed : FloorViolation::Kind::EnteredClosed;
            report({kind, int(i), std::max(std::isfinite(p.t) ? p.t : from, from), {cx, cy}, c.line});
            return;
          }
        }
  }

  void check_fails(const std::vector<Trajectory>& window, double t0, double t1) {
    for (const FloorEvent& e : fails) {
      if (e.agent < 0 || std::size_t(e.agent) >= window.size()) continue;
      const Trajectory& tr = window[std::size_t(e.agent)];
      // It may finish its committed steps: still from `leave_within` on.
      const double down = double(e.step), until = e.duration < 0 ? kForever : down + e.duration;
      const double from = std::min(until, down + options.leave_within);
      if (until < t0 || from > t1 || tr.empty()) continue;
      const Vec2 at = tr.at(std::max(from, t0));
      for (const Waypoint& w : tr.waypoints)
        if (w.t > std::max(from, t0) && w.t <= until && (w.pos() - at).norm() > 1e-9) {
          report({FloorViolation::Kind::MovedWhileDown, e.agent, w.t, {-1, -1}, e.line});
          break;
        }
    }
  }
};

FloorChecker::FloorChecker(const Grid& grid, std::vector<double> radii, const std::vector<FloorEvent>& events,
                           FloorCheckOptions options)
    : impl_(new Impl{grid, std::move(radii), {}, options, closures(grid, events), {}, {}, {}, {}}) {
  impl_->reported.assign(impl_->radii.size(), 0);
  for (const FloorEvent& e : events) {
    if (e.kind == FloorEvent::Kind::Fail) impl_->fails.push_back(e);
    if (e.kind == FloorEvent::Kind::Block) impl_->starts.push_back(double(e.step));
  }
  std::sort(impl_->starts.begin(), impl_->starts.end());
  impl_->starts.erase(std::unique(impl_->starts.begin(), impl_->starts.end()), impl_->starts.end());
}

FloorChecker::~FloorChecker() { delete impl_; }

void FloorChecker::check(const std::vector<Trajectory>& window, double t0, double t1, bool last) {
  if (last) t1 = kForever;
  impl_->mark_caught(window, t0, t1);
  for (std::size_t i = 0; i < window.size() && i < impl_->radii.size() && !impl_->full(); ++i)
    for_each_piece(window[i], t0, t1, [&](const Waypoint& p, const Waypoint& q) {
      if (!impl_->reported[i]) impl_->check_piece(i, p, q);
    });
  impl_->check_fails(window, t0, t1);
}

const std::vector<FloorViolation>& FloorChecker::violations() const { return impl_->out; }

std::vector<FloorViolation> check_floor(const Grid& grid, const std::vector<Trajectory>& trajectories,
                                        const std::vector<double>& radii, const std::vector<FloorEvent>& events,
                                        const FloorCheckOptions& options) {
  FloorChecker checker(grid, radii, events, options);
  checker.check(trajectories, -kForever, kForever, true);
  return checker.violations();
}

}  // namespace taut
