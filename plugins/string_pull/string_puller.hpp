#pragma once
// Safety-aware string pulling of one agent's grid path: Algorithm 1
// (STRING-PULL) of Chakravarty et al., "A Scalable Post-Processing Pipeline
// for Large-Scale Free-Space Multi-Agent Path Planning with PiBT".
//
// The waypoints of the raw path are its cells, one per step. A waypoint where
// the agent directly interacts with another agent is critical and kept at its
// cell and its time, as are the first one and the last one (the step after
// which the agent never moves again). Between two consecutive critical
// waypoints the string is pulled: from waypoint i, extend j one waypoint at a
// time while the straight segment p_i -> p_j, traversed linearly in time from
// t_i to t_j, keeps the agent's disk clear of blocked cells and the map border
// and out of the other agents' critical regions at every step it spans; at
// the first j that fails, end the segment at the last j that passed (the
// reference code ended it at the failing one) and continue from there. One
// step (i to i + 1) is the raw move itself and is always taken.
//
// PullRule::Farthest instead takes the farthest j up to the next critical
// waypoint whose segment passes, even past j's that fail: slightly shorter
// paths for more tests per segment.
//
// Without an InteractionIndex (critical regions off) this is plain string
// pulling: only the first and last waypoints are critical and only obstacles
// are tested.
#include <vector>

#include "interaction_index.hpp"
#include "taut/core/plan.hpp"
#include "taut/core/trajectory.hpp"

namespace taut::string_pull {

enum class PullRule { FirstFailure, Farthest };

// The step after which the agent never moves again (0 if it never moves).
int last_move(const DiscretePlan& plan, int agent);

class StringPuller {
 public:
  // `index` may be null (critical regions off). All three must outlive this.
  StringPuller(const Grid& grid, const DiscretePlan& plan, const InteractionIndex* index,
               PullRule rule = PullRule::FirstFailure)
      : grid_(grid), plan_(plan), index_(index), rule_(rule) {}

  // critical[s] for s in [0, last_move]: waypoint s must be kept.
  std::vector<char> critical_steps(int agent) const;

  // The steps kept as waypoints, increasing, from 0 to last_move; every
  // critical step is among them.
  std::vector<int> pull(int agent, double radius) const;

  // The trajectory through the kept steps' cells at start_time + step.
  Trajectory trajectory(int agent, const std::vector<int>& kept, double start_time) const;

  // Would the straight segment from step i to step j (i < j) be accepted?
  bool segment_ok(int agent, int i, int j, double radius) const;

 private:
  Vec2 position(int agent, int step) const { return cell_centre(grid_, plan_.configs[step][agent]); }

  const Grid& grid_;
  const DiscretePlan& plan_;
  const InteractionIndex* index_;
  PullRule rule_;
};

}  // namespace taut::string_pull
