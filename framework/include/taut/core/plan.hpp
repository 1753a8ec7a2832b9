#pragma once
// What the stages hand each other: the discrete grid plan of the
// configuration generator, and the continuous trajectories of the smoother
// and resolver.
#include <map>
#include <string>
#include <vector>

#include "taut/core/grid.hpp"
#include "taut/core/trajectory.hpp"

namespace taut {

// One cell per agent at one time step.
using Configuration = std::vector<CellId>;

struct TAUT_API DiscretePlan {
  // configs[k][i] is agent i's cell at step k; configs[0] are the starts.
  std::vector<Configuration> configs;
  // Set by the generator: every agent is at its goal in the last configuration.
  bool reached_goals = false;

  int steps() const { return configs.empty() ? 0 : static_cast<int>(configs.size()) - 1; }
  std::size_t agents() const { return configs.empty() ? 0 : configs.front().size(); }
  // Agent i's cells, one per step.
  std::vector<CellId> path(std::size_t agent) const;
};

// Numeric statistics stages add to the plan file ("raw_length", ...).
using Stats = std::map<std::string, double>;

// The grid plan as trajectories: one waypoint per step at the cell centre,
// with waits kept as repeated positions removed (a wait becomes one piece of
// zero velocity), and trailing waits at the goal dropped. start_time offsets
// every t.
TAUT_API std::vector<Trajectory> to_trajectories(const Grid& grid, const DiscretePlan& plan,
                                                 double start_time = 0.0);

}  // namespace taut
