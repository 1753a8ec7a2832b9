#include "taut/core/trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace taut {

Vec2 Trajectory::at(double t) const {
  if (waypoints.empty()) return {0.0, 0.0};
  if (t <= waypoints.front().t) return waypoints.front().pos();
  if (t >= waypoints.back().t) return waypoints.back().pos();
  auto it = std::upper_bound(waypoints.begin(), waypoints.end(), t,
                             [](double v, const Waypoint& w) { return v < w.t; });
  const Waypoint& b = *it;
  const Waypoint& a = *(it - 1);
  const double s = (t - a.t) / (b.t - a.t);
  return a.pos() + s * (b.pos() - a.pos());
}

double Trajectory::length() const {
  double sum = 0.0;
  for (std::size_t i = 1; i < waypoints.size(); ++i)
    sum += (waypoints[i].pos() - waypoints[i - 1].pos()).norm();
  return sum;
}

double Trajectory::max_speed() const {
  double best = 0.0;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const double dt = waypoints[i].t - waypoints[i - 1].t;
    if (dt > 0) best = std::max(best, (waypoints[i].pos() - waypoints[i - 1].pos()).norm() / dt);
  }
  return best;
}

}  // namespace taut
