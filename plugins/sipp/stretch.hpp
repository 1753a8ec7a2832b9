#pragma once
// Cutting an agent's trajectory into stretches that can be replaced on their
// own. An anchor is an integer step k at which the trajectory sits exactly at
// the agent's raw cell at time t0 + k (the start, and every waypoint the
// string puller kept, are anchors). Between two anchors a stretch can be
// swapped for a SIPP replan or for the raw grid moves without touching the
// rest of the trajectory.
#include <cstddef>
#include <vector>

#include "contact.hpp"
#include "taut/core/plan.hpp"

namespace taut::sipp {

// The agent's raw plan as seen by the resolver.
class RawPath {
 public:
  RawPath(const Grid& grid, const DiscretePlan& raw, std::size_t agent, double t0);

  int steps() const { return static_cast<int>(cells_.size()) - 1; }
  CellId cell(int k) const { return cells_[k]; }
  Vec2 pos(int k) const { return pos_[k]; }
  double time(int k) const { return t0_ + k; }
  // Last step at which the agent moves (it rests at its final cell after).
  int last_move() const { return last_move_; }

  // Anchors of `tr`, in increasing order.
  std::vector<int> anchors(const Trajectory& tr) const;
  // True iff `tr` follows the raw move of step k -> k+1 exactly.
  bool follows_step(const Trajectory& tr, int k) const;
  // True iff `tr` moves exactly as the raw plan at time t.
  bool follows_at(const Trajectory& tr, double t) const;
  // Raw waypoints from step k0 to step k1 (k1 = -1: to the last move), waits
  // kept as one resting piece.
  std::vector<Waypoint> waypoints(int k0, int k1) const;
  Trajectory whole() const;

 private:
  std::vector<CellId> cells_;
  std::vector<Vec2> pos_;
  double t0_;
  int last_move_ = 0;
};

// Where a replan around a contact at time `contact` may start and end.
struct StretchEnds {
  // Anchors before the contact: the latest, then earlier ones, each at least
  // twice as far back as the last (start_anchors in all).
  std::vector<int> starts;
  // Anchors after the contact within rejoin_window, in time order, thinned
  // evenly to max_rejoins; the first one after the window if none is within.
  std::vector<int> rejoins;
  // "Reach the final cell and stay" is a candidate too: the trajectory ends
  // at the raw plan's final cell, within the window or with no anchor after.
  bool to_end = false;
};
StretchEnds stretch_ends(const RawPath& raw, const Trajectory& tr, double contact, int start_anchors,
                         double rejoin_window, int max_rejoins);

// Replaces the part of `tr` between times ta and tb by `middle`, which runs
// from time ta to time tb (tb = kForever: to the end of the trajectory). The
// trajectory must pass through middle's first point at ta (and its last at
// tb).
void splice(Trajectory& tr, const std::vector<Waypoint>& middle, double ta, double tb);

// Length of the trajectory from time t to its end.
double remaining_length(const Trajectory& tr, double t);

}  // namespace taut::sipp
