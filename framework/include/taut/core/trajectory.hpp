#pragma once
// A piecewise-linear trajectory (t, x, y) with strictly increasing t, in plan
// coordinates (cell units, one grid step per time unit). An agent sits at its
// first waypoint before it and at its last waypoint forever after.
#include <vector>

#include "taut/core/geometry.hpp"

namespace taut {

struct Waypoint {
  double t = 0.0;
  double x = 0.0;
  double y = 0.0;
  Vec2 pos() const { return {x, y}; }
};

struct TAUT_API Trajectory {
  std::vector<Waypoint> waypoints;

  bool empty() const { return waypoints.empty(); }
  double start_time() const { return waypoints.empty() ? 0.0 : waypoints.front().t; }
  double end_time() const { return waypoints.empty() ? 0.0 : waypoints.back().t; }
  // Position at time t (clamped to the first and last waypoints).
  Vec2 at(double t) const;
  // Euclidean length of the polyline.
  double length() const;
  // Largest speed over all pieces, in cells per time unit.
  double max_speed() const;
};

}  // namespace taut
