#pragma once
// The other agents, seen by the agent being replanned: disks moving on
// straight pieces. collect() turns index hits into the linear pieces that
// matter for a box and a time range, clipped to both.
#include <algorithm>
#include <vector>

#include "contact.hpp"
#include "taut/core/trajectory_index.hpp"

namespace taut::sipp {

// An obstacle disk of radius `radius` at p0 + v * (t - t0) for t in [t0, t1]
// (t0 may be -inf and t1 +inf for an agent at rest).
struct ObstaclePiece {
  double t0;
  double t1;
  Vec2 p0;
  Vec2 v;
  double radius;
  int agent;
  Vec2 at(double t) const { return v.isZero() ? p0 : (p0 + v * (t - t0)).eval(); }
};

class MovingObstacles {
 public:
  MovingObstacles(const TrajectoryIndex& index, const std::vector<Trajectory>& trajectories,
                  const std::vector<double>& radii)
      : index_(index), trajectories_(trajectories), radii_(radii) {
    for (double r : radii) max_radius_ = std::max(max_radius_, r);
  }

  // Every piece of every agent but `self` that may come within `margin` of the
  // box [lo, hi] during [from, to] (to may be +inf), clipped to [from, to].
  void collect(int self, const Vec2& lo, const Vec2& hi, double margin, double from, double to,
               std::vector<ObstaclePiece>& out) const;

  double max_radius() const { return max_radius_; }
  const std::vector<Trajectory>& trajectories() const { return trajectories_; }
  const std::vector<double>& radii() const { return radii_; }
  const TrajectoryIndex& index() const { return index_; }

 private:
  const TrajectoryIndex& index_;
  const std::vector<Trajectory>& trajectories_;
  const std::vector<double>& radii_;
  double max_radius_ = 0.0;
  mutable std::vector<IndexHit> hits_;
};

}  // namespace taut::sipp
